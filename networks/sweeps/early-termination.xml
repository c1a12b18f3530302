<?xml version="1.0" encoding="UTF-8"?>
<!-- Error against time over the early-ray-termination threshold on the Phong-shaded MRI
     (mricron's ch2), against the converged CPU reference, which never stops early. -->
<LucentSweep version="1" network="../mri-phong.xml" reference="cpu" frames="3" size="256x256">
    <Vary property="raycaster.ertThreshold" values="0.9,0.95,0.99,0.999,1"/>
</LucentSweep>
