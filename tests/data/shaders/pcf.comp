// shadowMapLookup (lib/shadows.glsl) at a grid of (u, v) with one depth: the percentage-closer
// filter alone, for ShadowMapTest.LookupIsTheBoxFilterOfClampedTexels. SHADOW_FILTER_RADIUS
// comes from the test.
layout(local_size_x = 8, local_size_y = 8) in;
#include "lib/sampling.glsl"
layout(binding = 2) uniform sampler3D volume;
layout(binding = 3) uniform sampler1D transferFunction;
uniform vec3 volumeDims;
uniform mat4 textureToWorld;
#define SHADOW_MODE SHADOW_MAP
#include "lib/shadows.glsl"
layout(r32f, binding = 0) uniform writeonly image2D result;
uniform float depth;
uniform vec2 jitter;  // where in its result texel a query sits

void main() {
    beginHoisting(gl_NumWorkGroups.x > 0u);
    beginShadows();
    ivec2 q = ivec2(gl_GlobalInvocationID.xy);
    vec2 uv = (vec2(q) + jitter) / vec2(imageSize(result));
    imageStore(result, q, vec4(shadowMapLookup(vec3(uv, depth)), 0.0, 0.0, 1.0));
}
