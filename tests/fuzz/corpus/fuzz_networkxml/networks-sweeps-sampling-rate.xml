<?xml version="1.0" encoding="UTF-8"?>
<!-- Error against time over the sampling rate (samples per voxel length) on the Phong-shaded
     Marschner-Lobb signal, measured against the converged CPU reference. -->
<LucentSweep version="1" network="../marschner-lobb-phong.xml" reference="cpu" frames="3" size="128x128">
    <Vary property="raycaster.samplingRate" values="0.25,0.5,1,2,4,8"/>
</LucentSweep>
