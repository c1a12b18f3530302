// The rays of a light map (ShadowMapper, DeepShadowMapper): texel (x, y) of a W x H map casts
// the LightFrame ray of uv = ((x + 0.5) / W, (y + 0.5) / H), clipped to the volume's box.
// Depth s along the ray is the LightFrame depth (world units). Uniforms: lib/lightspace.glsl's
// and worldToTexture, set by setLightRayUniforms (core/shadinguniforms.h).
#pragma once
#include "lib/box.glsl"
#include "lib/lightspace.glsl"

uniform mat4 worldToTexture;

// The ray of map coordinate uv in texture space, q(s) = o + s d for the LightFrame depth s,
// and the depths [s0, s1] inside [0,1]^3 (s0 >= 0). False when it misses the box. An axis
// with d = 0 keeps the ray when o lies within the slab.
bool lightRayInVolume(vec2 uv, out vec3 o, out vec3 d, out float s0, out float s1) {
    vec3 ow, dw;
    lightRay(uv, ow, dw);
    o = (worldToTexture * vec4(ow, 1.0)).xyz;
    d = (worldToTexture * vec4(dw, 0.0)).xyz;
    for (int i = 0; i < 3; ++i)
        if (d[i] == 0.0 && (o[i] < 0.0 || o[i] > 1.0)) return false;
    s0 = max(0.0, boxEntry(o, d, vec3(0.0), vec3(1.0)));
    s1 = boxExit(o, d, vec3(0.0), vec3(1.0));
    return s1 > s0;
}
