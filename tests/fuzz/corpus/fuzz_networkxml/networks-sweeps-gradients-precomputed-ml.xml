<?xml version="1.0" encoding="UTF-8"?>
<!-- Precomputed gradients on Marschner-Lobb, one GradientPrecompute method per point: the
     filter's cost is paid once per volume, so every point costs the same per frame. -->
<LucentSweep version="1" network="../marschner-lobb-precomputed.xml" reference="cpu" frames="3" size="128x128">
    <Vary property="raycaster.gradient" values="precomputed"/>
    <Vary property="gradients.method" values="forward,backward,central,sobel,filteredSobel"/>
</LucentSweep>
