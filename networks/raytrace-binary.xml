<?xml version="1.0" encoding="UTF-8"?>
<!-- A binary object as glass: the hollow cube of the procedural "cube-in-cube" (values 0
     and 1 only, faces on voxel boundaries), refracting with n = 1.33 and reflecting 20%,
     depth 3, against a sky gradient; normals by the filtered Sobel operator, which the
     binary data need (docs/raytracing.md). -->
<LucentNetwork version="1">
    <Settings imageSize="256 256"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="cube-in-cube"/>
        <Property id="size" value="48"/>
        <MetaData position="0 0"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 0 0 0 0; 0.3 0 0 0 0; 0.5 0.6 0.85 1 0.04; 1 0.6 0.85 1 0.04"/>
        <MetaData position="200 0"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=1.6 1.3 2.8;center=0 0 0;up=0 1 0;fovy=34"/>
        <MetaData position="0 120"/>
    </Processor>
    <Processor type="RayTracer" name="raytracer">
        <Property id="samplingRate" value="2"/>
        <Property id="background" value="0.08 0.09 0.12 1"/>
        <Property id="shading" value="phong"/>
        <Property id="gradient" value="filteredSobel"/>
        <Property id="ks" value="0.3"/>
        <Property id="shininess" value="30"/>
        <Property id="light" value="type=point;position=-0.2 0.7 0.4;ambient=0.25 0.25 0.25;diffuse=1 1 1;specular=0.3 0.3 0.3;attenuation=1 0 0"/>
        <Property id="depth" value="3"/>
        <Property id="hit" value="iso"/>
        <Property id="isoValue" value="0.5"/>
        <Property id="reflectivity" value="0.2"/>
        <Property id="transmissivity" value="0.8"/>
        <Property id="indexOutside" value="1"/>
        <Property id="indexInside" value="1.33"/>
        <Property id="environment" value="gradient"/>
        <MetaData position="100 240"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="raytrace-binary.png"/>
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
