// Front-to-back compositing shared by every raycaster.
#pragma once

// Opacity correction for a step of `stepVoxels` voxel lengths, the transfer function's
// opacities being defined per one-voxel step: a' = 1 - (1 - a)^(step / 1).
vec4 correctOpacity(vec4 c, float stepVoxels) {
    // A zero-length step contributes nothing (and pow(0, 0) is undefined in GLSL).
    if (stepVoxels <= 0.0) return vec4(c.rgb, 0.0);
    c.a = 1.0 - pow(1.0 - clamp(c.a, 0.0, 1.0), stepVoxels);
    return c;
}

// t^(2^-m) by m square roots, or by -m squarings for m < 0: a transmittance over a whole step
// of 2^-m voxels where pow would take exp2 and log2 at every sample. Every caller passes a
// compile-time m (FIXED_STEP, SHADOW_FIXED_STEP), so the loops unroll.
float powerOfTwoRoot(float t, int m) {
    for (int k = 0; k < m; ++k) t = sqrt(t);
    for (int k = 0; k < -m; ++k) t *= t;
    return t;
}

// correctOpacity for a whole step of 2^-FIXED_STEP voxels (raycaster.frag, FIXED_STEP m: the
// sampling rate is 2^m).
#ifdef FIXED_STEP
vec4 correctOpacityFixed(vec4 c) {
    c.a = 1.0 - powerOfTwoRoot(1.0 - clamp(c.a, 0.0, 1.0), FIXED_STEP);
    return c;
}
#endif

// acc is premultiplied: C += (1 - A) a c, A += (1 - A) a.
void compositeFrontToBack(inout vec4 acc, vec4 s) {
    float w = (1.0 - acc.a) * s.a;
    acc.rgb += w * s.rgb;
    acc.a += w;
}

// Places the premultiplied result over the background color (not premultiplied).
vec4 overBackground(vec4 acc, vec4 background) {
    float rest = (1.0 - acc.a) * background.a;
    return vec4(acc.rgb + rest * background.rgb, acc.a + rest);
}
