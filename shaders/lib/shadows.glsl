// The light's visibility at a sample, by the technique SHADOW_MODE selects (docs/shadows.md):
//   SHADOW_NONE 0, SHADOW_OPAQUE_RAYS 1, SHADOW_ALPHA_RAYS 2, SHADOW_MAP 3,
//   SHADOW_DEEP_MAP 4, SHADOW_VOLUME 5.
// Every technique looks at the point p' = shadowRay's start: the sample moved shadowBias
// voxel lengths toward the light. Visibility multiplies the diffuse and specular terms.
// Needs lib/sampling.glsl, `volume`, `transferFunction`, `volumeDims` and, for the map
// techniques, `textureToWorld`.
#pragma once
#include "lib/hoisting.glsl"

#define SHADOW_NONE 0
#define SHADOW_OPAQUE_RAYS 1
#define SHADOW_ALPHA_RAYS 2
#define SHADOW_MAP 3
#define SHADOW_DEEP_MAP 4
#define SHADOW_VOLUME 5

#ifndef SHADOW_MODE
#define SHADOW_MODE SHADOW_NONE
#endif

#if SHADOW_MODE != SHADOW_NONE
#include "lib/shadowrays.glsl"
#endif

#if SHADOW_MODE == SHADOW_MAP || SHADOW_MODE == SHADOW_DEEP_MAP
#include "lib/lightspace.glsl"
mat4 shadowTextureToWorld = mat4(0.0);  // textureToWorld, read once (beginShadows)
#endif

#if SHADOW_MODE == SHADOW_MAP
layout(binding = 5) uniform sampler2D shadowMapDepth;  // GL_CLAMP_TO_EDGE (Texture2D's default)
// The percentage-closer filter's radius r, over (2r + 1)^2 texels (ShadowMap::filterRadius,
// set by the Raycaster with the map): compile-time, so that its taps unroll. A loop over a
// uniform radius is a real loop on llvmpipe: there the eight taps a 3x3 filter adds to one
// clamped texelFetch cost about a fifth of the unshadowed frame (docs/notes.md).
#ifndef SHADOW_FILTER_RADIUS
#error "SHADOW_MODE == SHADOW_MAP needs SHADOW_FILTER_RADIUS (the map's filterRadius)"
#endif
ivec2 shadowMapSize = ivec2(0);   // the map's size and its inverse, read once (beginShadows)
vec2 shadowMapTexel = vec2(0.0);

// Percentage-closer filtering of the map at (u, v, depth) uvd, inside the map: the fraction
// of the texels c + (x, y), |x|, |y| <= r, clamped to the map, whose depth is at or beyond
// the sample's, c the texel holding (u, v).
float shadowMapLookup(vec3 uvd) {
    ivec2 size = shadowMapSize;
    ivec2 c = clamp(ivec2(floor(uvd.xy * vec2(size))), ivec2(0), size - 1);
    const int r = SHADOW_FILTER_RADIUS;
#if SHADOW_FILTER_RADIUS == 0
    return uvd.z <= texelFetch(shadowMapDepth, c, 0).r ? 1.0 : 0.0;
#else
    // One textureGather per 2x2 texels, at the corner between columns c - r + 2a and
    // c - r + 2a + 1 (rows likewise): half a texel from where its footprint would change,
    // and the sampler's edge clamp is the clamp above. The last gather of a row or column
    // reaches one texel beyond c + r, which it leaves out. Its components are the texels
    // (i0, j1), (i1, j1), (i1, j0), (i0, j0) (GLSL 4.50, 8.9.4).
    float lit = 0.0;
    for (int b = 0; b <= r; ++b)
        for (int a = 0; a <= r; ++a) {
            vec2 corner = vec2(c + ivec2(2 * a - r + 1, 2 * b - r + 1)) * shadowMapTexel;
            vec4 occluders = textureGather(shadowMapDepth, corner);
            float i1 = a < r ? 1.0 : 0.0, j1 = b < r ? 1.0 : 0.0;
            lit += dot(vec4(lessThanEqual(vec4(uvd.z), occluders)), vec4(j1, i1 * j1, i1, 1.0));
        }
    float k = float(2 * r + 1);
    return lit / (k * k);
#endif
}

float shadowMapVisibility(vec3 start) {
    vec3 uvd;
    if (!lightProject((shadowTextureToWorld * vec4(start, 1.0)).xyz, uvd)) return 1.0;
    return shadowMapLookup(uvd);
}
#endif

#if SHADOW_MODE == SHADOW_DEEP_MAP
layout(binding = 5) uniform sampler3D deepShadowPoints;  // RG32F (depth, T) at (layer, x, y)
uniform int deepShadowLayers;
int deepLayers = 0;            // deepShadowLayers and the map's size, read once (beginShadows)
ivec2 deepMapSize = ivec2(0);
// 1: bilinear between four texels, 0: the nearest texel. A compile-time switch: llvmpipe paid
// about 30% of the frame for the unused bilinear code behind a uniform branch (notes.md).
#ifndef DEEP_SHADOW_BILINEAR
#define DEEP_SHADOW_BILINEAR 1
#endif

// The piecewise-linear transmittance of texel `t` at depth d: 1 before the first point, the
// last point's value after the last, linear between the two points around d. Depths do not
// decrease along the layers (unused layers hold DeepShadowMap::kUnused), so a binary search
// finds the first point at or beyond d: 1 + log2(layers) fetches.
float deepShadowTexel(ivec2 t, float d) {
    vec2 a = texelFetch(deepShadowPoints, ivec3(0, t), 0).rg;
    if (a.x >= d) return 1.0;  // before the first point, or a ray that missed the volume
    int lo = 0, hi = deepLayers;  // depth[lo] < d <= depth[hi] (hi = layers: none)
    vec2 b = a;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        vec2 cp = texelFetch(deepShadowPoints, ivec3(mid, t), 0).rg;
        if (cp.x >= d) {
            hi = mid;
            b = cp;
        } else {
            lo = mid;
            a = cp;
        }
    }
    if (hi == deepLayers) return a.y;
    float span = b.x - a.x;
    return span > 0.0 ? mix(a.y, b.y, clamp((d - a.x) / span, 0.0, 1.0)) : b.y;
}

// Bilinear between the four texels around (u, v) (each evaluated at the depth), or the
// nearest texel; uvd inside the map.
float deepShadowLookup(vec3 uvd) {
    ivec2 size = deepMapSize;
#if !DEEP_SHADOW_BILINEAR
    return deepShadowTexel(clamp(ivec2(uvd.xy * vec2(size)), ivec2(0), size - 1), uvd.z);
#else
    vec2 f = uvd.xy * vec2(size) - 0.5;
    ivec2 i0 = ivec2(floor(f));
    vec2 w = f - vec2(i0);
    ivec2 a = clamp(i0, ivec2(0), size - 1), b = clamp(i0 + 1, ivec2(0), size - 1);
    float t00 = deepShadowTexel(a, uvd.z), t10 = deepShadowTexel(ivec2(b.x, a.y), uvd.z);
    float t01 = deepShadowTexel(ivec2(a.x, b.y), uvd.z), t11 = deepShadowTexel(b, uvd.z);
    return mix(mix(t00, t10, w.x), mix(t01, t11, w.x), w.y);
#endif
}

float deepShadowVisibility(vec3 start) {
    vec3 uvd;
    if (!lightProject((shadowTextureToWorld * vec4(start, 1.0)).xyz, uvd)) return 1.0;
    return deepShadowLookup(uvd);
}
#endif

// LIGHT_AFFINE (set by the Raycaster for a directional light, whose map is orthographic): the
// shadow ray's start is the sample moved by a constant, and the map's (u, v, depth) is affine
// in it, so along a ray p = o + s d they step by a constant. beginLightRay(o, d) once per ray,
// then lightVisibilityAlong(p, s) instead of lightVisibility(p): no shadow-ray set-up and no
// projection per sample.
#ifndef LIGHT_AFFINE
#define LIGHT_AFFINE 0
#endif
#if LIGHT_AFFINE && (SHADOW_MODE == SHADOW_MAP || SHADOW_MODE == SHADOW_DEEP_MAP)
#define LIGHT_MAP_AFFINE 1
uniform mat4 textureToLightMap;  // texture position to (u, v, depth): LightFrame::orthographicProjection
vec3 lightBiasOffset = vec3(0.0);  // the shadow ray's start minus the sample
vec3 lightUvd0 = vec3(0.0);        // (u, v, depth) of the ray's start at s = 0
vec3 lightUvdStep = vec3(0.0);     // and their change per unit s
bool lightRayUnlit = false;        // no direction to the light: every sample sees it

void beginLightRay(vec3 o, vec3 d) {
    // shadowRay's start for a directional light: p + u shadowBias, u the unit-voxel direction.
    vec3 u;
    float vLen;
    lightRayUnlit = !shadowDirection(shadowLight, u, vLen);
    lightBiasOffset = u * shadowBias;
    lightUvd0 = (textureToLightMap * vec4(o + lightBiasOffset, 1.0)).xyz;
    lightUvdStep = mat3(textureToLightMap) * d;
}

float lightVisibilityAlong(vec3 p, float s) {
    // Written as "not inside", so that NaN coordinates count as outside (lit), as in
    // shadowRay and lightProject.
    vec3 start = p + lightBiasOffset;
    if (lightRayUnlit || !(all(greaterThanEqual(start, vec3(0.0))) && all(lessThanEqual(start, vec3(1.0)))))
        return 1.0;
    vec3 uvd = lightUvd0 + lightUvdStep * s;
    if (!(all(greaterThanEqual(uvd.xy, vec2(0.0))) && all(lessThanEqual(uvd.xy, vec2(1.0))))) return 1.0;
#if SHADOW_MODE == SHADOW_MAP
    return shadowMapLookup(uvd);
#else
    return deepShadowLookup(uvd);
#endif
}
#else
#define LIGHT_MAP_AFFINE 0
#endif

#if SHADOW_MODE == SHADOW_VOLUME
layout(binding = 5) uniform sampler3D shadowVolumeTransmittance;
// Voxel lengths the lookup moves on towards the light beyond the bias: max(0, cell - bias),
// cell the grid's largest cell extent in voxels (set by the Raycaster; docs/shadows.md).
uniform float shadowVolumeOffset;
float shadowVolumeReach = 0.0;  // shadowVolumeOffset, read once (beginShadows)
#endif

// Reads the uniforms of the light's visibility once per invocation (lib/hoisting.glsl), after
// beginHoisting(): every shaded sample asks for it.
void beginShadows() {
#if SHADOW_MODE != SHADOW_NONE
    beginShadowRays();
#endif
#if SHADOW_MODE == SHADOW_MAP || SHADOW_MODE == SHADOW_DEEP_MAP
    beginLightSpace();
    shadowTextureToWorld = hoisted(textureToWorld);
#endif
#if SHADOW_MODE == SHADOW_MAP
    shadowMapSize = hoisted(textureSize(shadowMapDepth, 0));
    shadowMapTexel = 1.0 / vec2(shadowMapSize);
#elif SHADOW_MODE == SHADOW_DEEP_MAP
    deepLayers = hoisted(deepShadowLayers);
    deepMapSize = hoisted(textureSize(deepShadowPoints, 0)).yz;
#elif SHADOW_MODE == SHADOW_VOLUME
    shadowVolumeReach = hoisted(shadowVolumeOffset);
#endif
}

float lightVisibility(vec3 p) {
#if SHADOW_MODE == SHADOW_NONE
    return 1.0;
#elif SHADOW_MODE == SHADOW_OPAQUE_RAYS
    return shadowRayVisibility(p, true);
#elif SHADOW_MODE == SHADOW_ALPHA_RAYS
    return shadowRayVisibility(p, false);
#else
    vec3 start, u;
    float len;
    if (!shadowRay(p, start, u, len)) return 1.0;
#if SHADOW_MODE == SHADOW_MAP
    return shadowMapVisibility(start);
#elif SHADOW_MODE == SHADOW_DEEP_MAP
    return deepShadowVisibility(start);
#else
    // Trilinear interpolation reaches one cell around the lookup: moved on by shadowVolumeOffset,
    // it does not blend the transmittance inside the surface's own material into it.
    vec3 q = start + u * min(shadowVolumeReach, len);
    return clamp(texture(shadowVolumeTransmittance, q).r, 0.0, 1.0);
#endif
#endif
}
