<?xml version="1.0" encoding="UTF-8"?>
<!-- A binary cube-in-cube seen orthographically along -z: opaque red shell over blue.
     The end-to-end tests check exact pixel values of this image. -->
<LucentNetwork version="1">
    <Settings imageSize="128 128"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="cube-in-cube"/>
        <Property id="size" value="32"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 0 0 0 0; 0.4 0 0 0 0; 0.6 1 0 0 1; 1 1 0 0 1"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=2.5"/>
    </Processor>
    <Processor type="Raycaster" name="raycaster">
        <Property id="samplingRate" value="4"/>
        <Property id="background" value="0 0 1 1"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="procedural-cube.png"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="source.volume" to="raycaster.volume"/>
    <Connection from="tf.tf" to="raycaster.tf"/>
    <Connection from="eep.entry" to="raycaster.entry"/>
    <Connection from="eep.exit" to="raycaster.exit"/>
    <Connection from="raycaster.image" to="writer.image"/>
    <Link a="eep.camera" b="raycaster.camera"/>
</LucentNetwork>
