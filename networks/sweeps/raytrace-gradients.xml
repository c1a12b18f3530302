<?xml version="1.0" encoding="UTF-8"?>
<!-- Gradient estimator x recursion depth for the ray tracer (the seed's forward-difference
     against Sobel comparison): the mirror torus, whose inner side reflects itself, so the
     normal at each hit bends every later generation. The reference traces the same rays with
     the torus's analytic normals and converged hits (docs/raytracing.md). -->
<LucentSweep version="1" network="../raytrace-torus.xml" reference="cpu" frames="3" size="128x128">
    <Vary property="raytracer.depth" values="0,1,2,3"/>
    <Vary property="raytracer.gradient" values="forward,central,sobel,filteredSobel"/>
</LucentSweep>
