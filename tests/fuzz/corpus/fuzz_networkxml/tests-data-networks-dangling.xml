<?xml version="1.0" encoding="UTF-8"?>
<!-- A second raycaster that feeds no writer: it must be pruned (never run). -->
<LucentNetwork version="1">
    <Settings imageSize="32 32"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="sphere"/>
        <Property id="size" value="16"/>
    </Processor>
    <Processor type="TransferFunction" name="tf"/>
    <Processor type="EntryExitPoints" name="eep"/>
    <Processor type="Raycaster" name="raycaster"/>
    <Processor type="Raycaster" name="unused"/>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="dangling.png"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="source.volume" to="raycaster.volume"/>
    <Connection from="tf.tf" to="raycaster.tf"/>
    <Connection from="eep.entry" to="raycaster.entry"/>
    <Connection from="eep.exit" to="raycaster.exit"/>
    <Connection from="source.volume" to="unused.volume"/>
    <Connection from="tf.tf" to="unused.tf"/>
    <Connection from="eep.entry" to="unused.entry"/>
    <Connection from="eep.exit" to="unused.exit"/>
    <Connection from="raycaster.image" to="writer.image"/>
    <Link a="eep.camera" b="raycaster.camera"/>
</LucentNetwork>
