<?xml version="1.0" encoding="UTF-8"?>
<!-- A mirror torus: its inner side sees itself, so every generation of secondary rays adds
     reflections of reflections (depth 3). The field is smooth and its gradient known exactly
     (the reference's analytic normals), which makes it the scene of the gradient x depth sweep
     networks/sweeps/raytrace-gradients.xml (docs/raytracing.md). -->
<LucentNetwork version="1">
    <Settings imageSize="256 256"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="torus"/>
        <Property id="size" value="64"/>
        <MetaData position="0 0"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 0 0 0 0; 0.35 0 0 0 0; 0.6 0.95 0.75 0.45 0.6; 1 0.95 0.75 0.45 1"/>
        <MetaData position="200 0"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=0.3 1.3 3.1;center=0 0 0;up=0 1 0;fovy=34"/>
        <MetaData position="0 120"/>
    </Processor>
    <Processor type="RayTracer" name="raytracer">
        <Property id="samplingRate" value="4"/>
        <Property id="background" value="0.08 0.09 0.12 1"/>
        <Property id="shading" value="phong"/>
        <Property id="gradient" value="central"/>
        <Property id="ks" value="0.3"/>
        <Property id="shininess" value="30"/>
        <Property id="light" value="type=point;position=-0.2 0.7 0.4;ambient=0.25 0.25 0.25;diffuse=1 1 1;specular=0.3 0.3 0.3;attenuation=1 0 0"/>
        <Property id="depth" value="3"/>
        <Property id="hit" value="iso"/>
        <Property id="isoValue" value="0.5"/>
        <Property id="reflectivity" value="0.6"/>
        <Property id="transmissivity" value="0"/>
        <Property id="indexOutside" value="1"/>
        <Property id="indexInside" value="1.5"/>
        <Property id="environment" value="gradient"/>
        <MetaData position="100 240"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="raytrace-torus.png"/>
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
