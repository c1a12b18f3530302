<?xml version="1.0" encoding="UTF-8"?>
<!-- The Colin27 MRI with dynamic ambient occlusion and color bleeding (docs/colorbleeding.md):
     skin, skull and brain classified in different colors; LocalHistograms (once per volume,
     cached on disk) on a 64-cell grid with r = 4 voxels, ColorBleeding per transfer function.
     The eyes, the ears and the folds of the skin darken (local occlusion). Compare
     networks/mri-phong.xml. -->
<LucentNetwork version="1">
    <Settings imageSize="256 256"/>
    <Processor type="VolumeSource" name="source">
        <Property id="file" value="/usr/share/mricron/templates/ch2.nii.gz"/>
        <Property id="generator" value="file"/>
        <MetaData position="0 0"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 0 0 0 0; 0.12 0 0 0 0; 0.2 0.95 0.65 0.5 0.1; 0.35 0.95 0.75 0.6 0.3; 0.45 0.9 0.3 0.25 0.5; 0.6 1 0.95 0.85 0.6; 1 1 1 1 0.9"/>
        <MetaData position="200 0"/>
    </Processor>
    <Processor type="LocalHistograms" name="histograms">
        <Property id="radius" value="4"/>
        <Property id="binsLog2" value="4"/>
        <Property id="clusters" value="256"/>
        <Property id="resolution" value="64"/>
        <MetaData position="200 120"/>
    </Processor>
    <Processor type="ColorBleeding" name="colorbleeding">
        <Property id="strength" value="1.5"/>
        <Property id="filter" value="trilinear"/>
        <MetaData position="200 240"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=2.6 5.2 0.6;center=0 0 -0.1;up=0 0 1;fovy=30"/>
        <MetaData position="0 120"/>
    </Processor>
    <Processor type="Raycaster" name="raycaster">
        <Property id="samplingRate" value="2"/>
        <Property id="background" value="0.08 0.09 0.12 1"/>
        <Property id="shading" value="colorBleeding"/>
        <Property id="ks" value="0.4"/>
        <Property id="shininess" value="25"/>
        <Property id="light" value="type=point;position=3 5 3;ambient=0.4 0.4 0.4;diffuse=0.9 0.9 0.9;specular=0.5 0.5 0.5;attenuation=1 0 0"/>
        <MetaData position="100 360"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="colorbleeding-mri.png"/>
        <MetaData position="100 480"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="source.volume" to="raycaster.volume"/>
    <Connection from="source.volume" to="histograms.volume"/>
    <Connection from="histograms.histograms" to="colorbleeding.histograms"/>
    <Connection from="tf.tf" to="colorbleeding.tf"/>
    <Connection from="tf.tf" to="raycaster.tf"/>
    <Connection from="colorbleeding.colorBleeding" to="raycaster.colorBleeding"/>
    <Connection from="eep.entry" to="raycaster.entry"/>
    <Connection from="eep.exit" to="raycaster.exit"/>
    <Connection from="raycaster.image" to="writer.image"/>
    <Link a="eep.camera" b="raycaster.camera"/>
</LucentNetwork>
