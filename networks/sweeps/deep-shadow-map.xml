<?xml version="1.0" encoding="UTF-8"?>
<!-- Error against time over the deep shadow map's error bound and layer count (the seed's
     0.01 and 0.00005 among them), against the exact alpha shadows. -->
<LucentSweep version="1" network="../cornell-shadows.xml" reference="cpu" frames="3" size="128x128">
    <Vary property="raycaster.shadows" values="deepShadowMap"/>
    <Vary property="deepshadowmapper.errorBound" values="0.01,0.001,0.0001,0.00005"/>
    <Vary property="deepshadowmapper.layers" values="4,8,16,32"/>
</LucentSweep>
