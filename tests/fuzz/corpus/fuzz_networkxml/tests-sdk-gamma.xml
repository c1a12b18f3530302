<?xml version="1.0" encoding="UTF-8"?>
<!-- Uses the out-of-tree Gamma plugin. The transfer function is constant, so every ray through
     the 16-voxel box sees a uniform medium: alpha = 1 - 0.9^16 (Beer-Lambert), straight color
     0.25, which gamma 2 turns into 0.5. -->
<LucentNetwork version="1">
    <Settings imageSize="16 16"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="sphere"/>
        <Property id="size" value="16"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 0.25 0.25 0.25 0.1; 1 0.25 0.25 0.25 0.1"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=2"/>
    </Processor>
    <Processor type="Raycaster" name="raycaster">
        <Property id="ertThreshold" value="1"/>
        <Property id="background" value="0 0 0 0"/>
    </Processor>
    <Processor type="Gamma" name="gamma">
        <Property id="gamma" value="2"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="gamma.exr"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="source.volume" to="raycaster.volume"/>
    <Connection from="tf.tf" to="raycaster.tf"/>
    <Connection from="eep.entry" to="raycaster.entry"/>
    <Connection from="eep.exit" to="raycaster.exit"/>
    <Connection from="raycaster.image" to="gamma.input"/>
    <Connection from="gamma.output" to="writer.image"/>
    <Link a="eep.camera" b="raycaster.camera"/>
</LucentNetwork>
