// Empty-space skipping (core/emptyspace.h, docs/performance.md): the occupancy of the
// bricks of brickSize^3 voxels (0: the transfer function is transparent for every sample in
// the brick). Needs `volumeDims`. The Raycaster, the ShadowMapper and the ShadowVolume bind
// the occupancy to unit 15 when their `emptySpaceSkipping` is on (define SKIP_EMPTY;
// OccupancyCache::bind).
#pragma once
#include "lib/box.glsl"
#include "lib/hoisting.glsl"

layout(binding = 15) uniform sampler3D occupancy;  // R8 per brick: 0 transparent
uniform float brickSize;                           // voxels per brick edge

// volumeDims, brickSize and the occupancy's last brick, read once per invocation by
// beginEmptySpace() (after beginHoisting(); lib/hoisting.glsl).
vec3 emptyDims = vec3(0.0);
float emptyBrickSize = 0.0;
vec3 emptyLastBrick = vec3(0.0);
void beginEmptySpace() {
    emptyDims = hoisted(volumeDims);
    emptyBrickSize = hoisted(brickSize);
    emptyLastBrick = vec3(hoisted(textureSize(occupancy, 0) - 1));
}

// The brick of texture position p (the brick of the voxel p lies in), and whether it is empty.
bool emptyBrick(vec3 p, out vec3 cell) {
    // Clamped both ways: a light ray's point may lie a rounding error outside the box.
    cell = clamp(floor(floor(p * emptyDims) / emptyBrickSize), vec3(0.0), emptyLastBrick);
    return texelFetch(occupancy, ivec3(cell), 0).r == 0.0;
}

// The parameter s at which start + s dir leaves brick `cell` (texture space).
float brickLeave(vec3 start, vec3 dir, vec3 cell) {
    return boxExit(start, dir, cell * emptyBrickSize / emptyDims, (cell + 1.0) * emptyBrickSize / emptyDims);
}

// And at which it enters it.
float brickEnter(vec3 start, vec3 dir, vec3 cell) {
    return boxEntry(start, dir, cell * emptyBrickSize / emptyDims, (cell + 1.0) * emptyBrickSize / emptyDims);
}

// The last sample inside a brick, for a ray whose sample k sits at k + 0.5 in sample units
// and leaves the brick at `leave` (same units): at least i, the sample found in the brick, and
// at most n - 1. Clamped before the conversion to int: a ray almost parallel to a face leaves
// it at a huge parameter. Every brick jump (the rays' loops, skipEmptyEnds) goes through here.
int lastSampleInBrick(float leave, int i, int n) {
    return max(int(ceil(clamp(leave - 0.5, 0.0, float(n)))) - 1, i);
}

// Narrows the samples [first, end) of a ray of n samples at start + dir (i + 0.5) / n to
// those from the first to the last sample in an occupied brick (first = end: none): the empty
// bricks at both ends, jumped over brick by brick from either end of the ray.
void skipEmptyEnds(vec3 start, vec3 dir, int n, out int first, out int end) {
    first = 0;
    while (first < n) {
        vec3 cell;
        if (!emptyBrick(start + dir * ((float(first) + 0.5) / float(n)), cell)) break;
        // Every sample up to where the ray leaves the brick lies in it.
        first = lastSampleInBrick(brickLeave(start, dir, cell) * float(n), first, n) + 1;
    }
    first = min(first, n);  // the last brick may reach beyond the ray's last sample
    end = n;
    while (end > first) {
        vec3 cell;
        if (!emptyBrick(start + dir * ((float(end - 1) + 0.5) / float(n)), cell)) break;
        // And every sample from where it enters the brick.
        float enter = clamp(brickEnter(start, dir, cell) * float(n) - 0.5, -1.0, float(n));
        end = max(min(int(floor(enter)) + 1, end - 1), first);
    }
}
