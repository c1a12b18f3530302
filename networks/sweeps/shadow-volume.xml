<?xml version="1.0" encoding="UTF-8"?>
<!-- Error against time over the shadow volume's resolution (cells along the longest axis),
     against the exact alpha shadows. -->
<LucentSweep version="1" network="../cornell-shadows.xml" reference="cpu" frames="3" size="128x128">
    <Vary property="raycaster.shadows" values="shadowVolume"/>
    <Vary property="shadowvolume.resolution" values="8,16,32,64,128"/>
</LucentSweep>
