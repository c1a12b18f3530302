<?xml version="1.0" encoding="UTF-8"?>
<!-- Marschner-Lobb, Blinn-Phong with Sobel gradients precomputed once per volume. -->
<LucentNetwork version="1">
    <Settings imageSize="256 256"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="marschner-lobb"/>
        <Property id="size" value="64"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 0 0 0 0; 0 0 0 0 0; 0.42 0 0 0 0; 0.5 0.9 0.7 0.3 0.9; 0.58 0 0 0 0; 1 0 0 0 0"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=2.5 2 3;center=0 0 0;up=0 0 1;fovy=30"/>
    </Processor>
    <Processor type="Raycaster" name="raycaster">
        <Property id="samplingRate" value="4"/>
        <Property id="background" value="0.05 0.05 0.08 1"/>
        <Property id="ertThreshold" value="1"/>
        <Property id="shading" value="phong"/>
        <Property id="ks" value="0.6"/>
        <Property id="shininess" value="30"/>
        <Property id="gradient" value="precomputed"/>
        <Property id="light" value="type=point;position=3 2 4;ambient=0.25 0.25 0.25;diffuse=0.8 0.8 0.8;specular=0.6 0.6 0.6;attenuation=1 0 0"/>
    </Processor>
    <Processor type="GradientPrecompute" name="gradients">
        <Property id="method" value="sobel"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="marschner-lobb-precomputed.png"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="source.volume" to="raycaster.volume"/>
    <Connection from="tf.tf" to="raycaster.tf"/>
    <Connection from="eep.entry" to="raycaster.entry"/>
    <Connection from="eep.exit" to="raycaster.exit"/>
    <Connection from="source.volume" to="gradients.volume"/>
    <Connection from="gradients.gradients" to="raycaster.gradients"/>
    <Connection from="raycaster.image" to="writer.image"/>
    <Link a="eep.camera" b="raycaster.camera"/>
</LucentNetwork>
