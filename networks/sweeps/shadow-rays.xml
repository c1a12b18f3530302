<?xml version="1.0" encoding="UTF-8"?>
<!-- Error against time over the shadow-ray step (samples per voxel length along shadow rays),
     opaque and alpha, on the Cornell volume against the exact reference. -->
<LucentSweep version="1" network="../cornell-shadows.xml" reference="cpu" frames="3" size="128x128">
    <Vary property="raycaster.shadows" values="alphaRays,opaqueRays"/>
    <Vary property="raycaster.shadowSamplingRate" values="0.125,0.25,0.5,1,2,4"/>
</LucentSweep>
