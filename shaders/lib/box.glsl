// Where a ray o + s d meets an axis-aligned box [lo, hi] (texture space): the one slab test
// every ray in Lucent's shaders uses (primary and secondary rays, shadow rays, light-map
// rays, brick jumps of empty-space skipping).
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
