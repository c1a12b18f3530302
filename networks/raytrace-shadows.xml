<?xml version="1.0" encoding="UTF-8"?>
<!-- Mirror reflections and semi-transparent shadows in one network: a half-transparent
     mirror sphere in the glass-cornell box (reflectivity 0.6, iso hit s = 0.8), lit by a point
     light under the ceiling whose alpha shadows come from a cached ShadowVolume. The shadow
     of the sphere on the floor and walls shows in the mirror too, since the reflected rays
     are shaded, and shadowed, like the primary ones (docs/raytracing.md). -->
<LucentNetwork version="1">
    <Settings imageSize="256 256"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="glass-cornell"/>
        <Property id="size" value="64"/>
        <MetaData position="0 0"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 1 0.25 0.2 0.5; 0.15 1 0.25 0.2 0.5; 0.2 0.25 1 0.3 0.5; 0.3 0.25 1 0.3 0.5; 0.35 0.9 0.9 0.85 0.5; 0.45 0.9 0.9 0.85 0.5; 0.5 0 0 0 0; 0.7 0 0 0 0; 0.8 0.9 0.8 0.5 0.3; 1 0.9 0.8 0.5 0.3"/>
        <MetaData position="200 0"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=0.3 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38"/>
        <MetaData position="0 120"/>
    </Processor>
    <Processor type="ShadowVolume" name="shadowvolume">
        <Property id="light" value="type=point;position=-0.2 0.7 0.4;ambient=0.25 0.25 0.25;diffuse=1 1 1;specular=0.3 0.3 0.3;attenuation=1 0 0"/>
        <Property id="resolution" value="64"/>
        <Property id="samplingRate" value="4"/>
        <MetaData position="250 120"/>
    </Processor>
    <Processor type="RayTracer" name="raytracer">
        <Property id="samplingRate" value="2"/>
        <Property id="background" value="0.08 0.09 0.12 1"/>
        <Property id="shading" value="phong"/>
        <Property id="gradient" value="central"/>
        <Property id="ks" value="0.3"/>
        <Property id="shininess" value="30"/>
        <Property id="light" value="type=point;position=-0.2 0.7 0.4;ambient=0.25 0.25 0.25;diffuse=1 1 1;specular=0.3 0.3 0.3;attenuation=1 0 0"/>
        <Property id="shadows" value="shadowVolume"/>
        <Property id="depth" value="2"/>
        <Property id="hit" value="iso"/>
        <Property id="isoValue" value="0.8"/>
        <Property id="reflectivity" value="0.6"/>
        <Property id="transmissivity" value="0"/>
        <Property id="indexOutside" value="1"/>
        <Property id="indexInside" value="1.5"/>
        <MetaData position="100 240"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="raytrace-shadows.png"/>
        <MetaData position="100 360"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="source.volume" to="raytracer.volume"/>
    <Connection from="tf.tf" to="raytracer.tf"/>
    <Connection from="eep.entry" to="raytracer.entry"/>
    <Connection from="eep.exit" to="raytracer.exit"/>
    <Connection from="source.volume" to="shadowvolume.volume"/>
    <Connection from="tf.tf" to="shadowvolume.tf"/>
    <Connection from="shadowvolume.shadowVolume" to="raytracer.shadowVolume"/>
    <Connection from="raytracer.image" to="writer.image"/>
    <Link a="eep.camera" b="raytracer.camera"/>
    <Link a="shadowvolume.light" b="raytracer.light"/>
</LucentNetwork>
