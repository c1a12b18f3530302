// LocalHistograms, pass 1 (docs/colorbleeding.md): the normalized local histogram of every
// cell, LH_j(x) = sum_{x~ inside} f_dist(|x - x~| / d_min) [bin(x~) = j] / sum_{x~ inside} f_dist,
// over the neighbourhood offsets of the cell's centre voxel x (weights f_dist precomputed on
// the CPU, core/colorbleedingcluster.h). Neighbours outside the volume are not counted.
// Each bin is stored as round(LH_j * 65535), two bins per uint.
// HISTOGRAM_BINS: 2^b (2..64).
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

#include "lib/hoisting.glsl"

layout(binding = 2) uniform sampler3D volume;
uniform vec2 volumeToTF;   // texel to transfer-function coordinate (lib/sampling.glsl)
uniform ivec3 volumeDims;
uniform ivec3 gridDims;
uniform int zOffset;       // first cell slice of this dispatch (the work is cut in slabs)
uniform int offsetCount;

layout(std430, binding = 0) readonly buffer Offsets { vec4 offsets[]; };  // xyz voxels, w weight
layout(std430, binding = 1) writeonly buffer Histograms { uint packedBins[]; };

void main() {
    ivec3 c = ivec3(gl_GlobalInvocationID) + ivec3(0, 0, zOffset);
    if (any(greaterThanEqual(c, gridDims))) return;
    // The uniforms the neighbourhood loop reads, once (lib/hoisting.glsl).
    beginHoisting(gl_NumWorkGroups.x > 0u);
    vec2 toTF = hoisted(volumeToTF);
    ivec3 dims = hoisted(volumeDims);
    int count = hoisted(offsetCount);
    // The voxel containing the cell centre: floor((c + 0.5) / grid * dims), in integers.
    ivec3 x = clamp(((2 * c + 1) * volumeDims) / (2 * gridDims), ivec3(0), volumeDims - 1);
    float h[HISTOGRAM_BINS];
    for (int b = 0; b < HISTOGRAM_BINS; ++b) h[b] = 0.0;
    float total = 0.0;
    for (int i = 0; i < count; ++i) {
        vec4 o = offsets[i];
        ivec3 y = x + ivec3(o.xyz);
        if (any(lessThan(y, ivec3(0))) || any(greaterThanEqual(y, dims))) continue;
        float s = texelFetch(volume, y, 0).r * toTF.x + toTF.y;
        int bin = min(int(clamp(s, 0.0, 1.0) * float(HISTOGRAM_BINS)), HISTOGRAM_BINS - 1);
        h[bin] += o.w;
        total += o.w;
    }
    // total >= 1: the centre voxel (offset 0, weight 1) is always inside.
    uint base = uint(c.x + gridDims.x * (c.y + gridDims.y * c.z)) * uint(HISTOGRAM_BINS / 2);
    for (int b = 0; b < HISTOGRAM_BINS; b += 2) {
        uint lo = uint(round(clamp(h[b] / total, 0.0, 1.0) * 65535.0));
        uint hi = uint(round(clamp(h[b + 1] / total, 0.0, 1.0) * 65535.0));
        packedBins[base + uint(b / 2)] = lo | (hi << 16);
    }
}
