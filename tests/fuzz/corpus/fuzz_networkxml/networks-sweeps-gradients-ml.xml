<?xml version="1.0" encoding="UTF-8"?>
<!-- The five on-the-fly gradient methods and the precomputed gradient texture on the
     Phong-shaded Marschner-Lobb signal, whose analytic gradient the CPU reference uses. The
     network feeds a GradientPrecompute into the raycaster, which only reads it for
     "precomputed"; the reference is shared, since the gradient method is a quality knob. -->
<LucentSweep version="1" network="../marschner-lobb-precomputed.xml" reference="cpu" frames="3" size="128x128">
    <Vary property="raycaster.gradient" values="forward,backward,central,sobel,filteredSobel,precomputed"/>
</LucentSweep>
