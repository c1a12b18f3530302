// Empty-space skipping (core/emptyspace.h, docs/performance.md): the occupancy of the
// bricks of brickSize^3 voxels and of their sub-bricks (emptyRegion). Needs `volumeDims`.
// The ShadowMapper, the ShadowVolume and the DeepShadowMapper bind the occupancy to unit 15
// when their `emptySpaceSkipping` is on (define SKIP_EMPTY; OccupancyCache::bind); the
// Raycaster and the RayTracer bind the octant texture to unit 14 instead (SKIP_OCTANTS).
#pragma once
#include "lib/box.glsl"
#include "lib/hoisting.glsl"

#ifndef SKIP_OCTANTS
layout(binding = 15) uniform sampler3D occupancy;  // RG8 per brick: distance, sub-brick bits
#else
// The bricks' octant distances and sub-brick bits in one RGBA8 texture, two texels per brick
// along x (OccupancyCache with octants, octantTexels in core/emptyspace.h), in place of the
// RG8 occupancy: the jumps of skipEmptyEnds and emptyAhead read nothing else. One fetch,
// which llvmpipe inlines for RGBA8 (the RG8 occupancy's is a call), gives a jump both the
// distance and the sub-bricks.
layout(binding = 14) uniform sampler3D octantDistance;
#endif
uniform float brickSize;                           // voxels per brick edge

// volumeDims and brickSize, read once per invocation by
// beginEmptySpace() (after beginHoisting(); lib/hoisting.glsl).
vec3 emptyDims = vec3(0.0);
float emptyBrickSize = 0.0;
vec3 emptyBrickExtent = vec3(0.0);  // a brick's edges in texture space
float emptyPerBrick = 0.0;           // 1 / emptyBrickSize
#ifndef SKIP_OCTANTS
vec3 emptyLastVoxel = vec3(0.0);     // volumeDims - 1, for brickAt
float emptyPerSubBrick = 0.0;        // 1 / half a brick's edge in voxels
#endif
vec3 emptyBrickScale = vec3(0.0);    // bricks per texture unit: volumeDims / brickSize
vec3 emptyLastVoxelBricks = vec3(0.0);  // the last voxel's centre in bricks: (dims - 0.5) / size
void beginEmptySpace() {
    emptyDims = hoisted(volumeDims);
    emptyBrickSize = hoisted(brickSize);
    emptyBrickExtent = emptyBrickSize / emptyDims;
    emptyPerBrick = 1.0 / emptyBrickSize;
#ifndef SKIP_OCTANTS
    emptyLastVoxel = emptyDims - 1.0;
    emptyPerSubBrick = 1.0 / (0.5 * emptyBrickSize);
#endif
    emptyBrickScale = emptyDims * emptyPerBrick;
    emptyLastVoxelBricks = (emptyDims - 0.5) * emptyPerBrick;
}

#ifndef SKIP_OCTANTS  // the RG8 occupancy's lookup (octantCell below replaces it)
// The brick that holds texture position p (cell, in bricks), p's sub-brick within it (sub:
// 0 or 1 per axis) and that sub-brick's bit in the brick's mask (x + 2y + 4z).
void brickAt(vec3 p, out vec3 cell, out vec3 sub, out int bit) {
    // The voxel clamped both ways, as the texture's edge clamp reads it: a point may lie on
    // the far face (p dims = dims) or a rounding error outside the box, and must count as in
    // the last voxel's brick and sub-brick (a sub-brick past the volume holds no bit).
    vec3 voxel = clamp(floor(p * emptyDims), vec3(0.0), emptyLastVoxel);
    // floor(voxel / size) for the integer voxel by a multiplication: with an integer size,
    // (voxel + 0.5) / size lies at least 0.5 / size from every integer, far more than the
    // reciprocal's rounding. (Sub-bricks exist for even brick sizes only, so their size is an
    // integer too; odd bricks have every sub-brick bit set.)
    cell = floor((voxel + 0.5) * emptyPerBrick);
    sub = floor((voxel + 0.5) * emptyPerSubBrick) - 2.0 * cell;
    bit = int(sub.x + 2.0 * sub.y + 4.0 * sub.z);
}

// Whether texture position p lies in empty space, and then a box [lo, hi] (texture space)
// around it that is empty, for the ray to jump to where it leaves it. The occupancy holds per
// brick (core/emptyspace.h, OccupancyCache):
// - r: an empty brick's Chebyshev distance d in bricks to the nearest occupied one
//   (emptyDistance): the (2d - 1)^3 bricks centred on it are empty, and that is the box;
// - g: for an occupied brick, which of its 2 x 2 x 2 sub-bricks of half the edge are
//   (subBrickMasks, bit x + 2y + 4z): p in an empty one has that sub-brick as its box.
// The box may reach beyond the volume, where no ray samples. The bricks' and the sub-bricks'
// one-voxel apron covers the rounding at the box's faces.
bool emptyRegion(vec3 p, out vec3 lo, out vec3 hi) {
    vec3 cell, sub;
    int bit;
    brickAt(p, cell, sub, bit);
    vec2 texel = texelFetch(occupancy, ivec3(cell), 0).rg * 255.0;  // k / 255 * 255 is k again
    float d = texel.r;
    bool subEmpty = ((int(texel.g + 0.5) >> bit) & 1) == 0;  // rounded, not truncated
    float reach = max(d - 1.0, 0.0);
    vec3 subLo = cell + 0.5 * sub;
    lo = (d > 0.0 ? cell - reach : subLo) * emptyBrickExtent;
    hi = (d > 0.0 ? cell + (reach + 1.0) : subLo + 0.5) * emptyBrickExtent;
    return d > 0.0 || subEmpty;
}
#endif

#ifdef SKIP_OCTANTS
// Which texel and channel of a brick a ray reads for the octant its direction points into
// (ahead) and for the one it comes from (behind: the search from its end). An axis the ray
// does not move along counts as up ahead and down behind: the ray stays in the brick's slab
// of it either way.
struct OctantRay {
    int aheadTexel, behindTexel;       // 0: the octants of +x, 1: of -x
    bvec2 aheadChannel, behindChannel; // the channel (y ? 1 : 0) + (z ? 2 : 0): x +y+z, y -y+z,
                                       // z +y-z, w -y-z
    bvec3 aheadUp, behindUp;           // the octants' signs
};

OctantRay octantRay(vec3 dir) {
    OctantRay r;
    r.aheadUp = greaterThanEqual(dir, vec3(0.0));
    r.behindUp = not(r.aheadUp);
    r.aheadTexel = r.aheadUp.x ? 0 : 1;
    r.behindTexel = 1 - r.aheadTexel;
    r.aheadChannel = not(r.aheadUp.yz);
    r.behindChannel = r.aheadUp.yz;
    return r;
}

// What the octant texture says of the brick at q, a position in brick units (texture position
// times emptyBrickScale), for the octant read from `texel` and `channel` (OctantRay): the
// brick (cell), q's sub-brick in it (sub: 0 or 1 per axis), the octant distance d (0 for an
// occupied brick), and whether q lies in empty space: an empty brick, or an empty sub-brick
// of an occupied one. A channel holds 127 + d for an empty brick of octant distance d: the
// cube of d^3 bricks with the brick in its corner, reaching into the octant, is empty. An
// occupied brick holds its sub-brick bits in every channel (low half in x and y, high half in
// z and w), below 16.
//
// The brick and sub-brick come from q by floors, q clamped to the volume's first and last
// voxel centres: a point may lie on the far face or a rounding error outside the box, and
// counts as in the last voxel's brick and sub-brick, as brickAt's clamped voxel does (a
// sub-brick past the volume's last voxel holds no bit; floor(2q) - 2 floor(q) is 0 or 1
// exactly). q's rounding may put a point a hair from an inner face into the brick beyond,
// whose one-voxel apron holds it (core/emptyspace.h).
struct OctantCell {
    vec3 cell, sub;
    float d;
    bool empty;
};

OctantCell octantCell(vec3 q, int texel, bvec2 channel) {
    OctantCell c;
    q = clamp(q, vec3(0.0), emptyLastVoxelBricks);
    c.cell = floor(q);
    c.sub = floor(2.0 * q) - 2.0 * c.cell;
    ivec3 i = ivec3(c.cell);
    // k / 255 * 255 is k again. The channel by two selects: a dot with a one-hot vector lay
    // on the searches' chain of dependent jumps as four multiply-adds.
    vec4 t = texelFetch(octantDistance, ivec3(2 * i.x + texel, i.y, i.z), 0) * 255.0;
    vec2 pair = channel.x ? t.yw : t.xz;
    c.d = (channel.y ? pair.y : pair.x) - 127.0;
    int mask = int(t.x + 0.5) | (int(t.z + 0.5) << 4);
    int bit = int(c.sub.x + 2.0 * c.sub.y + 4.0 * c.sub.z);
    c.empty = c.d > 0.0 || ((mask >> bit) & 1) == 0;
    return c;
}

// The face of c's empty box (its cube for the octant of signs `up`, or its sub-brick) that a
// ray moving into that octant leaves it by, per axis, in brick units. The search from a
// ray's end reads the cube of the octant behind (signs not(up)): the face it gives there is
// the one the ray, moving forward, enters that cube by.
vec3 leavingFace(OctantCell c, bvec3 up) {
    vec3 u = vec3(up);
    return c.d > 0.0 ? c.cell + mix(vec3(1.0 - c.d), vec3(c.d), u) : c.cell + 0.5 * (c.sub + u);
}

// emptyRegion by the octant texture: whether p lies in empty space and then a box [lo, hi]
// around it that is empty, for the octant of signs `up` (read from `texel` and `channel`).
bool emptyOctant(vec3 p, int texel, bvec2 channel, bvec3 up, out vec3 lo, out vec3 hi) {
    OctantCell c = octantCell(p * emptyBrickScale, texel, channel);
    vec3 subLo = c.cell + 0.5 * c.sub;
    vec3 cubeLo = mix(c.cell + 1.0 - c.d, c.cell, up);
    lo = (c.d > 0.0 ? cubeLo : subLo) * emptyBrickExtent;
    hi = (c.d > 0.0 ? cubeLo + c.d : subLo + 0.5) * emptyBrickExtent;
    return c.empty;
}
#endif

// A ray's brick jumps inside a sampling loop (the test at every sample, not SKIP_ENDS): its
// slab test prepared once, and where the octant texture is bound (SKIP_OCTANTS) the octant
// its direction points into.
struct JumpRay {
    BoxRay box;
#ifdef SKIP_OCTANTS
    OctantRay octants;
#endif
};

JumpRay jumpRay(vec3 o, vec3 d) {
    JumpRay r;
    r.box = boxRay(o, d);
#ifdef SKIP_OCTANTS
    r.octants = octantRay(d);
#endif
    return r;
}

// Whether p on the ray lies in empty space, and then an empty box [lo, hi] around it to jump
// across (boxExit(r.box, lo, hi)): the cube ahead by the octant texture, one inlined fetch
// (emptyOctant; the MRI in bricks mode 0.94x, the Cornell box 0.95x against emptyRegion's
// call), or the centred box of emptyRegion.
bool emptyAhead(JumpRay r, vec3 p, out vec3 lo, out vec3 hi) {
#ifdef SKIP_OCTANTS
    return emptyOctant(p, r.octants.aheadTexel, r.octants.aheadChannel, r.octants.aheadUp, lo, hi);
#else
    return emptyRegion(p, lo, hi);
#endif
}

// The last sample inside a brick, for a ray whose sample k sits at k + 0.5 in sample units
// and leaves the brick at `leave` (same units): at least i, the sample found in the brick, and
// at most n - 1. Clamped before the conversion to int: a ray almost parallel to a face leaves
// it at a huge parameter. Every jump forward (the rays' loops, skipEmptyEnds) goes through here.
int lastSampleInBrick(float leave, int i, int n) {
    return max(int(ceil(clamp(leave - 0.5, 0.0, float(n)))) - 1, i);
}

// The search from a ray's end (skipEmptyEnds), whose sample end - 1 lies in an empty box the
// ray enters at `enter` (sample units: sample k at k + 0.5, n of them): the new end, the
// first sample from there, at most end - 1 and at least `bound`.
int firstSampleFrom(float enter, int n, int end, int bound) {
    float e = clamp(enter - 0.5, -1.0, float(n));
    return max(min(int(floor(e)) + 1, end - 1), bound);
}

#ifndef SKIP_OCTANTS
// firstSampleFrom for the empty box [lo, hi] (texture space) of a ray of n samples at
// (k + 0.5) / perUnit.
int firstSampleInBox(BoxRay ray, vec3 lo, vec3 hi, float perUnit, int n, int end, int bound) {
    return firstSampleFrom(boxEntry(ray, lo, hi) * perUnit, n, end, bound);
}

// The first of the samples [0, n) of a ray at start + dir (i + 0.5) / perUnit that lies in an
// occupied brick, n where none does: the empty bricks jumped over box by box (emptyRegion).
// `ray` is boxRay(start, dir).
int skipEmptyFrontAlong(BoxRay ray, vec3 start, vec3 dir, int n, float perUnit) {
    int first = 0;
    float sampleStep = 1.0 / perUnit;
    while (first < n) {
        vec3 lo, hi;
        if (!emptyRegion(start + dir * ((float(first) + 0.5) * sampleStep), lo, hi)) break;
        // Every sample up to where the ray leaves the empty box lies in it.
        first = lastSampleInBrick(boxExit(ray, lo, hi) * perUnit, first, n) + 1;
    }
    return min(first, n);  // the last brick may reach beyond the ray's last sample
}

int skipEmptyFront(vec3 start, vec3 dir, int n, float perUnit) {
    return skipEmptyFrontAlong(boxRay(start, dir), start, dir, n, perUnit);
}
#endif

// Narrows the samples [first, end) of a ray of n samples at start + dir (i + 0.5) / perUnit
// (perUnit = n where the samples divide the ray evenly) to those from the first to the last
// sample in an occupied brick (first = end: none): the empty bricks at both ends, jumped over
// box by box from either end of the ray.
void skipEmptyEnds(vec3 start, vec3 dir, int n, float perUnit, out int first, out int end) {
    float sampleStep = 1.0 / perUnit;
#ifdef SKIP_OCTANTS
    // Both searches in one loop, by the octant texture (octantCell, the cubes ahead of the
    // front search and behind the back one). Each search is a chain of dependent jumps whose
    // time is latency: two independent chains in one loop take about the longer one's jumps
    // instead of the sum. The result is the sequential searches' below: the search from the
    // end never passes an occupied sample, so the front's bound on it only matters where none
    // is (then both end at n).
    //
    // Every step of the chains is in brick units and sample units, prepared once per ray:
    // sample k sits at q0 + qd k in bricks, and the ray crosses the plane at brick coordinate
    // e of an axis at e / qd - start / qd in sample units (sample k at k + 0.5), so each jump
    // is a multiply-add to its point, floors to its brick, the fetch, and a multiply-add and a
    // min (or max) to the sample it reaches, without texture-space boxes (about 13 % of the
    // searches' time). The points and crossings differ from emptyOctant's and boxExit's by
    // rounding only, which the bricks' apron covers.
    OctantRay octants = octantRay(dir);
    vec3 qd = dir * sampleStep * emptyBrickScale;  // bricks per sample
    vec3 q0 = start * emptyBrickScale + 0.5 * qd;  // sample 0
    // An axis moving less than 1e-20 bricks a sample (over 2^20 samples under 1e-14 bricks,
    // which the apron covers) counts as still: its 1 / qd would overflow to inf and the
    // crossings below to inf - inf.
    bvec3 moves = greaterThan(abs(qd), vec3(1e-20));  // false for NaN too
    vec3 perQ = mix(vec3(0.0), 1.0 / mix(vec3(1.0), qd, moves), moves);
    // An axis the ray does not move along limits nothing: its crossing lies at -1e30 for the
    // max of the entry and at 1e30 for the min of the exit.
    vec3 startSamples = start * emptyBrickScale * perQ;  // sample k at k + 0.5
    vec3 exitBase = mix(vec3(-1e30), startSamples, moves);
    vec3 entryBase = mix(vec3(1e30), startSamples, moves);
    first = 0;
    end = n;
    bool front = true, back = true;  // still searching
    while ((front || back) && first < end) {
        OctantCell f = octantCell(q0 + qd * float(first), octants.aheadTexel, octants.aheadChannel);
        OctantCell b = octantCell(q0 + qd * float(end - 1), octants.behindTexel, octants.behindChannel);
        // Where the ray leaves the front box and enters the back one, in sample units.
        vec3 leaves = leavingFace(f, octants.aheadUp) * perQ - exitBase;
        vec3 enters = leavingFace(b, octants.behindUp) * perQ - entryBase;
        int before = first;
        if (front) {
            // Every sample up to where the ray leaves the empty box lies in it.
            if (f.empty) first = lastSampleInBrick(min(leaves.x, min(leaves.y, leaves.z)), first, n) + 1;
            else front = false;
        }
        if (back) {
            // And every sample from where it enters the box.
            if (b.empty) end = firstSampleFrom(max(enters.x, max(enters.y, enters.z)), n, end, before);
            else back = false;
        }
    }
    if (first >= end) {  // no occupied sample: as the front search alone finds it
        first = n;
        end = n;
    }
#else
    BoxRay ray = boxRay(start, dir);  // every jump is along it
    first = skipEmptyFrontAlong(ray, start, dir, n, perUnit);
    end = n;
    while (end > first) {
        vec3 lo, hi;
        if (!emptyRegion(start + dir * ((float(end - 1) + 0.5) * sampleStep), lo, hi)) break;
        // And every sample from where it enters the empty box.
        end = firstSampleInBox(ray, lo, hi, perUnit, n, end, first);
    }
#endif
}
