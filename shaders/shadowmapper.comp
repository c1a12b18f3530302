// ShadowMapper: per texel of the light's map, the LightFrame depth of the first point along
// the texel's ray whose opacity reaches `threshold`, or noOccluder (docs/shadows.md).
// SKIP_EMPTY (threshold > 0 only): the rays jump over transparent bricks
// (lib/emptyspace.glsl) on their own sample grid, the same map; with SKIP_ENDS only over
// those before their first and after their last occupied brick, outside the loop.
layout(local_size_x = 8, local_size_y = 8) in;

#include "lib/sampling.glsl"
#include "lib/lightrays.glsl"

layout(binding = 2) uniform sampler3D volume;
layout(binding = 3) uniform sampler1D transferFunction;
layout(binding = 0, r32f) uniform writeonly image2D depthImage;

uniform ivec2 mapSize;
uniform vec3 volumeDims;
uniform float samplingRate;  // samples per voxel length
uniform float threshold;
uniform float noOccluder;
#ifdef SKIP_EMPTY
#include "lib/emptyspace.glsl"
#endif
#ifndef SKIP_ENDS
#define SKIP_ENDS 0
#endif

const int MAX_SAMPLES = 1 << 16;
const int REFINE_STEPS = 8;  // bisection: the crossing to 1/256 of a step

void main() {
    beginHoisting(gl_NumWorkGroups.x > 0u);  // lib/hoisting.glsl
    beginSampling();
    beginLightSpace();
#ifdef SKIP_EMPTY
    beginEmptySpace();
#endif
    float alphaThreshold = hoisted(threshold);  // read once, not at every sample
    ivec2 t = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(t, mapSize))) return;
    vec2 uv = (vec2(t) + 0.5) / vec2(mapSize);
    vec3 o, d;
    float s0, s1;
    float depth = noOccluder;
    if (lightRayInVolume(uv, o, d, s0, s1)) {
        float lengthVoxels = (s1 - s0) * length(d * volumeDims);
        int n = int(clamp(ceil(lengthVoxels * samplingRate), 1.0, float(MAX_SAMPLES)));
        float ds = (s1 - s0) / float(n);
        float below = s0;   // the last depth known to be below the threshold (or the entry)
        float above = -1.0; // the first sample's depth at or above it
        int first = 0, end = n;
#if defined(SKIP_EMPTY) && SKIP_ENDS
        skipEmptyEnds(o + s0 * d, (s1 - s0) * d, n, float(n), first, end);
        if (first > 0) below = s0 + (float(first - 1) + 0.5) * ds;  // a transparent sample
#endif
#if defined(SKIP_EMPTY) && !SKIP_ENDS
        JumpRay emptyRay = jumpRay(o, d);  // for the brick jumps in the loop
#endif
        for (int i = first; i < end; ++i) {
            float s = s0 + (float(i) + 0.5) * ds;
#if defined(SKIP_EMPTY) && !SKIP_ENDS
            vec3 lo, hi;
            if (emptyAhead(emptyRay, o + s * d, lo, hi)) {
                // Every sample up to where the ray leaves the empty box is below the threshold.
                int last = lastSampleInBrick((boxExit(emptyRay.box, lo, hi) - s0) / ds, i, n);
                below = s0 + (float(last) + 0.5) * ds;
                i = last;
                continue;
            }
#endif
            if (opacityAt(volume, transferFunction, o + s * d) >= alphaThreshold) {
                above = s;
                break;
            }
            below = s;
        }
        // The bisection after the loop: inside it, a whole SIMD group of rays would wait for
        // each one that hits.
        if (above >= 0.0) {
            float lo = below, hi = above;
            for (int k = 0; k < REFINE_STEPS; ++k) {
                float mid = 0.5 * (lo + hi);
                if (opacityAt(volume, transferFunction, o + mid * d) >= alphaThreshold) hi = mid;
                else lo = mid;
            }
            depth = hi;
        }
    }
    imageStore(depthImage, t, vec4(depth));
}
