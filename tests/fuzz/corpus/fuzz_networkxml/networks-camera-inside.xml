<?xml version="1.0" encoding="UTF-8"?>
<!-- The camera sits inside the volume, looking through the torus: rays start on the near
     plane instead of the (clipped) front faces. -->
<LucentNetwork version="1">
    <Settings imageSize="128 128"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="torus"/>
        <Property id="size" value="48"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 0 0 0 0; 0.3 0 0 0 0; 0.5 0.3 0.8 1 0.3; 1 1 1 1 0.6"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=0 0.05 0.3;center=0 0 -1;up=0 1 0;fovy=70"/>
    </Processor>
    <Processor type="Raycaster" name="raycaster">
        <Property id="background" value="0 0 0 1"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="camera-inside.png"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="source.volume" to="raycaster.volume"/>
    <Connection from="tf.tf" to="raycaster.tf"/>
    <Connection from="eep.entry" to="raycaster.entry"/>
    <Connection from="eep.exit" to="raycaster.exit"/>
    <Connection from="raycaster.image" to="writer.image"/>
    <Link a="eep.camera" b="raycaster.camera"/>
</LucentNetwork>
