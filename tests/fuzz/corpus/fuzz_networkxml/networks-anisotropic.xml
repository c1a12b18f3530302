<?xml version="1.0" encoding="UTF-8"?>
<!-- Kajiya-Kay strand lighting (the anisotropic plugin, modules/anisotropic) on a procedural
     torus: the fibers run along the ring (fiberSource gradientTangent, T = N x z around the
     torus axis z), so the highlights are thin bands across the tube instead of Blinn-Phong
     spots; blend 0.8 keeps a fifth of Blinn-Phong for the shape cues Kajiya-Kay lacks
     (its diffuse term ignores N). blend=0 gives the Raycaster's Blinn-Phong image. -->
<LucentNetwork version="1">
    <Settings imageSize="512 512"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="torus"/>
        <Property id="size" value="128"/>
        <Property id="voxelType" value="float32"/>
        <MetaData position="0 0"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 0 0 0 0; 0.42 0 0 0 0; 0.5 0.55 0.3 0.12 0.6; 0.7 0.75 0.45 0.2 1; 1 0.8 0.5 0.25 1"/>
        <MetaData position="200 0"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=0.4 -3.4 2.6;center=0 0 -0.05;up=0 0 1;fovy=30"/>
        <MetaData position="0 120"/>
    </Processor>
    <Processor type="AnisotropicRaycaster" name="raycaster">
        <Property id="samplingRate" value="3"/>
        <Property id="background" value="0.08 0.09 0.12 1"/>
        <Property id="ka" value="0.35"/>
        <Property id="kd" value="0.8"/>
        <Property id="ks" value="0.6"/>
        <Property id="shininess" value="60"/>
        <Property id="light" value="type=point;position=-2.5 -3 4;ambient=0.3 0.3 0.3;diffuse=0.9 0.9 0.9;specular=0.8 0.8 0.75;attenuation=1 0 0"/>
        <Property id="gradient" value="central"/>
        <Property id="fiberSource" value="gradientTangent"/>
        <Property id="fiberAxis" value="0 0 1"/>
        <Property id="blend" value="0.8"/>
        <MetaData position="100 240"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="anisotropic.png"/>
        <MetaData position="100 360"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="source.volume" to="raycaster.volume"/>
    <Connection from="tf.tf" to="raycaster.tf"/>
    <Connection from="eep.entry" to="raycaster.entry"/>
    <Connection from="eep.exit" to="raycaster.exit"/>
    <Connection from="raycaster.image" to="writer.image"/>
    <Link a="eep.camera" b="raycaster.camera"/>
</LucentNetwork>
