<?xml version="1.0" encoding="UTF-8"?>
<LucentNetwork version="1">
    <Settings imageSize="64 32"/>
    <Processor type="FuzzAll" name="a">
        <Property id="flag" value="true"/>
        <Property id="count" value="-7"/>
        <Property id="amount" value="1e-3"/>
        <Property id="position" value="1 2 3"/>
        <Property id="color" value="#ff8000"/>
        <Property id="mode" value="b"/>
        <Property id="text" value="a &amp; b"/>
        <Property id="input" value="data/v.nrrd"/>
        <Property id="tf" value="0 0 0 0 0; 0.5 1 0.5 0 0.25; 1 1 1 1 1"/>
        <Property id="camera" value="eye=0 0 3;center=0 0 0;up=0 1 0;fovy=40;projection=orthographic;orthoHeight=2"/>
        <Property id="light" value="type=directional;position=1 1 1;ambient=0.1 0.1 0.1;attenuation=1 0 0"/>
        <MetaData x="10" y="20"/>
    </Processor>
    <Processor type="FuzzAll" name="b"/>
    <Connection from="a.out" to="b.in"/>
    <Link a="a.camera" b="b.camera"/>
    <Link a="b.tf" b="a.tf"/>
</LucentNetwork>
