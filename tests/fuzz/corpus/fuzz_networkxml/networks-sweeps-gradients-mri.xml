<?xml version="1.0" encoding="UTF-8"?>
<!-- The five on-the-fly gradient methods and precomputed Sobel gradients on the real MRI
     (mricron's ch2), where the CPU reference takes central differences of the
     double-precision trilinear field. -->
<LucentSweep version="1" network="../mri-precomputed.xml" reference="cpu" frames="3" size="128x128">
    <Vary property="raycaster.gradient" values="forward,backward,central,sobel,filteredSobel,precomputed"/>
</LucentSweep>
