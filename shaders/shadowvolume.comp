// ShadowVolume: the light's transmittance from every cell centre of a grid over the volume's
// texture space, by an alpha shadow ray without bias (lib/shadowrays.glsl; docs/shadows.md).
// SHADOW_FORMAT is the image format qualifier (r16f or r32f); SKIP_EMPTY: the rays jump over
// transparent bricks (lib/emptyspace.glsl), the same cache.
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

#include "lib/sampling.glsl"
layout(binding = 2) uniform sampler3D volume;
layout(binding = 3) uniform sampler1D transferFunction;
uniform vec3 volumeDims;
#ifdef SKIP_EMPTY
#include "lib/emptyspace.glsl"
#endif
#include "lib/shadowrays.glsl"

layout(binding = 0, SHADOW_FORMAT) uniform writeonly image3D transmittanceImage;
uniform ivec3 gridDims;

void main() {
    beginHoisting(gl_NumWorkGroups.x > 0u);  // lib/hoisting.glsl
    beginSampling();
#ifdef SKIP_EMPTY
    beginEmptySpace();
#endif
    beginShadowRays();
    ivec3 c = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(c, gridDims))) return;
    vec3 p = (vec3(c) + 0.5) / vec3(gridDims);
    imageStore(transmittanceImage, c, vec4(shadowRayVisibility(p, false)));
}
