<?xml version="1.0" encoding="UTF-8"?>
<LucentNetwork version="1">
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="hexagon"/>
    </Processor>
    <Processor type="Raycaster" name="raycaster">
        <Property id="samplingRate" value="1000"/>
    </Processor>
    <Processor type="ImageWriter" name="writer"/>
    <Connection from="source.volume" to="writer.image"/>
</LucentNetwork>
