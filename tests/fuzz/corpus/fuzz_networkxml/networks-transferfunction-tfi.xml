<?xml version="1.0" encoding="UTF-8"?>
<!-- The MRI with a transfer function read from a Voreen .tfi file. -->
<LucentNetwork version="1">
    <Settings imageSize="256 256"/>
    <Processor type="VolumeSource" name="source">
        <Property id="file" value="/usr/share/mricron/templates/ch2.nii.gz"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="file" value="data/head.tfi"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=-5.2 1.2 0.8;center=0 0 0;up=0 0 1;fovy=30"/>
    </Processor>
    <Processor type="Raycaster" name="raycaster"/>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="transferfunction-tfi.png"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="source.volume" to="raycaster.volume"/>
    <Connection from="tf.tf" to="raycaster.tf"/>
    <Connection from="eep.entry" to="raycaster.entry"/>
    <Connection from="eep.exit" to="raycaster.exit"/>
    <Connection from="raycaster.image" to="writer.image"/>
    <Link a="eep.camera" b="raycaster.camera"/>
</LucentNetwork>
