<?xml version="1.0" encoding="UTF-8"?>
<!-- Entry and exit points of a box as float EXR images: rgb = texture coordinates. -->
<LucentNetwork version="1">
    <Settings imageSize="64 64"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="sphere"/>
        <Property id="size" value="16"/>
    </Processor>
    <Processor type="EntryExitPoints" name="eep">
        <Property id="camera" value="eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=2.5"/>
    </Processor>
    <Processor type="ImageWriter" name="entryWriter">
        <Property id="file" value="entry.exr"/>
    </Processor>
    <Processor type="ImageWriter" name="exitWriter">
        <Property id="file" value="exit.exr"/>
    </Processor>
    <Connection from="source.volume" to="eep.volume"/>
    <Connection from="eep.entry" to="entryWriter.image"/>
    <Connection from="eep.exit" to="exitWriter.image"/>
</LucentNetwork>
