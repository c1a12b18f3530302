// DeepShadowMapper (docs/deepshadowmaps.md): one invocation per texel of the light's map
// samples the transmittance along the texel's ray (lib/lightrays.glsl) with the midpoint rule
// of lib/shadowrays.glsl and compresses it on the fly to at most `layers` control points
// (depth, T) with the greedy algorithm of Lokovic and Veach. The CPU mirror is
// core/deepshadow.cpp (sampleTransmittance, compressTransmittance): keep the two in step.
// DSM_CAPTURE 1 also writes every sample to capturedSamples, for the tests.
// DSM_FIXED_STEP m (the rate is 2^m: DeepShadowMapper::wholeStepExponent): whole steps of 2^-m
// voxels, whose transmittance is m square roots (or -m squarings) instead of a pow, and one
// partial step at the end, as FIXED_STEP divides the Raycaster's rays; otherwise n equal steps.
// SKIP_EMPTY (not with DSM_CAPTURE): the rays jump the empty bricks before the first occupied
// one (lib/emptyspace.glsl, occupancy at unit 15), with the same points (main, below).
layout(local_size_x = 8, local_size_y = 8) in;

#include "lib/sampling.glsl"
#include "lib/lightrays.glsl"
#include "lib/compositing.glsl"

layout(binding = 0) uniform sampler3D volume;
layout(binding = 1) uniform sampler1D transferFunction;
layout(binding = 0, rg32f) uniform writeonly image3D points;  // texel (k, x, y) = point k of (x, y)
layout(std430, binding = 0) buffer Counters {
    uint overflowTexels;  // texels whose points did not fit the layers
    uint maxPointsUsed;   // the most layers a texel filled
    uint texelsInVolume;  // texels whose ray crosses the volume
};
#define SAMPLE_COUNTER_BINDING 3
#include "lib/samplecounter.glsl"
#if DSM_CAPTURE
layout(std430, binding = 1) buffer CapturedSamples { vec2 capturedSamples[]; };
// Per texel the number of samples, | 0x80000000 when the texel overflowed.
layout(std430, binding = 2) buffer CapturedCounts { uint capturedCounts[]; };
uniform int captureStride;  // samples per texel in capturedSamples
#endif

uniform ivec2 mapSize;
uniform int layers;
uniform float errorBound;
uniform float samplingRate;  // samples per voxel length
uniform vec3 volumeDims;
#ifdef SKIP_EMPTY
#include "lib/emptyspace.glsl"
#endif

const float UNUSED = 3.0e38;  // DeepShadowMap::kUnused
const float NO_SLOPE = 3.0e38;
const int MAX_STEPS = 1 << 16;

// Per invocation (initialized: Mesa warns about globals read before main assigns them).
ivec2 texel = ivec2(0);
float e = 0.0;            // the error bound, >= 0
int stored = 0;           // layers written
float lastT = 1.0;        // T of the last point written
bool overflowed = false;  // a point found no layer
int layerCount = 0;       // `layers`, read once (lib/hoisting.glsl)

// Appends a control point, with compressTransmittance's two rules: a point with T = 1
// replaces a first point with T = 1, and a last point with the T of the one before is left
// out. A point beyond the layers marks the texel overflowed.
void storePoint(vec2 p, bool last) {
    if (last && stored > 0 && p.y == lastT) return;
    if (stored == 1 && lastT == 1.0 && p.y == 1.0) {
        imageStore(points, ivec3(0, texel), vec4(p, 0.0, 0.0));
        return;
    }
    if (stored == layerCount) {
        overflowed = true;
        return;
    }
    imageStore(points, ivec3(stored, texel), vec4(p, 0.0, 0.0));
    ++stored;
    lastT = p.y;
}

// The values a line may take at a sample of transmittance T.
vec2 band(float T) {
    float t = clamp(T, 0.0, 1.0);
    return vec2(max(t - e, 0.0), min(t + e, 1.0));
}

// The end of the segment from `origin` at sample s: the slope to s itself, kept in [lo, hi].
vec2 segmentEnd(vec2 origin, vec2 s, float lo, float hi) {
    float dd = s.x - origin.x;
    float slope = clamp((clamp(s.y, 0.0, 1.0) - origin.y) / dd, lo, hi);
    vec2 b = band(s.y);
    return vec2(s.x, clamp(origin.y + slope * dd, b.x, b.y));
}

// The segment being fitted: from `origin`, the slopes [lo, hi] that pass every sample's band
// since, and the last sample on it (open: it has one).
vec2 origin = vec2(0.0, 1.0);
float lo = -NO_SLOPE, hi = NO_SLOPE;
vec2 lastSample = vec2(0.0, 1.0);
bool open = false;

// Takes sample s (depth, T) into the fit: it narrows the open segment's slopes, or, where no
// line through the segment's samples reaches its band, ends the segment at the last sample
// that did and starts the next one with s.
void fitSample(vec2 s) {
    if (overflowed) return;  // only the final T is still needed
    float dd = s.x - origin.x;
    if (!(dd > 0.0)) return;
    vec2 b = band(s.y);
    float l = max(lo, (b.x - origin.y) / dd);
    float u = min(hi, (b.y - origin.y) / dd);
    if (open && !(l <= u)) {
        // s cannot join the segment: end it at the last sample that did.
        origin = segmentEnd(origin, lastSample, lo, hi);
        storePoint(origin, false);
        if (overflowed) return;
        lo = -NO_SLOPE;
        hi = NO_SLOPE;
        open = false;
        dd = s.x - origin.x;
        if (!(dd > 0.0)) return;
        l = (b.x - origin.y) / dd;
        u = (b.y - origin.y) / dd;
    }
    lo = l;
    hi = u;
    lastSample = s;
    open = true;
}

#if DSM_CAPTURE
int captureLimit = 0, captureBase = 0;
uint captured = 0u;
#endif
// Takes sample s (depth, T): into the capture (DSM_CAPTURE), then into the fit.
void takeSample(vec2 s) {
#if DSM_CAPTURE
    if (int(captured) < captureLimit) capturedSamples[captureBase + int(captured)] = s;
    ++captured;
#endif
    fitSample(s);
}

void main() {
    beginHoisting(gl_NumWorkGroups.x > 0u);  // lib/hoisting.glsl
    beginSampling();
    beginLightSpace();
#ifdef SKIP_EMPTY
    beginEmptySpace();
#endif
    layerCount = hoisted(layers);
    texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, mapSize))) return;
    e = max(errorBound, 0.0);
#if DSM_CAPTURE
    captureLimit = hoisted(captureStride);
    captureBase = (texel.y * mapSize.x + texel.x) * captureLimit;
#endif

    vec3 o, d;
    float s0, s1;
    if (lightRayInVolume((vec2(texel) + 0.5) / vec2(mapSize), o, d, s0, s1)) {
        atomicAdd(texelsInVolume, 1u);
        float L = (s1 - s0) * length(d * volumeDims);  // voxel lengths
#ifdef DSM_FIXED_STEP
        // n whole steps of 1 / samplingRate voxels (exact: a power of two), h in depth, then
        // the partial one of lastDt voxels up to s1 (the processor keeps n within MAX_STEPS).
        float total = L * samplingRate;
        int n = int(floor(total));
        float h = (s1 - s0) / total;
        float lastDt = (total - float(n)) / samplingRate;
#else
        int n = int(clamp(ceil(L * samplingRate), 1.0, float(MAX_STEPS)));
        float h = (s1 - s0) / float(n);
        float dt = L / float(n);
#endif

        origin = vec2(s0, 1.0);
        storePoint(origin, false);
        vec2 s = origin;
#if DSM_CAPTURE
        if (captureLimit > 0) capturedSamples[captureBase] = s;
        captured = 1u;
#endif
        float T = 1.0;
        int first = 0;
#ifdef SKIP_EMPTY
        // The samples before the first in an occupied brick are transparent: T stays 1. After
        // a run of T = 1 samples from the origin (s0, 1) the fit is what the run's last sample
        // alone makes of it: each narrows the slopes to [(max(1 - e, 0) - 1) / dd, 0], the
        // farthest the most, and none ends the segment. So the loop starts at the run's last
        // sample, which it takes as it takes every other (the same code, so the same
        // rounding): the same points, bit for bit.
        first = max(skipEmptyFront(o + d * s0, d * (s1 - s0), n, (s1 - s0) / h) - 1, 0);
#endif
        for (int i = first; i < n; ++i) {
            float a = opacityAt(volume, transferFunction, o + d * (s0 + (float(i) + 0.5) * h));
#ifdef DSM_FIXED_STEP
            if (a > 0.0) T *= powerOfTwoRoot(max(1.0 - a, 0.0), DSM_FIXED_STEP);
#else
            if (a > 0.0) T *= pow(max(1.0 - a, 0.0), dt);
#endif
            s = vec2(s0 + float(i + 1) * h, T);
            takeSample(s);
        }
        countSamples(uint(max(n - first, 0)));
#ifdef DSM_FIXED_STEP
        if (lastDt > 0.0) {  // the partial step, at its centre
            float a = opacityAt(volume, transferFunction, o + d * (0.5 * (s0 + float(n) * h + s1)));
            if (a > 0.0) T *= pow(max(1.0 - a, 0.0), lastDt);
            s = vec2(s1, T);
            takeSample(s);
            countSamples(1u);
        }
#endif
        if (!overflowed && open) storePoint(segmentEnd(origin, lastSample, lo, hi), true);
        if (overflowed) {
            // The layers ran out: the last one takes the ray's final sample, so the function
            // ends right; the segment before it may miss the bound.
            s.y = clamp(s.y, 0.0, 1.0);
            imageStore(points, ivec3(layers - 1, texel), vec4(s, 0.0, 0.0));
            stored = layers;
            lastT = s.y;
            atomicAdd(overflowTexels, 1u);
        }
    }
    for (int k = stored; k < layers; ++k)
        imageStore(points, ivec3(k, texel), vec4(UNUSED, lastT, 0.0, 0.0));
    atomicMax(maxPointsUsed, uint(stored));
#if DSM_CAPTURE
    capturedCounts[texel.y * mapSize.x + texel.x] = captured | (overflowed ? 0x80000000u : 0u);
#endif
}
