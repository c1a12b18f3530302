// LocalHistograms, k-means assignment step (docs/colorbleeding.md): for every histogram the
// nearest cluster centre by squared Euclidean distance, ties to the lower index (as
// assignNearestCpu). A partial distance that already exceeds the best one stops early.
// HISTOGRAM_BINS: 2^b (2..64).
layout(local_size_x = 64) in;

#include "lib/hoisting.glsl"

uniform uint pointCount;
uniform int centreCount;

layout(std430, binding = 0) readonly buffer Points { float points[]; };
layout(std430, binding = 1) readonly buffer Centres { float centres[]; };
layout(std430, binding = 2) writeonly buffer Assignment { uint assignment[]; };

void main() {
    // Two-dimensional dispatch: more than 65535 groups of points.
    uint p = gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * gl_NumWorkGroups.x * 64u;
    if (p >= pointCount) return;
    beginHoisting(gl_NumWorkGroups.x > 0u);
    int numCentres = hoisted(centreCount);  // read once, not at every centre (lib/hoisting.glsl)
    float x[HISTOGRAM_BINS];
    for (int b = 0; b < HISTOGRAM_BINS; ++b) x[b] = points[p * uint(HISTOGRAM_BINS) + uint(b)];
    float best = 3.4e38;
    uint bestIndex = 0u;
    for (int c = 0; c < numCentres; ++c) {
        uint base = uint(c) * uint(HISTOGRAM_BINS);
        float d = 0.0;
        for (int b = 0; b < HISTOGRAM_BINS && d < best; ++b) {
            float e = x[b] - centres[base + uint(b)];
            d += e * e;
        }
        if (d < best) {
            best = d;
            bestIndex = uint(c);
        }
    }
    assignment[p] = bestIndex;
}
