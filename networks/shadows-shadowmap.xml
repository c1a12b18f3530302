<?xml version="1.0" encoding="UTF-8"?>
<!-- The Colin27 MRI with a percentage-closer filtered shadow map: the first hit above opacity 0.5 seen from the light (docs/shadows.md). -->
<LucentNetwork version="1">
    <Settings imageSize="512 512"/>
    <Processor type="VolumeSource" name="source">
        <Property id="file" value="/usr/share/mricron/templates/ch2.nii.gz"/>
        <Property id="generator" value="file"/>
        <MetaData position="0 0"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 0 0 0 0; 0.12 0 0 0 0; 0.2 0.85 0.6 0.5 0.25; 0.35 0.95 0.8 0.7 0.6; 1 1 1 1 0.9"/>
        <MetaData position="200 0"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=2.6 5.2 0.6;center=0 0 -0.1;up=0 0 1;fovy=30"/>
        <MetaData position="0 120"/>
    </Processor>
    <Processor type="ShadowMapper" name="shadowmapper">
        <Property id="light" value="type=directional;position=0.3 1 4;ambient=0.2 0.2 0.2;diffuse=0.95 0.95 0.95;specular=0.4 0.4 0.4;attenuation=1 0 0"/>
        <Property id="resolution" value="1024"/>
        <Property id="threshold" value="0.5"/>
        <Property id="samplingRate" value="2"/>
        <Property id="filterSize" value="3"/>
        <MetaData position="260 120"/>
    </Processor>
    <Processor type="Raycaster" name="raycaster">
        <Property id="samplingRate" value="2"/>
        <Property id="background" value="0.08 0.09 0.12 1"/>
        <Property id="shading" value="phong"/>
        <Property id="ks" value="0.4"/>
        <Property id="shininess" value="25"/>
        <Property id="light" value="type=directional;position=0.3 1 4;ambient=0.2 0.2 0.2;diffuse=0.95 0.95 0.95;specular=0.4 0.4 0.4;attenuation=1 0 0"/>
        <Property id="shadows" value="shadowMap"/>
        <Property id="shadowThreshold" value="0.5"/>
        <MetaData position="100 240"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="shadows-shadowmap.png"/>
        <MetaData position="100 360"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="source.volume" to="raycaster.volume"/>
    <Connection from="tf.tf" to="raycaster.tf"/>
    <Connection from="eep.entry" to="raycaster.entry"/>
    <Connection from="eep.exit" to="raycaster.exit"/>
    <Connection from="raycaster.image" to="writer.image"/>
    <Link a="eep.camera" b="raycaster.camera"/>
    <Connection from="source.volume" to="shadowmapper.volume"/>
    <Connection from="tf.tf" to="shadowmapper.tf"/>
    <Connection from="shadowmapper.shadowMap" to="raycaster.shadowMap"/>
    <Link a="shadowmapper.light" b="raycaster.light"/>
    <Link a="shadowmapper.threshold" b="raycaster.shadowThreshold"/>
</LucentNetwork>
