// Shadow rays in texture space (docs/shadows.md, "Shadow rays"): from a sample toward the
// light, starting shadowBias voxel lengths away from it, to the light or the box face.
// Needs lib/sampling.glsl, the samplers `volume` and `transferFunction` and `volumeDims`.
// Uniforms are set by setShadowRayUniforms (core/shadinguniforms.h).
#pragma once
#include "lib/box.glsl"
#include "lib/compositing.glsl"
#include "lib/hoisting.glsl"

uniform int shadowLightIsPoint;  // 1: shadowLight is a position, 0: a direction to the light
uniform vec3 shadowLight;        // texture space
uniform float shadowRate;        // samples per voxel length along the shadow ray
uniform float shadowThreshold;   // opaque rays: the opacity that blocks the light
uniform float shadowBias;        // voxel lengths between the sample and the ray's start

// The uniforms above and volumeDims, read once per invocation by beginShadowRays() (after
// beginHoisting(); lib/hoisting.glsl): shadow rays run inside the sampling loop.
bool shadowFromPoint = false;
vec3 shadowLightAt = vec3(0.0);
float shadowRayRate = 0.0, shadowRayThreshold = 0.0, shadowRayBias = 0.0;
vec3 shadowDims = vec3(0.0);
#ifdef LOOP_BUDGET
// llvmpipe ends every loop of a shader invocation for good once its loops together have run
// 65535 iterations (Mesa's gallivm loop limiter; docs/performance.md, "llvmpipe's loop
// limit"): the lanes then do nothing more, and the pixel comes out wrong. A pixel's shadow
// rays can take it there (a faint transfer function: hundreds of shaded samples, each with a
// shadow ray through the volume). With LOOP_BUDGET (the Raycaster's and the RayTracer's
// passes on llvmpipe, where the worst case reaches the limit) the shadow rays count their
// iterations, and a ray that could pass loopBudget is not cast: its sample keeps the last
// ray's visibility, and the pixel counts in the statistic loopLimitPixels.
uniform int loopBudget;  // 65535 less what the primary ray's own loops may take
int rayLoopBudget = 0;
int loopIterations = 0;  // this lane's shadow-ray loop iterations so far, with slack (below)
bool loopBudgetExceeded = false;
float loopLastVisibility = 1.0;
#endif

void beginShadowRays() {
#ifdef LOOP_BUDGET
    rayLoopBudget = hoisted(loopBudget);
#endif
    shadowFromPoint = hoisted(shadowLightIsPoint) != 0;
    shadowLightAt = hoisted(shadowLight);
    shadowRayRate = hoisted(shadowRate);
    shadowRayThreshold = hoisted(shadowThreshold);
    shadowRayBias = hoisted(shadowBias);
    shadowDims = hoisted(volumeDims);
}

#ifndef SKIP_ENDS
#define SKIP_ENDS 0
#endif

const int MAX_SHADOW_SAMPLES = 1 << 16;
// Alpha rays stop once the light is dimmed below this (the rest changes it by less).
const float SHADOW_MIN_TRANSMITTANCE = 1e-4;

// The unit-voxel direction u (|u * volumeDims| = 1) of the texture-space vector v toward the
// light, and v's length in voxel lengths. False (u = 0) where v has no direction.
bool shadowDirection(vec3 v, out vec3 u, out float vLen) {
    vLen = length(v * shadowDims);
    bool some = vLen > 1e-12;
    u = some ? v / vLen : vec3(0.0);
    return some;
}

// The start of p's shadow ray, its unit-voxel direction u (|u * volumeDims| = 1) and its
// length in voxel lengths. False when the light is closer than the bias, or the start lies
// outside the box (nothing can shadow it then: the box is convex).
bool shadowRay(vec3 p, out vec3 start, out vec3 u, out float lengthVoxels) {
    start = p;
    u = vec3(0.0);
    lengthVoxels = 0.0;
    vec3 v = shadowFromPoint ? shadowLightAt - p : shadowLightAt;
    float vLen;
    if (!shadowDirection(v, u, vLen)) return false;  // the light sits on the sample
    float toLight = shadowFromPoint ? vLen : 1e30;
    if (shadowRayBias >= toLight) return false;
    start = p + u * shadowRayBias;
    if (any(lessThan(start, vec3(0.0))) || any(greaterThan(start, vec3(1.0)))) return false;
    lengthVoxels = min(boxExit(start, u, vec3(0.0), vec3(1.0)), toLight - shadowRayBias);
    return lengthVoxels > 0.0;
}

// (1 - a)^dt for a whole shadow-ray step: with SHADOW_FIXED_STEP m, dt = 2^-m and the power
// is powerOfTwoRoot's m square roots (or -m squarings).
float shadowStepTransmittance(float a, float dt) {
    float t = max(1.0 - a, 0.0);
#ifdef SHADOW_FIXED_STEP
    return powerOfTwoRoot(t, SHADOW_FIXED_STEP);  // lib/compositing.glsl
#else
    return pow(t, dt);
#endif
}

// The light's visibility along p's shadow ray (midpoint rule). opaque: 0 once a sample
// reaches shadowThreshold, else 1. Otherwise the transmittance prod (1 - a_i)^dt.
// SHADOW_FIXED_STEP m (the shadow rays' rate is 2^m: Raycaster::definesFor, ShadowVolume):
// whole steps of 2^-m voxels, then one partial step at the end, as FIXED_STEP divides the
// primary rays (raycaster.frag); otherwise n equal steps.
float shadowRayVisibilityCast(vec3 p, bool opaque) {
    vec3 o, u;
    float len;
    if (!shadowRay(p, o, u, len)) return 1.0;
#ifdef SHADOW_FIXED_STEP
    int n = int(min(floor(len * shadowRayRate), float(MAX_SHADOW_SAMPLES)));
    float dt = 1.0 / shadowRayRate;  // exact: a power of two
    float lastDt = len - float(n) * dt;
    float perUnit = len * shadowRayRate;  // samples per unit of u * len
#else
    int n = int(clamp(ceil(len * shadowRayRate), 1.0, float(MAX_SHADOW_SAMPLES)));
    float dt = len / float(n);
    float perUnit = float(n);
#endif
#ifdef LOOP_BUDGET
    // Every loop iteration of a ray's search and sampling moves it on by a sample or more,
    // but for the one at which each search stops: at most n + 3 of this lane's. The limiter
    // counts the SIMD group's iterations, though, and a group's shadow rays run as long as
    // its longest: twice that is slack for lanes whose rays are shorter than their
    // neighbours', not a bound (docs/performance.md).
    int cost = 2 * (n + 3);
    if (loopIterations + cost > rayLoopBudget) {
        loopBudgetExceeded = true;
        return loopLastVisibility;
    }
    loopIterations += cost;
#endif
    float T = 1.0;
    int first = 0, end = n;
#ifdef SKIP_EMPTY
    // Transparent bricks dim nothing and block nothing (unless a threshold of 0 makes every
    // sample block): the ray jumps over them on its own sample grid, as the primary rays do,
    // at its ends only where they do (SKIP_ENDS: raycaster.frag).
    bool skip = !opaque || shadowRayThreshold > 0.0;
#if SKIP_ENDS
    if (skip) skipEmptyEnds(o, u * len, n, perUnit, first, end);
#else
    JumpRay emptyRay = jumpRay(o, u);  // for the brick jumps in the loop
#endif
#endif
    for (int i = first; i < end; ++i) {
        vec3 q = o + u * ((float(i) + 0.5) * dt);
#if defined(SKIP_EMPTY) && !SKIP_ENDS
        vec3 lo, hi;
        if (skip && emptyAhead(emptyRay, q, lo, hi)) {
            i = lastSampleInBrick(boxExit(emptyRay.box, lo, hi) / dt, i, n);
            continue;
        }
#endif
        float a = opacityAt(volume, transferFunction, q);
        if (opaque) {
            if (a >= shadowRayThreshold) return 0.0;
        } else if (a > 0.0) {
            T *= shadowStepTransmittance(a, dt);
            if (T < SHADOW_MIN_TRANSMITTANCE) break;
        }
    }
#ifdef SHADOW_FIXED_STEP
    // The partial step, at its centre, unless the light is already dimmed out.
    if (lastDt > 0.0 && !(T < SHADOW_MIN_TRANSMITTANCE)) {
        float a = opacityAt(volume, transferFunction, o + u * (float(n) * dt + 0.5 * lastDt));
        if (opaque) {
            if (a >= shadowRayThreshold) return 0.0;
        } else if (a > 0.0) {
            T *= pow(max(1.0 - a, 0.0), lastDt);
        }
    }
#endif
    return T;
}

// shadowRayVisibilityCast, whose result LOOP_BUDGET keeps for the samples whose rays it
// does not cast.
float shadowRayVisibility(vec3 p, bool opaque) {
#ifdef LOOP_BUDGET
    loopLastVisibility = shadowRayVisibilityCast(p, opaque);
    return loopLastVisibility;
#else
    return shadowRayVisibilityCast(p, opaque);
#endif
}
