<?xml version="1.0" encoding="UTF-8"?>
<!-- Uses the ImageInvert plugin (modules/imageinvert) on a rendered sphere. -->
<LucentNetwork version="1">
    <Settings imageSize="128 128"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="sphere"/>
        <Property id="size" value="32"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 0 0 0 0; 0.4 0 0 0 0; 0.6 1 0.5 0 0.5; 1 1 0.5 0 1"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep"/>
    <Processor type="Raycaster" name="raycaster"/>
    <Processor type="ImageInvert" name="invert"/>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="imageinvert.png"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="source.volume" to="raycaster.volume"/>
    <Connection from="tf.tf" to="raycaster.tf"/>
    <Connection from="eep.entry" to="raycaster.entry"/>
    <Connection from="eep.exit" to="raycaster.exit"/>
    <Connection from="raycaster.image" to="invert.input"/>
    <Connection from="invert.output" to="writer.image"/>
    <Link a="eep.camera" b="raycaster.camera"/>
</LucentNetwork>
