<?xml version="1.0" encoding="UTF-8"?>
<!-- Error against time of the cheaper shaded samples on the MRI with precomputed gradients
     (mri-precomputed.xml: a point light beside the head, a perspective camera), against the
     converged CPU reference, which lights every sample exactly: the light and viewer per
     sample or at infinity (raycaster.lighting), and the gradients in float16 or in 8 bits
     with the value beside them (gradients.format). -->
<LucentSweep version="1" network="../mri-precomputed.xml" reference="cpu" frames="3" size="256x256">
    <Vary property="raycaster.lighting" values="exact,distant"/>
    <Vary property="gradients.format" values="float16,unorm8"/>
</LucentSweep>
