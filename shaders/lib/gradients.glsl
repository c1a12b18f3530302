// Gradient estimators (docs/shading-model.md), in voxel units, of the scalar field
// GRADIENT_FIELD(t) at texture coordinate t. The includer defines GRADIENT_FIELD (default: the
// transfer-function coordinate of `volume`) and sets the uniform `voxelStep` = 1 / dims; its
// main calls beginGradients() once, after beginHoisting() (lib/hoisting.glsl).
#pragma once
#include "lib/hoisting.glsl"

#define GRADIENT_FORWARD 0
#define GRADIENT_BACKWARD 1
#define GRADIENT_CENTRAL 2
#define GRADIENT_SOBEL 3
#define GRADIENT_FILTERED_SOBEL 4

#ifndef GRADIENT_METHOD
#define GRADIENT_METHOD GRADIENT_CENTRAL
#endif
#ifndef GRADIENT_FIELD
#define GRADIENT_FIELD(t) sampleIntensity(volume, t)
#endif

uniform vec3 voxelStep;
vec3 gradientStep = vec3(0.0);  // voxelStep, read once
void beginGradients() { gradientStep = hoisted(voxelStep); }

vec3 computeGradient(vec3 t) {
    vec3 hx = vec3(gradientStep.x, 0.0, 0.0);
    vec3 hy = vec3(0.0, gradientStep.y, 0.0);
    vec3 hz = vec3(0.0, 0.0, gradientStep.z);
#if GRADIENT_METHOD == GRADIENT_FORWARD
    float f0 = GRADIENT_FIELD(t);
    return vec3(GRADIENT_FIELD(t + hx), GRADIENT_FIELD(t + hy), GRADIENT_FIELD(t + hz)) - f0;
#elif GRADIENT_METHOD == GRADIENT_BACKWARD
    float f0 = GRADIENT_FIELD(t);
    return f0 - vec3(GRADIENT_FIELD(t - hx), GRADIENT_FIELD(t - hy), GRADIENT_FIELD(t - hz));
#elif GRADIENT_METHOD == GRADIENT_CENTRAL
    return 0.5 * vec3(GRADIENT_FIELD(t + hx) - GRADIENT_FIELD(t - hx),
                      GRADIENT_FIELD(t + hy) - GRADIENT_FIELD(t - hy),
                      GRADIENT_FIELD(t + hz) - GRADIENT_FIELD(t - hz));
#elif GRADIENT_METHOD == GRADIENT_SOBEL
    // Central difference along the axis, binomial (1, 2, 1)/4 smoothing across it.
    const float w[3] = float[3](0.25, 0.5, 0.25);
    vec3 g = vec3(0.0);
    for (int j = -1; j <= 1; ++j) {
        for (int k = -1; k <= 1; ++k) {
            float wjk = w[j + 1] * w[k + 1];
            g.x += wjk * (GRADIENT_FIELD(t + hx + float(j) * hy + float(k) * hz) -
                          GRADIENT_FIELD(t - hx + float(j) * hy + float(k) * hz));
            g.y += wjk * (GRADIENT_FIELD(t + hy + float(j) * hx + float(k) * hz) -
                          GRADIENT_FIELD(t - hy + float(j) * hx + float(k) * hz));
            g.z += wjk * (GRADIENT_FIELD(t + hz + float(j) * hx + float(k) * hy) -
                          GRADIENT_FIELD(t - hz + float(j) * hx + float(k) * hy));
        }
    }
    return 0.5 * g;
#else
    // Sobel of the binomially smoothed volume, folded into 4x4x4 samples at half-voxel
    // offsets (the trilinear sample halfway between voxels is their average).
    const float o[4] = float[4](-1.5, -0.5, 0.5, 1.5);
    const float d[4] = float[4](-0.25, -0.25, 0.25, 0.25);
    const float s[4] = float[4](0.125, 0.375, 0.375, 0.125);
    vec3 g = vec3(0.0);
    for (int a = 0; a < 4; ++a) {
        for (int b = 0; b < 4; ++b) {
            for (int c = 0; c < 4; ++c) {
                float f = GRADIENT_FIELD(t + vec3(o[a], o[b], o[c]) * gradientStep);
                g += f * vec3(d[a] * s[b] * s[c], s[a] * d[b] * s[c], s[a] * s[b] * d[c]);
            }
        }
    }
    return g;
#endif
}
