<?xml version="1.0" encoding="UTF-8"?>
<!-- Error against time over the shadow map's resolution and its percentage-closer filter
     width, against the exact opaque shadows. -->
<LucentSweep version="1" network="../cornell-shadows.xml" reference="cpu" frames="3" size="128x128">
    <Vary property="raycaster.shadows" values="shadowMap"/>
    <Vary property="shadowmapper.resolution" values="32,64,128,256,512,1024"/>
    <Vary property="shadowmapper.filterSize" values="1,3,7"/>
</LucentSweep>
