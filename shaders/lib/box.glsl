// Where a ray o + s d meets an axis-aligned box [lo, hi] (texture space): the slab test every
// ray in Lucent's shaders uses (primary and secondary rays, shadow rays, light-map rays), and
// below it the same test on a ray prepared once, for the many brick jumps of empty-space
// skipping.
#pragma once

// The largest s at which o + s d is still inside the box, for o inside it; 1e30 when d = 0
// (the ray never leaves).
float boxExit(vec3 o, vec3 d, vec3 lo, vec3 hi) {
    float s = 1e30;
    for (int k = 0; k < 3; ++k) {
        if (d[k] > 0.0) s = min(s, (hi[k] - o[k]) / d[k]);
        else if (d[k] < 0.0) s = min(s, (lo[k] - o[k]) / d[k]);
    }
    return s;
}

// The smallest s at which o + s d is inside the box, -1e30 when d = 0. With boxExit, the
// ray is inside for s in [boxEntry, boxExit] when that is not empty and no axis with d = 0
// has o outside its slab.
float boxEntry(vec3 o, vec3 d, vec3 lo, vec3 hi) {
    float s = -1e30;
    for (int k = 0; k < 3; ++k) {
        if (d[k] > 0.0) s = max(s, (lo[k] - o[k]) / d[k]);
        else if (d[k] < 0.0) s = max(s, (hi[k] - o[k]) / d[k]);
    }
    return s;
}

// A ray prepared once for many slab tests against boxes along it (the brick jumps of
// empty-space skipping, lib/emptyspace.glsl): 1 / d per axis and which face each axis leaves
// by, so that a test is a select, a subtraction and a multiplication per axis where the
// general one above takes two divisions and its branches' selects (llvmpipe computes both
// sides of every `if`). An axis along which the ray does not move (d = 0, or NaN) limits
// nothing, as above. The parameters differ from boxExit's quotients by rounding only: a
// brick jump may land within a few ulps of a brick's face, which the bricks' one-voxel apron
// covers (core/emptyspace.h).
struct BoxRay {
    vec3 o;
    vec3 inv;     // 1 / d where the ray moves, else 1
    bvec3 up;     // d > 0: leaves by the hi face, enters by the lo face
    bvec3 moves;  // |d| > 0
};

BoxRay boxRay(vec3 o, vec3 d) {
    BoxRay r;
    r.o = o;
    r.up = greaterThan(d, vec3(0.0));
    r.moves = lessThan(vec3(0.0), abs(d));  // false for NaN too
    r.inv = 1.0 / mix(vec3(1.0), d, r.moves);
    return r;
}

// boxExit and boxEntry of the ray r was made from.
float boxExit(BoxRay r, vec3 lo, vec3 hi) {
    vec3 s = mix(vec3(1e30), (mix(lo, hi, r.up) - r.o) * r.inv, r.moves);
    return min(s.x, min(s.y, s.z));
}

float boxEntry(BoxRay r, vec3 lo, vec3 hi) {
    vec3 s = mix(vec3(-1e30), (mix(hi, lo, r.up) - r.o) * r.inv, r.moves);
    return max(s.x, max(s.y, s.z));
}
