<?xml version="1.0" encoding="UTF-8"?>
<!-- The Colin27 MRI as a half mirror: the ray tracer reflects 40% of each ray where the
     classified opacity first reaches 0.25 (the skin), and the reflected rays see the head
     again or a sky gradient (docs/raytracing.md). Depth 2: reflections of reflections. -->
<LucentNetwork version="1">
    <Settings imageSize="512 512"/>
    <Processor type="VolumeSource" name="source">
        <Property id="file" value="/usr/share/mricron/templates/ch2.nii.gz"/>
        <Property id="generator" value="file"/>
        <MetaData position="0 0"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 0 0 0 0; 0.12 0 0 0 0; 0.2 0.85 0.6 0.5 0.08; 0.35 0.95 0.8 0.7 0.25; 0.6 1 0.95 0.9 0.6; 1 1 1 1 0.9"/>
        <MetaData position="200 0"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=2.6 5.2 0.6;center=0 0 -0.1;up=0 0 1;fovy=30"/>
        <MetaData position="0 120"/>
    </Processor>
    <Processor type="RayTracer" name="raytracer">
        <Property id="samplingRate" value="2"/>
        <Property id="background" value="0.08 0.09 0.12 1"/>
        <Property id="shading" value="phong"/>
        <Property id="ks" value="0.4"/>
        <Property id="shininess" value="25"/>
        <Property id="light" value="type=point;position=3 5 3;ambient=0.3 0.3 0.3;diffuse=0.8 0.8 0.8;specular=0.5 0.5 0.5;attenuation=1 0 0"/>
        <Property id="depth" value="2"/>
        <Property id="hit" value="opacity"/>
        <Property id="hitThreshold" value="0.25"/>
        <Property id="reflectivity" value="0.4"/>
        <Property id="transmissivity" value="0"/>
        <Property id="environment" value="gradient"/>
        <Property id="skyColor" value="0.55 0.7 0.95 1"/>
        <MetaData position="100 240"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="raytrace-mri.png"/>
        <MetaData position="100 360"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="source.volume" to="raytracer.volume"/>
    <Connection from="tf.tf" to="raytracer.tf"/>
    <Connection from="eep.entry" to="raytracer.entry"/>
    <Connection from="eep.exit" to="raytracer.exit"/>
    <Connection from="raytracer.image" to="writer.image"/>
    <Link a="eep.camera" b="raytracer.camera"/>
</LucentNetwork>
