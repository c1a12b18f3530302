<?xml version="1.0" encoding="UTF-8"?>
<!-- The Colin27 MRI with a deep shadow map: per texel of the light's map, the transmittance along its ray as a piecewise-linear function within 0.01 of the sampled one, in 16 layers; one nearest-texel lookup per sample, camera moves re-use it (docs/shadows.md, docs/deepshadowmaps.md). -->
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
    <Processor type="DeepShadowMapper" name="deepshadowmapper">
        <Property id="light" value="type=directional;position=0.3 1 4;ambient=0.2 0.2 0.2;diffuse=0.95 0.95 0.95;specular=0.4 0.4 0.4;attenuation=1 0 0"/>
        <Property id="resolution" value="512"/>
        <Property id="layers" value="16"/>
        <Property id="errorBound" value="0.01"/>
        <Property id="samplingRate" value="1"/>
        <Property id="filter" value="nearest"/>
        <MetaData position="260 120"/>
    </Processor>
    <Processor type="Raycaster" name="raycaster">
        <Property id="samplingRate" value="2"/>
        <Property id="background" value="0.08 0.09 0.12 1"/>
        <Property id="shading" value="phong"/>
        <Property id="ks" value="0.4"/>
        <Property id="shininess" value="25"/>
        <Property id="light" value="type=directional;position=0.3 1 4;ambient=0.2 0.2 0.2;diffuse=0.95 0.95 0.95;specular=0.4 0.4 0.4;attenuation=1 0 0"/>
        <Property id="shadows" value="deepShadowMap"/>
        <MetaData position="100 240"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="shadows-deepshadowmap.png"/>
        <MetaData position="100 360"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="source.volume" to="raycaster.volume"/>
    <Connection from="tf.tf" to="raycaster.tf"/>
    <Connection from="eep.entry" to="raycaster.entry"/>
    <Connection from="eep.exit" to="raycaster.exit"/>
    <Connection from="raycaster.image" to="writer.image"/>
    <Link a="eep.camera" b="raycaster.camera"/>
    <Connection from="source.volume" to="deepshadowmapper.volume"/>
    <Connection from="tf.tf" to="deepshadowmapper.tf"/>
    <Connection from="deepshadowmapper.deepShadowMap" to="raycaster.deepShadowMap"/>
    <Link a="deepshadowmapper.light" b="raycaster.light"/>
</LucentNetwork>
