<?xml version="1.0" encoding="UTF-8"?>
<!-- A glass sphere in a Cornell-box volume (the procedural "glass-cornell": walls below the
     air's 0.6, the sphere above it): the ray tracer refracts the rays that meet the sphere's
     iso surface s = 0.8 by Snell's law, n = 1 outside and 1.5 inside, and reflects 10% of them; depth 3 follows the rays
     into the sphere, out again and on to the walls (docs/raytracing.md). -->
<LucentNetwork version="1">
    <Settings imageSize="256 256"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="glass-cornell"/>
        <Property id="size" value="64"/>
        <MetaData position="0 0"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 1 0.25 0.2 0.5; 0.15 1 0.25 0.2 0.5; 0.2 0.25 1 0.3 0.5; 0.3 0.25 1 0.3 0.5; 0.35 0.9 0.9 0.85 0.5; 0.45 0.9 0.9 0.85 0.5; 0.5 0 0 0 0; 0.7 0 0 0 0; 0.8 0.85 0.95 1 0.01; 1 0.85 0.95 1 0.01"/>
        <MetaData position="200 0"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=0.3 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38"/>
        <MetaData position="0 120"/>
    </Processor>
    <Processor type="RayTracer" name="raytracer">
        <Property id="samplingRate" value="2"/>
        <Property id="background" value="0.08 0.09 0.12 1"/>
        <Property id="shading" value="phong"/>
        <Property id="gradient" value="central"/>
        <Property id="ks" value="0.3"/>
        <Property id="shininess" value="30"/>
        <Property id="light" value="type=point;position=-0.2 0.7 0.4;ambient=0.25 0.25 0.25;diffuse=1 1 1;specular=0.3 0.3 0.3;attenuation=1 0 0"/>
        <Property id="depth" value="3"/>
        <Property id="hit" value="iso"/>
        <Property id="isoValue" value="0.8"/>
        <Property id="reflectivity" value="0.1"/>
        <Property id="transmissivity" value="0.9"/>
        <Property id="indexOutside" value="1"/>
        <Property id="indexInside" value="1.5"/>
        <MetaData position="100 240"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="raytrace-cornell.png"/>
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
