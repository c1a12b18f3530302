<?xml version="1.0" encoding="UTF-8"?>
<!-- A Cornell-box volume lit by a point light under its ceiling (inside the volume, so the
     shadow maps look in every direction): the sphere shadows the floor and the walls. Every shadow
     technique connected: `raycaster.shadows` picks one, and the evaluator runs only the
     producer that technique reads (docs/shadows.md). The sweeps in sweeps/shadow-*.xml use it. -->
<LucentNetwork version="1">
    <Settings imageSize="256 256"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="cornell"/>
        <Property id="size" value="64"/>
        <MetaData position="0 0"/>
    </Processor>
    <Processor type="TransferFunction" name="tf">
        <Property id="keys" value="0 0 0 0 0; 0.15 0 0 0 0; 0.25 1 0.25 0.2 0.5; 0.5 0.25 1 0.3 0.5; 0.75 0.9 0.9 0.85 0.5; 1 1 0.9 0.4 0.9"/>
        <MetaData position="200 0"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=0.3 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38"/>
        <MetaData position="0 120"/>
    </Processor>
    <Processor type="ShadowMapper" name="shadowmapper">
        <Property id="light" value="type=point;position=-0.2 0.7 0.4;ambient=0.15 0.15 0.15;diffuse=1 1 1;specular=0.3 0.3 0.3;attenuation=1 0 0"/>
        <Property id="resolution" value="512"/>
        <Property id="threshold" value="0.7"/>
        <Property id="samplingRate" value="4"/>
        <Property id="filterSize" value="3"/>
        <MetaData position="200 120"/>
    </Processor>
    <Processor type="DeepShadowMapper" name="deepshadowmapper">
        <Property id="light" value="type=point;position=-0.2 0.7 0.4;ambient=0.15 0.15 0.15;diffuse=1 1 1;specular=0.3 0.3 0.3;attenuation=1 0 0"/>
        <Property id="resolution" value="256"/>
        <Property id="layers" value="16"/>
        <Property id="errorBound" value="0.01"/>
        <Property id="samplingRate" value="4"/>
        <MetaData position="400 120"/>
    </Processor>
    <Processor type="ShadowVolume" name="shadowvolume">
        <Property id="light" value="type=point;position=-0.2 0.7 0.4;ambient=0.15 0.15 0.15;diffuse=1 1 1;specular=0.3 0.3 0.3;attenuation=1 0 0"/>
        <Property id="resolution" value="64"/>
        <Property id="samplingRate" value="4"/>
        <Property id="format" value="float32"/>
        <MetaData position="600 120"/>
    </Processor>
    <Processor type="Raycaster" name="raycaster">
        <Property id="samplingRate" value="4"/>
        <Property id="background" value="0.08 0.09 0.12 1"/>
        <Property id="shading" value="phong"/>
        <Property id="ks" value="0.3"/>
        <Property id="shininess" value="30"/>
        <Property id="light" value="type=point;position=-0.2 0.7 0.4;ambient=0.15 0.15 0.15;diffuse=1 1 1;specular=0.3 0.3 0.3;attenuation=1 0 0"/>
        <Property id="shadows" value="alphaRays"/>
        <Property id="shadowSamplingRate" value="2"/>
        <Property id="shadowThreshold" value="0.7"/>
        <MetaData position="100 240"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="cornell-shadows.png"/>
        <MetaData position="100 360"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="source.volume" to="raycaster.volume"/>
    <Connection from="source.volume" to="shadowmapper.volume"/>
    <Connection from="source.volume" to="deepshadowmapper.volume"/>
    <Connection from="source.volume" to="shadowvolume.volume"/>
    <Connection from="tf.tf" to="raycaster.tf"/>
    <Connection from="tf.tf" to="shadowmapper.tf"/>
    <Connection from="tf.tf" to="deepshadowmapper.tf"/>
    <Connection from="tf.tf" to="shadowvolume.tf"/>
    <Connection from="eep.entry" to="raycaster.entry"/>
    <Connection from="eep.exit" to="raycaster.exit"/>
    <Connection from="shadowmapper.shadowMap" to="raycaster.shadowMap"/>
    <Connection from="deepshadowmapper.deepShadowMap" to="raycaster.deepShadowMap"/>
    <Connection from="shadowvolume.shadowVolume" to="raycaster.shadowVolume"/>
    <Connection from="raycaster.image" to="writer.image"/>
    <Link a="eep.camera" b="raycaster.camera"/>
    <Link a="shadowmapper.light" b="raycaster.light"/>
    <Link a="deepshadowmapper.light" b="raycaster.light"/>
    <Link a="shadowvolume.light" b="raycaster.light"/>
    <Link a="shadowmapper.threshold" b="raycaster.shadowThreshold"/>
</LucentNetwork>
