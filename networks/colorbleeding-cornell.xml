<?xml version="1.0" encoding="UTF-8"?>
<!-- Color bleeding and local occlusion (docs/colorbleeding.md) in a Cornell-box volume: a red
     left wall, a green right wall, white floor, ceiling and back wall and a white sphere.
     LocalHistograms clusters the local histograms once per volume (cached on disk);
     ColorBleeding turns them into environment color and occlusion per cluster for the
     transfer function, so a TF change re-runs only ColorBleeding. The walls' colors bleed
     onto the sphere and the floor next to them, and the corners darken. -->
<LucentNetwork version="1">
    <Settings imageSize="256 256"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="cornell"/>
        <Property id="size" value="48"/>
        <MetaData position="0 0"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 0 0 0 0; 0.15 0 0 0 0; 0.2 1 0.1 0.08 0.9; 0.3 1 0.1 0.08 0.9; 0.4 0.1 0.9 0.15 0.9; 0.6 0.1 0.9 0.15 0.9; 0.7 0.9 0.9 0.9 0.9; 0.85 0.9 0.9 0.9 0.9; 0.95 1 1 1 0.35; 1 1 1 1 0.35"/>
        <MetaData position="200 0"/>
    </Processor>
    <Processor type="LocalHistograms" name="histograms">
        <Property id="radius" value="10"/>
        <Property id="binsLog2" value="4"/>
        <Property id="clusters" value="512"/>
        <Property id="resolution" value="24"/>
        <MetaData position="200 120"/>
    </Processor>
    <Processor type="ColorBleeding" name="colorbleeding">
        <Property id="strength" value="4"/>
        <Property id="filter" value="trilinear"/>
        <MetaData position="200 240"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=0.3 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38"/>
        <MetaData position="0 120"/>
    </Processor>
    <Processor type="Raycaster" name="raycaster">
        <Property id="samplingRate" value="2"/>
        <Property id="background" value="0.08 0.09 0.12 1"/>
        <Property id="shading" value="colorBleeding"/>
        <Property id="ks" value="0.3"/>
        <Property id="shininess" value="30"/>
        <Property id="light" value="type=point;position=-0.2 0.7 0.4;ambient=0.35 0.35 0.35;diffuse=0.9 0.9 0.9;specular=0.3 0.3 0.3;attenuation=1 0 0"/>
        <MetaData position="100 360"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="colorbleeding-cornell.png"/>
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
