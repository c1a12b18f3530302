// shadowRayVisibility (lib/shadowrays.glsl) alone, for ShadowRaysTest.
// AlphaRaysFollowBeerLambertInEveryStepDivision: a directional light along +z in texture
// space, no bias, one query per texel of `result` at height z = depth(texel). The volume and
// the TF come from the test; SHADOW_FIXED_STEP where it sets one.
layout(local_size_x = 8, local_size_y = 8) in;
#include "lib/sampling.glsl"
layout(binding = 2) uniform sampler3D volume;
layout(binding = 3) uniform sampler1D transferFunction;
uniform vec3 volumeDims;
#include "lib/shadowrays.glsl"
layout(r32f, binding = 0) uniform writeonly image2D result;

void main() {
    beginHoisting(gl_NumWorkGroups.x > 0u);
    beginSampling();
    beginShadowRays();
    ivec2 q = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(result);
    // Heights that are no whole number of voxels (nor of steps) below the top face.
    vec3 p = vec3((vec2(q) + 0.5) / vec2(size), 0.013 + 0.9 * float(q.y * size.x + q.x) / float(size.x * size.y));
    imageStore(result, q, vec4(shadowRayVisibility(p, false), 0.0, 0.0, 1.0));
}
