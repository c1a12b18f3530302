// Front-to-back direct volume rendering between entry and exit points, optionally
// Blinn-Phong shaded (docs/shading-model.md). Feature defines, set by the Raycaster:
//   SHADING              0 none, 1 Blinn-Phong
//   GRADIENT_METHOD      GRADIENT_FORWARD .. GRADIENT_FILTERED_SOBEL (lib/gradients.glsl)
//   GRADIENT_PRECOMPUTED 1: read gradients from the GradientVolume texture
//   GRADIENT_FROM_ALPHA  1: shade on the gradient of the classified opacity
//   SHADE_AMBIENT, SHADE_DIFFUSE, SHADE_SPECULAR (lib/shading.glsl)
//   SHADOW_MODE          SHADOW_NONE .. SHADOW_VOLUME (lib/shadows.glsl), with SHADING only
//   COUNT_SAMPLES        1: add each ray's sample count to a 64-bit counter (SSBO 0)
//   SHADE_FUNCTION       extension point for plugins: a function with shadeBlinnPhong's
//                        signature (color, world gradient, |g| in voxels, world position,
//                        light visibility), defined before including this file
//                        (modules/anisotropic does)
#include "lib/sampling.glsl"
#include "lib/compositing.glsl"

layout(binding = 0) uniform sampler2D entryPoints;
layout(binding = 1) uniform sampler2D exitPoints;
layout(binding = 2) uniform sampler3D volume;
layout(binding = 3) uniform sampler1D transferFunction;

#ifndef SHADING
#define SHADING 0
#endif
#ifndef GRADIENT_PRECOMPUTED
#define GRADIENT_PRECOMPUTED 0
#endif
#ifndef GRADIENT_FROM_ALPHA
#define GRADIENT_FROM_ALPHA 0
#endif

uniform vec3 volumeDims;       // voxels per axis
uniform float samplingRate;    // samples per voxel length
uniform float ertThreshold;    // early ray termination when accumulated alpha reaches this
uniform vec4 background;       // straight (not premultiplied) color
uniform mat4 textureToClip;    // for the depth of the first contributing sample

#if SHADING
#if GRADIENT_PRECOMPUTED
layout(binding = 4) uniform sampler3D gradientVolume;
uniform float tfTexelSize;  // 1 / lookup-table resolution
#else
#if GRADIENT_FROM_ALPHA
#define GRADIENT_FIELD(t) classify(transferFunction, sampleIntensity(volume, t)).a
#endif
#include "lib/gradients.glsl"
#endif
#include "lib/shading.glsl"
uniform mat4 textureToWorld;
#include "lib/shadows.glsl"
#ifndef SHADE_FUNCTION
#define SHADE_FUNCTION shadeBlinnPhong
#endif
uniform mat3 gradientToWorld;  // M^-T diag(dims): voxel-unit gradient to world space
#endif

in vec2 uv;
layout(location = 0) out vec4 fragColor;

const int MAX_SAMPLES = 1 << 20;

#ifdef COUNT_SAMPLES
layout(std430, binding = 0) buffer SampleCounter { uint samplesLow; uint samplesHigh; };
void countSamples(uint n) {
    uint before = atomicAdd(samplesLow, n);
    if (before + n < before) atomicAdd(samplesHigh, 1u);  // the low word wrapped
}
#endif

#if SHADING
vec3 shade(vec3 c, vec3 p, float intensity) {
#if GRADIENT_PRECOMPUTED
    vec3 g = texture(gradientVolume, p).xyz;
#if GRADIENT_FROM_ALPHA
    // Chain rule: grad a(s) = a'(s) grad s, a' from the lookup table.
    float da = (classify(transferFunction, intensity + tfTexelSize).a -
                classify(transferFunction, intensity - tfTexelSize).a) / (2.0 * tfTexelSize);
    g *= da;
#endif
#else
    vec3 g = computeGradient(p);
#endif
    vec3 x = (textureToWorld * vec4(p, 1.0)).xyz;
#if SHADOW_MODE != SHADOW_NONE
    // Shadowed samples keep their ambient term: skip the visibility where no light arrives
    // anyway (zero gradient, ambient only).
    float visibility = length(g) < ZERO_GRADIENT ? 1.0 : lightVisibility(p);
#else
    float visibility = 1.0;
#endif
    return SHADE_FUNCTION(c, gradientToWorld * g, length(g), x, visibility);
}
#endif

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 entry = texelFetch(entryPoints, px, 0);
    vec4 exit = texelFetch(exitPoints, px, 0);
    gl_FragDepth = 1.0;
    if (entry.a == 0.0 || exit.a == 0.0) {
        fragColor = overBackground(vec4(0.0), background);
        return;
    }
    vec3 dir = exit.xyz - entry.xyz;
    float lengthVoxels = length(dir * volumeDims);
    int n = int(clamp(ceil(lengthVoxels * samplingRate), 1.0, float(MAX_SAMPLES)));
    float stepVoxels = lengthVoxels / float(n);

    vec4 acc = vec4(0.0);
    bool hit = false;
    int taken = n;
    for (int i = 0; i < n; ++i) {
        // Midpoint rule: sample i sits at the centre of its segment.
        vec3 p = entry.xyz + dir * ((float(i) + 0.5) / float(n));
        float intensity = sampleIntensity(volume, p);
        vec4 c = classify(transferFunction, intensity);
        if (c.a > 0.0) {
            if (!hit) {
                vec4 clip = textureToClip * vec4(p, 1.0);
                gl_FragDepth = clamp(clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);
                hit = true;
            }
#if SHADING
            c.rgb = shade(c.rgb, p, intensity);
#endif
            compositeFrontToBack(acc, correctOpacity(c, stepVoxels));
            if (acc.a >= ertThreshold) {
                taken = i + 1;
                break;
            }
        }
    }
#ifdef COUNT_SAMPLES
    countSamples(uint(taken));
#endif
    fragColor = overBackground(acc, background);
}
