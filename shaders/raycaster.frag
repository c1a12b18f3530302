// Front-to-back direct volume rendering between entry and exit points, optionally
// Blinn-Phong shaded (docs/shading-model.md). Feature defines, set by the Raycaster:
//   SHADING              0 none, 1 Blinn-Phong
//   GRADIENT_METHOD      GRADIENT_FORWARD .. GRADIENT_FILTERED_SOBEL (lib/gradients.glsl)
//   GRADIENT_PRECOMPUTED 1: read gradients from the GradientVolume texture
//   GRADIENT_PACKED      its texels are RGBA8_SNORM directions scaled by sqrt length
//                        (GRADIENT_PACKED_SCALE: GradientVolume::kPackedScale); with
//                        GRADIENT_OFFSET_BINARY RGBA8 texels, 128 + 127 v (core/gradientvolume.h)
//   GRADIENT_FROM_ALPHA  1: shade on the gradient of the classified opacity
//   GRADIENT_CARRIES_VALUE  1: the gradient texels' w is the volume's value: a shaded
//                        sample reads value and gradient with one fetch
//   GRADIENT_WORLD_SIGNS vec3 of ±1: gradientToWorld is a positive multiple of diag(signs)
//                        (core/shadinguniforms.h addGradientWorldDefine): the built-in
//                        shading takes the gradient's world direction without the matrix
//   SHADE_AMBIENT, SHADE_DIFFUSE, SHADE_SPECULAR, SHADE_DISTANT, LIGHT_OFF_SAMPLES
//                        (lib/shading.glsl)
//   SHADOW_MODE          SHADOW_NONE .. SHADOW_VOLUME (lib/shadows.glsl), with SHADING only
//   COLOR_BLEEDING       1: shade with lib/colorbleeding.glsl (environment color, occlusion)
//   RAY_TRACING          1: the RayTracer's passes (docs/raytracing.md), with
//     RAY_INPUT          0: rays from the entry/exit points; 1: from the ray textures at units
//                        0 and 1 (origin + weight, direction + inside flag), to the box exit
//     RAY_SPAWN          1: find the first hit, write the secondary rays (outputs 1-4) and
//                        composite only the through part (1 - r - t) after it
//     SPAWN_REFLECT, SPAWN_REFRACT  which secondary rays exist
//     SPAWN_STOPS        1: r + t = 1, the march ends at the hit
//     HIT_ISO            1: a hit where s crosses isoValue; 0: where TF alpha crosses it
//     ENVIRONMENT_GRADIENT  1: rays leaving the volume see a sky gradient
//   SKIP_EMPTY           1: jump over bricks that are transparent for the transfer function
//                        everywhere, and over the empty box around each (occupancy, unit
//                        15: lib/emptyspace.glsl, core/emptyspace.h), with
//     SKIP_ENDS          1: only those before the first and after the last occupied brick,
//                        outside the sampling loop, which then tests no occupancy (the
//                        Raycaster's emptySpaceMode; not with RAY_SPAWN); 0: at every sample
//     SKIP_OCTANTS       1: every jump reads the octant texture (unit 14; lib/emptyspace.glsl)
//   LOOP_BUDGET          1: the shadow rays keep within llvmpipe's loop limit and count the
//                        pixels where they could not (lib/shadowrays.glsl; SSBO 1)
//   FIXED_STEP m         the sampling rate is 2^m: whole steps of 2^-m voxels and one partial
//                        step at the end (below; Raycaster::definesFor)
//   SHININESS_BITS n     an integer shininess of n binary digits (lib/shading.glsl)
//   SHADOW_FIXED_STEP m  the shadow rays' rate is 2^m (lib/shadowrays.glsl)
//   COUNT_SAMPLES        1: add each ray's sample count to a 64-bit counter (SSBO 0)
//   SHADE_FUNCTION       extension point for plugins: a function with shadeBlinnPhong's
//                        signature (color, world gradient, |g| in voxels, world position,
//                        light visibility), defined before including this file
//                        (modules/anisotropic does), with
//     SHADE_BEGIN        optionally a function called once per ray before the loop, where
//                        it reads its uniforms (lib/hoisting.glsl)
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
#ifndef GRADIENT_CARRIES_VALUE
#define GRADIENT_CARRIES_VALUE 0
#endif
#ifndef RAY_TRACING
#define RAY_TRACING 0
#endif
#ifndef RAY_INPUT
#define RAY_INPUT 0
#endif
#ifndef RAY_SPAWN
#define RAY_SPAWN 0
#endif
#ifndef SPAWN_REFLECT
#define SPAWN_REFLECT 0
#endif
#ifndef SPAWN_REFRACT
#define SPAWN_REFRACT 0
#endif
#ifndef SPAWN_STOPS
#define SPAWN_STOPS 0
#endif
#ifndef HIT_ISO
#define HIT_ISO 0
#endif
#ifndef ENVIRONMENT_GRADIENT
#define ENVIRONMENT_GRADIENT 0
#endif

uniform vec3 volumeDims;       // voxels per axis
uniform float samplingRate;    // samples per voxel length
uniform float ertThreshold;    // early ray termination when accumulated alpha reaches this
uniform vec4 background;       // straight (not premultiplied) color
uniform mat4 textureToClip;    // for the depth of the first contributing sample

#ifdef SKIP_EMPTY
#include "lib/emptyspace.glsl"
#ifndef SKIP_ENDS
#define SKIP_ENDS 0
#endif
#if SKIP_ENDS && RAY_SPAWN
#error "SKIP_ENDS: a ray looking for its hit skips empty bricks at every sample"
#endif
#else
#undef SKIP_ENDS
#define SKIP_ENDS 0
#endif

#if SHADING || RAY_SPAWN
#if GRADIENT_PRECOMPUTED
layout(binding = 4) uniform sampler3D gradientVolume;
uniform float tfTexelSize;  // 1 / lookup-table resolution
#else
#if GRADIENT_FROM_ALPHA
#define GRADIENT_FIELD(t) opacityAt(volume, transferFunction, t)
#endif
#include "lib/gradients.glsl"
#endif
uniform mat3 gradientToWorld;  // M^-T diag(dims): voxel-unit gradient to world space
uniform mat4 textureToWorld;
mat3 rayGradientToWorld = mat3(0.0);  // gradientToWorld, read once per ray (lib/hoisting.glsl)
#if GRADIENT_PRECOMPUTED
float rayTfTexelSize = 0.0;
#endif
#endif
// Every shaded sample's view vector, once per ray (rayViewVector, set in main).
#include "lib/rayview.glsl"
#if SHADING
#include "lib/shading.glsl"
#include "lib/shadows.glsl"
#ifndef COLOR_BLEEDING
#define COLOR_BLEEDING 0
#endif
#if COLOR_BLEEDING
#include "lib/colorbleeding.glsl"
#endif
#endif

#if RAY_TRACING
uniform mat3 directionToWorld;    // linear part of textureToWorld
uniform mat3 directionToTexture;  // its inverse
uniform mat4 clipToTexture;       // inverse of textureToClip
uniform vec4 skyColor;            // ENVIRONMENT_GRADIENT: straight color straight up
uniform float hitValue;           // isoValue (HIT_ISO) or hitThreshold
float rayHitValue = 0.0;          // hitValue, read once (beginRay)
uniform float reflectivity;       // r and t, r + t <= 1
uniform float transmissivity;
uniform float indexOutside;       // refraction index where the hit criterion is false
uniform float indexInside;        // and where it is true
uniform vec3 indexRegions[8];     // (lo, hi, n): n where the TF coordinate is in [lo, hi)
uniform int indexRegionCount;
const int HIT_REFINE_STEPS = 10;  // bisections of the hit: 2^-10 of a step
#if RAY_SPAWN
layout(location = 1) out vec4 reflectOrigin;   // xyz texture position, w weight
layout(location = 2) out vec4 reflectDirection; // xyz texture direction, w inside (0 or 1)
layout(location = 3) out vec4 refractOrigin;
layout(location = 4) out vec4 refractDirection;
#endif

// What a ray leaving the volume in texture direction d sees (straight color).
vec4 environment(vec3 d) {
#if ENVIRONMENT_GRADIENT
    vec3 w = directionToWorld * d;
    float up = length(w) > 0.0 ? 0.5 + 0.5 * normalize(w).y : 0.5;
    return mix(background, skyColor, clamp(up, 0.0, 1.0));
#else
    return background;
#endif
}

#if RAY_SPAWN
// The hit criterion of a sample with TF coordinate `intensity` and classified alpha `a`.
bool acrossSurface(float intensity, float a) {
#if HIT_ISO
    return intensity >= rayHitValue;
#else
    return a >= rayHitValue;
#endif
}
bool acrossSurfaceAt(vec3 p) {
    float intensity = sampleIntensity(volume, p);
#if HIT_ISO
    return acrossSurface(intensity, 0.0);
#else
    return acrossSurface(intensity, classify(transferFunction, intensity).a);
#endif
}
#endif
#endif

in vec2 uv;
layout(location = 0) out vec4 fragColor;

const int MAX_SAMPLES = 1 << 20;

#ifdef COUNT_SAMPLES
#include "lib/samplecounter.glsl"
#endif
#if defined(LOOP_BUDGET) && SHADING && (SHADOW_MODE == SHADOW_OPAQUE_RAYS || SHADOW_MODE == SHADOW_ALPHA_RAYS)
#define COUNT_LOOP_LIMIT 1
// The pixels whose shadow rays ran out of llvmpipe's loop budget (lib/shadowrays.glsl).
layout(std430, binding = 1) buffer LoopLimit {
    uint loopLimitPixels;
    uint loopLimitPixelsHigh;  // the 64-bit counter's high word (readCounter64), never reached
};
#endif

#if SHADING || RAY_SPAWN
// A sample's gradient as the shading and the hits read it: a vector `along` the voxel-unit
// gradient g, and |g| in voxel units (`len`). Only plugins' SHADE_FUNCTIONs are given g itself
// (gradientOf): every built-in use wants g's direction and length, which a packed texel holds
// without its sqrt-length scale undone.
#if GRADIENT_PRECOMPUTED
// From a texel of the precomputed gradients at a sample with TF coordinate `intensity`.
vec3 precomputedGradient(vec4 texel, float intensity, out float len) {
#ifdef GRADIENT_PACKED
#ifdef GRADIENT_OFFSET_BINARY
    // 128 + 127 v in 8 bits: k / 255 * 255 is k exactly in float, so 128 decodes to 0.
    vec3 along = clamp((texel.xyz * 255.0 - 128.0) * (1.0 / 127.0), -1.0, 1.0);
#else
    vec3 along = texel.xyz;
#endif
    len = dot(along, along) * GRADIENT_PACKED_SCALE;  // g = v |v| scale (core/gradientvolume.h)
#else
    vec3 along = texel.xyz;
    len = length(along);
#endif
#if GRADIENT_FROM_ALPHA
    // Chain rule: grad a(s) = a'(s) grad s, a' from the lookup table.
    float da = (classify(transferFunction, intensity + rayTfTexelSize).a -
                classify(transferFunction, intensity - rayTfTexelSize).a) / (2.0 * rayTfTexelSize);
    along *= da;
    len *= abs(da);
#endif
    return along;
}
#endif

// The gradient at p (precomputed, or estimated by GRADIENT_METHOD).
vec3 gradientAlong(vec3 p, float intensity, out float len) {
#if GRADIENT_PRECOMPUTED
    return precomputedGradient(texture(gradientVolume, p), intensity, len);
#else
    vec3 g = computeGradient(p);
    len = length(g);
    return g;
#endif
}

// A world-space vector along the gradient from one along the voxel-unit gradient: the signs
// alone where gradientToWorld is c diag(signs) (GRADIENT_WORLD_SIGNS, core/shadinguniforms.h).
vec3 worldAlong(vec3 along) {
#ifdef GRADIENT_WORLD_SIGNS
    return along * GRADIENT_WORLD_SIGNS;
#else
    return rayGradientToWorld * along;
#endif
}

#ifdef SHADE_FUNCTION
// The voxel-unit gradient g itself, for a plugin's SHADE_FUNCTION (shade, below).
vec3 gradientOf(vec3 along, float len) {
    float a = length(along);
    return a > 0.0 ? along * (len / a) : vec3(0.0);
}
#endif
#endif

#if SHADING
// The built-in Blinn-Phong takes the sample's light (lightAt: view, light and half vectors,
// attenuation) computed from its position before its fetch, whose latency that work then
// overlaps (lib/shading.glsl). Color bleeding and plugins' SHADE_FUNCTIONs light from x.
#if !COLOR_BLEEDING && !defined(SHADE_FUNCTION)
#define SampleLight LightAt
#define sampleLight(x) lightAt(x)
#else
// Nothing ahead of the fetch: the sample's world position, from which they light.
#define SampleLight vec3
#define sampleLight(x) (x)
#endif

// c: the classified color of the sample at texture position p = start + dir s, world position
// x, whose sampleLight(x) is `light`; along and len: its gradient (gradientAlong).
vec3 shade(vec3 c, vec3 p, float s, vec3 x, SampleLight light, vec3 along, float len) {
#if SHADOW_MODE != SHADOW_NONE
    // Shadowed samples keep their ambient term: skip the visibility where no light arrives
    // anyway (zero gradient, ambient only).
#if LIGHT_MAP_AFFINE
    float visibility = len < ZERO_GRADIENT ? 1.0 : lightVisibilityAlong(p, s);
#else
    float visibility = len < ZERO_GRADIENT ? 1.0 : lightVisibility(p);
#endif
#else
    float visibility = 1.0;
#endif
#if COLOR_BLEEDING
    return shadeColorBleeding(c, worldAlong(along), len, x, visibility, p);
#elif defined(SHADE_FUNCTION)
    // A plugin's function: the world gradient itself, as its signature promises.
    return SHADE_FUNCTION(c, rayGradientToWorld * gradientOf(along, len), len, x, visibility);
#else
    return shadeBlinnPhongAt(c, worldAlong(along), len, light, visibility);  // its direction only
#endif
}
#endif

#if RAY_SPAWN
// The refraction index at TF coordinate s on the side `across` of the hit criterion: the
// first index region [lo, hi) that holds s, else indexOutside / indexInside.
float refractionIndex(float s, bool across) {
    for (int k = 0; k < indexRegionCount; ++k)
        // A region reaching 0 or 1 also holds the coordinates beyond (the TF is constant there).
        if ((s >= indexRegions[k].x || indexRegions[k].x <= 0.0) &&
            (s < indexRegions[k].y || indexRegions[k].y >= 1.0))
            return indexRegions[k].z;
    return across ? indexInside : indexOutside;
}

// Writes the secondary rays of a hit between the ray parameters a (still on the ray's own
// side) and b (across): the reflected ray from a, the refracted one from b, or from a when
// the refraction is total. A zero gradient has no surface: no secondary rays, and the
// through part keeps the whole weight (returns false).
bool spawnSecondary(vec3 start, vec3 dir, float a, float b, float weight, bool inside) {
    vec3 pa = start + dir * a, pb = start + dir * b;
    float len;
    vec3 gw = worldAlong(gradientAlong(pb, sampleIntensity(volume, pb), len));
    vec3 D = directionToWorld * dir;
    if (len < ZERO_GRADIENT || length(gw) < 1e-20 || length(D) < 1e-20) return false;
    D = normalize(D);
    vec3 N = normalize(gw);
    if (dot(N, D) > 0.0) N = -N;  // against the ray
    float cosi = clamp(-dot(D, N), 0.0, 1.0);
    vec3 R = D + 2.0 * cosi * N;   // R = 2 N (N.L) - L with L = -D
    float flag = inside ? 1.0 : 0.0;
#if SPAWN_REFLECT
    reflectOrigin = vec4(pa, weight * reflectivity);
    reflectDirection = vec4(directionToTexture * R, flag);
#endif
#if SPAWN_REFRACT
    float eta = refractionIndex(sampleIntensity(volume, pa), inside) /
                refractionIndex(sampleIntensity(volume, pb), !inside);
    float k = 1.0 - eta * eta * (1.0 - cosi * cosi);
    if (k < 0.0) {  // total internal reflection: the reflected ray, on this side
        refractOrigin = vec4(pa, weight * transmissivity);
        refractDirection = vec4(directionToTexture * R, flag);
    } else {
        vec3 T = eta * D + (eta * cosi - sqrt(max(k, 0.0))) * N;
        refractOrigin = vec4(pb, weight * transmissivity);
        refractDirection = vec4(directionToTexture * T, 1.0 - flag);
    }
#endif
    return true;
}

#if SPAWN_STOPS
// No surface at a hit where the march stopped (r + t = 1): what lies behind the hit must
// still be seen, so the ray goes on straight from b as one secondary ray of the whole weight
// (what through = 1 gives where the march goes on).
void spawnStraight(vec3 start, vec3 dir, float b, float weight, bool inside) {
    vec4 o = vec4(start + dir * b, weight);
    vec4 d = vec4(dir, inside ? 0.0 : 1.0);
#if SPAWN_REFLECT
    reflectOrigin = o;
    reflectDirection = d;
#else
    refractOrigin = o;
    refractDirection = d;
#endif
}
#endif
#endif

#if RAY_INPUT
#include "lib/box.glsl"
// The ray parameter at which origin + s d leaves [0,1]^3 (origin inside); 0 for d = 0.
float unitBoxExit(vec3 o, vec3 d) {
    float s = boxExit(o, d, vec3(0.0), vec3(1.0));
    return s >= 1e30 ? 0.0 : max(s, 0.0);
}
#endif

// FIXED_STEP m (Raycaster::definesFor: the sampling rate is 2^m): the samples lie a whole step
// of 2^-m voxels apart from the entry, and what is left of the ray after the last whole step
// is one partial step, sampled after the loop. Every whole step's opacity correction is then
// m square roots instead of a pow (lib/compositing.glsl). Not for rays that look for a hit
// (RAY_SPAWN), whose search and bisection keep the even division.
#if RAY_SPAWN
#undef FIXED_STEP
#endif

// SAMPLE_PAIRS: the sampling loop takes two samples an iteration (main) where it does
// nothing but sample: not for rays that look for a hit (RAY_SPAWN) or jump over empty bricks
// at every sample (SKIP_EMPTY without SKIP_ENDS), whose loops test each sample first, and not
// with shadows, whose lookups are calls that spill two samples' state, or loops (shadow
// rays) that a ray stopping at the first sample runs for nothing at the second: the shadow
// volume 1.05x, opaque shadow rays 1.25x with pairs, against 0.88x unshaded and 0.90x with
// color bleeding.
#if !RAY_SPAWN && !(defined(SKIP_EMPTY) && !SKIP_ENDS) && !(SHADING && SHADOW_MODE != SHADOW_NONE)
#define SAMPLE_PAIRS 1
#else
#define SAMPLE_PAIRS 0
#endif

// One sample's state through its steps: its place on the ray (sampleAt), its light
// (lightSample), its value (fetchSample), its classification (lookupSample; both together:
// classifySample), its shading (shadeSample). The pair loop takes each step for both of its
// samples before the next; the other loops and the partial step take them in turn. The ray's
// start and direction, in texture and (SHADING) world space, are set once per ray.
vec3 rayStart = vec3(0.0), rayDir = vec3(0.0);  // initialized: Mesa warns of globals it cannot see set
#if SHADING
vec3 rayWorldStart = vec3(0.0), rayWorldDir = vec3(0.0);
#endif
struct RaySample {
    float s;         // ray parameter
    vec3 p;          // texture-space position
#if SHADING
    vec3 x;          // world position
    SampleLight light;
#endif
    vec4 texel;      // GRADIENT_CARRIES_VALUE: the gradient volume's texel, value and gradient
    float intensity;
    vec4 c;          // classified, then shaded
};

// The sample at ray parameter s.
RaySample sampleAt(float s) {
    RaySample r;
    r.s = s;
    r.p = rayStart + rayDir * s;
    return r;
}

// (SHADING) Its world position and light, which need only its position: computed before the
// fetch, they overlap its latency. In the loop that tests for empty bricks at every sample
// they come after the test (1.03x before it).
void lightSample(inout RaySample r) {
#if SHADING
    r.x = rayWorldStart + rayWorldDir * r.s;
    r.light = sampleLight(r.x);
#endif
}

// Its value in TF coordinates, and (GRADIENT_CARRIES_VALUE) the gradient volume's texel that
// holds both the value and the gradient (core/gradientvolume.h): one fetch for both.
void fetchSample(inout RaySample r) {
#if GRADIENT_CARRIES_VALUE
    r.texel = texture(gradientVolume, r.p);
    r.intensity = r.texel.w * sampleToTF.x + sampleToTF.y;
#else
    r.texel = vec4(0.0);
    r.intensity = sampleIntensity(volume, r.p);
#endif
}

// Its color and opacity from the transfer function. On llvmpipe the RGBA32F table's lookup is
// a call, which spills what is live around it: the pair loop fetches both samples before
// either lookup, so that the second fetch's latency passes during the first lookup and
// neither texel waits in a spill for its gathers (0.96-0.97x against fetch-lookup,
// fetch-lookup; docs/performance.md).
void lookupSample(inout RaySample r) { r.c = classify(transferFunction, r.intensity); }

void classifySample(inout RaySample r) {
    fetchSample(r);
    lookupSample(r);
}

// Its color shaded by its gradient and light.
void shadeSample(inout RaySample r) {
#if SHADING
    float len;
#if GRADIENT_CARRIES_VALUE
    vec3 along = precomputedGradient(r.texel, r.intensity, len);  // the texel already fetched
#else
    vec3 along = gradientAlong(r.p, r.intensity, len);
#endif
    r.c.rgb = shade(r.c.rgb, r.p, r.s, r.x, r.light, along, len);
#endif
}

// Composites the sample `corrected` (classified, shaded, opacity-corrected for its step, a > 0)
// at ray parameter s, and keeps s as the first contributing sample's parameter (for the
// depth) where it is the first.
void compositeSample(inout vec4 acc, inout float firstS, vec4 corrected, float s) {
    firstS = min(firstS, s);
    compositeFrontToBack(acc, corrected);
}

// compositeSample over a whole step of stepVoxels voxels (the loops' samples).
void compositeStep(inout vec4 acc, inout float firstS, vec4 c, float s, float stepVoxels) {
#ifdef FIXED_STEP
    compositeSample(acc, firstS, correctOpacityFixed(c), s);
#else
    compositeSample(acc, firstS, correctOpacity(c, stepVoxels), s);
#endif
}

// Reads the uniforms the sampling loop uses once per ray (lib/hoisting.glsl): llvmpipe would
// read them again at every sample.
void beginRay() {
    beginHoisting(gl_FragCoord.x >= 0.0);
    beginSampling();
#if (SHADING || RAY_SPAWN) && !GRADIENT_PRECOMPUTED
    beginGradients();
#endif
#if SHADING || RAY_SPAWN
    rayGradientToWorld = hoisted(gradientToWorld);
#if GRADIENT_PRECOMPUTED
    rayTfTexelSize = hoisted(tfTexelSize);
#endif
#endif
#ifdef SKIP_EMPTY
    beginEmptySpace();
#endif
#if SHADING
    beginShading();
    beginShadows();
#if COLOR_BLEEDING
    beginColorBleeding();
#endif
#ifdef SHADE_BEGIN
    SHADE_BEGIN();  // a plugin's SHADE_FUNCTION reads its own uniforms once here
#endif
#endif
#if RAY_SPAWN
    rayHitValue = hoisted(hitValue);
#endif
}

void main() {
    beginRay();
    ivec2 px = ivec2(gl_FragCoord.xy);
    gl_FragDepth = 1.0;
#if RAY_SPAWN
    reflectOrigin = vec4(0.0);
    reflectDirection = vec4(0.0);
    refractOrigin = vec4(0.0);
    refractDirection = vec4(0.0);
#endif
#if RAY_INPUT
    vec4 origin = texelFetch(entryPoints, px, 0);
    vec4 direction = texelFetch(exitPoints, px, 0);
    float weight = origin.w;
    bool inside = direction.w > 0.5;
    if (!(weight > 0.0)) {  // no ray here: add nothing
        fragColor = vec4(0.0);
        return;
    }
    vec3 start = clamp(origin.xyz, 0.0, 1.0);
    vec3 dir = direction.xyz * unitBoxExit(start, direction.xyz);
    rayViewVector = -normalize(directionToWorld * direction.xyz);
    float lengthVoxels = length(dir * volumeDims);
    if (!(lengthVoxels > 1e-6)) {  // leaves the volume where it starts
        fragColor = weight * overBackground(vec4(0.0), environment(direction.xyz));
        return;
    }
#else
    vec4 entry = texelFetch(entryPoints, px, 0);
    vec4 exit = texelFetch(exitPoints, px, 0);
#if RAY_TRACING
    const float weight = 1.0;
    const bool inside = false;
    // The pixel's ray through the near and far planes (entry and exit points are only there
    // where the ray meets the box).
    vec2 ndc = (vec2(px) + 0.5) / vec2(textureSize(entryPoints, 0)) * 2.0 - 1.0;
    vec4 near = clipToTexture * vec4(ndc, -1.0, 1.0), far = clipToTexture * vec4(ndc, 1.0, 1.0);
    vec4 env = environment(far.xyz / far.w - near.xyz / near.w);
#else
    vec4 env = background;
#endif
    if (entry.a == 0.0 || exit.a == 0.0) {
        fragColor = overBackground(vec4(0.0), env);
        return;
    }
    vec3 start = entry.xyz;
    vec3 dir = exit.xyz - entry.xyz;
    float lengthVoxels = length(dir * volumeDims);
    if (!(lengthVoxels > 1e-6)) {  // the ray grazes the box: nothing to composite, no NaN view
        fragColor = overBackground(vec4(0.0), env);
        return;
    }
#endif
#if RAY_INPUT
    vec4 env = environment(dir);
#endif
    float rayErtThreshold = hoisted(ertThreshold);
    // Sample i sits at ray parameter (i + 0.5) / perUnit, at the centre of its step (in the
    // loop: (i + 0.5) times 1 / perUnit).
#ifdef FIXED_STEP
    // n whole steps of 1 / samplingRate voxels, then a partial one of lastStep voxels.
    float perUnit = lengthVoxels * samplingRate;
    int n = int(min(floor(perUnit), float(MAX_SAMPLES)));
    float stepVoxels = 1.0 / samplingRate;  // exact: a power of two
    float lastStep = (perUnit - float(n)) * stepVoxels;
#else
    // n equal steps.
    int n = int(clamp(ceil(lengthVoxels * samplingRate), 1.0, float(MAX_SAMPLES)));
    float perUnit = float(n);
    float stepVoxels = lengthVoxels / float(n);
#endif

    vec4 acc = vec4(0.0);
    // The first contributing sample's ray parameter (2: none yet), for the depth: one min a
    // sample where a flag and a position took four masked stores (2 % of the instructions).
    float firstS = 2.0;
    // The loop visits samples [first, end): all of them, or (SKIP_ENDS) those from the first
    // to the last in an occupied brick. Samples jumped over are transparent: the image is
    // the same either way.
    int first = 0, end = n;
#if SKIP_ENDS
    skipEmptyEnds(start, dir, n, perUnit, first, end);
#endif
    int taken = end;
#if SHADING
    // World positions along the ray (textureToWorld is affine): one multiply-add a sample.
    rayWorldStart = (textureToWorld * vec4(start, 1.0)).xyz;
    rayWorldDir = mat3(textureToWorld) * dir;
#if LIGHT_MAP_AFFINE
    beginLightRay(start, dir);
#endif
#if defined(SHADE_PER_RAY_VIEW) && !RAY_INPUT
#if SHADE_DISTANT
    rayViewVector = distantView;  // the ray tracer's primary rays see the distant viewer too
#else
    // The eye seen from the ray's middle: within the entry and exit points' rounding of
    // every sample's normalize(eye - x), however short the ray. Orthographic cameras keep
    // the exact shader's -viewDirection (lighting = distant is exact against it for a
    // directional light, to the last bit).
    rayViewVector = shadeOrthographic ? -viewDirection
                                      : normalize(eyePosition - (rayWorldStart + 0.5 * rayWorldDir));
#endif
#endif
    beginShadingRay();  // after the ray's view vector (lib/shading.glsl)
#endif
    rayStart = start;
    rayDir = dir;
    int skipped = first;  // samples jumped over before `taken` (SKIP_EMPTY)
#if RAY_SPAWN
    bool spawned = false;
    bool stopped = false;       // the march ended at the hit (r + t = 1)
    vec4 front = vec4(0.0);     // the composite before the hit
    float previous = 0.0;       // ray parameter of the last sample on the ray's own side
    float across = 0.0;         // and of the first sample across
#endif
#if defined(SKIP_EMPTY) && !SKIP_ENDS
    JumpRay emptyRay = jumpRay(start, dir);  // for the brick jumps in the loop
#endif
    // The loop's ray parameters by a multiplication: a division at every sample lay on the
    // path from one sample's position to the next and cost 6 % of the MRI's Phong frame. The
    // searches for empty bricks (lib/emptyspace.glsl) take their points the same way.
    float sampleStep = 1.0 / perUnit;
#if SAMPLE_PAIRS
    // Two samples an iteration: their positions and light, then both fetches, then both
    // lookups, then both shadings, then the composites in order. The two are independent up to the
    // composite, and side by side they overlap each other's fetch latency: one sample's
    // iteration is longer than the core's window of instructions in flight, so consecutive
    // iterations hardly overlap (docs/performance.md; 0.97-0.98x on the MRI, three or four
    // samples an iteration were slower). The phases matter: the same two samples written one
    // after the other took 1.03x this order. A ray that stops at the first composites nothing of
    // the second, and a range of odd length none of the last pair's second: the same image
    // and sample count as one at a time.
    for (int i = first; i < end; i += 2) {
        RaySample a = sampleAt((float(i) + 0.5) * sampleStep);
        lightSample(a);
        RaySample b = sampleAt((float(i) + 1.5) * sampleStep);
        lightSample(b);
        fetchSample(a);
        fetchSample(b);
        lookupSample(a);
        lookupSample(b);
        shadeSample(a);
        shadeSample(b);
        if (a.c.a > 0.0) {
            compositeStep(acc, firstS, a.c, a.s, stepVoxels);
            if (acc.a >= rayErtThreshold) {
                taken = i + 1;
                break;
            }
        }
        if (i + 1 < end && b.c.a > 0.0) {
            compositeStep(acc, firstS, b.c, b.s, stepVoxels);
            if (acc.a >= rayErtThreshold) {
                taken = i + 2;
                break;
            }
        }
    }
#else
    for (int i = first; i < end; ++i) {
        // Midpoint rule: sample i sits at the centre of its step.
        RaySample r = sampleAt((float(i) + 0.5) * sampleStep);
#if defined(SKIP_EMPTY) && !SKIP_ENDS
        // Code in the loop costs llvmpipe on every iteration, taken or not: this test and jump
        // cost a quarter of an unshaded sample (docs/performance.md), paid where empty
        // bricks lie between occupied ones.
#if RAY_SPAWN
        // Before its hit, a ray inside the material looks for where it leaves: a
        // transparent brick may be that place.
        if (!inside || spawned)
#endif
        {
            vec3 lo, hi;
            if (emptyAhead(emptyRay, r.p, lo, hi)) {
                // Every sample up to where the ray leaves the empty box is transparent: go
                // on with the first sample beyond, on the same sample grid.
                int last = lastSampleInBrick(boxExit(emptyRay.box, lo, hi) * perUnit, i, n);
#if RAY_SPAWN
                if (!spawned) previous = (float(last) + 0.5) * sampleStep;
#endif
                // Only the samples the ray has: a brick at the volume's far edge may reach
                // beyond its last one.
                skipped += min(last, end - 1) - i + 1;
                i = last;
                continue;
            }
        }
#endif
        lightSample(r);
        classifySample(r);
#if RAY_SPAWN
        // Only note the hit here: its refinement and the secondary rays come after the
        // loop, once per pixel, outside the loop's divergent control flow.
        if (!spawned) {
            if (acrossSurface(r.intensity, r.c.a) != inside) {
                spawned = true;
                front = acc;
                across = r.s;
#if SPAWN_STOPS
                stopped = true;
                taken = i;
                break;  // nothing behind the hit is seen along this ray
#endif
            } else {
                previous = r.s;
            }
        }
#endif
        if (r.c.a > 0.0) {
            shadeSample(r);
            compositeStep(acc, firstS, r.c, r.s, stepVoxels);
            if (acc.a >= rayErtThreshold) {
                taken = i + 1;
                break;
            }
        }
    }
#endif
    int partial = 0;  // the partial step's sample, where it is taken (COUNT_SAMPLES)
#ifdef FIXED_STEP
    // The partial step at the ray's end, at its centre, unless the ray stopped before. The
    // samples that skipping left out before it are transparent, so it composites behind them.
    if (lastStep > 0.0 && !(acc.a >= rayErtThreshold)) {
        RaySample r = sampleAt(0.5 * (float(n) / perUnit + 1.0));
        lightSample(r);
        classifySample(r);
        if (r.c.a > 0.0) {
            shadeSample(r);
            compositeSample(acc, firstS, correctOpacity(r.c, lastStep), r.s);
        }
        partial = 1;
    }
#endif
#if RAY_SPAWN
    float through = 1.0;  // the weight of what lies behind the hit
    if (spawned) {
        // Bisect between the last sample on the ray's side and the first across.
        float a = previous, b = across;
        for (int k = 0; k < HIT_REFINE_STEPS; ++k) {
            float m = 0.5 * (a + b);
            if (acrossSurfaceAt(start + dir * m) != inside) b = m;
            else a = m;
        }
        if (spawnSecondary(start, dir, a, b, weight * (1.0 - front.a), inside))
            through = max(1.0 - reflectivity - transmissivity, 0.0);
#if SPAWN_STOPS
        else
            spawnStraight(start, dir, b, weight * (1.0 - front.a), inside);
#endif
    }
#endif
#if !RAY_INPUT
    // The depth of the first contributing sample, here rather than where it is found: code
    // in the loop costs llvmpipe on every iteration, skipped branch or not (about 11 % of an
    // unshaded frame; docs/performance.md).
    if (firstS <= 1.0) {
        vec4 clip = textureToClip * vec4(start + dir * firstS, 1.0);  // the sample's p, as written there
        gl_FragDepth = clamp(clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);
    }
#endif
#ifdef COUNT_SAMPLES
    countSamples(uint(max(taken - skipped, 0) + partial));
#endif
#ifdef COUNT_LOOP_LIMIT
    if (loopBudgetExceeded) atomicAdd(loopLimitPixels, 1u);
#endif
    vec4 result = overBackground(acc, env);
#if RAY_SPAWN
    // C = C_front + (1 - A_front) (through C_behind + r C_reflected + t C_refracted); the
    // secondary rays bring their part in their own passes.
    if (spawned) result = front + (stopped ? 0.0 : through) * (result - front);
#endif
#if RAY_TRACING
    fragColor = weight * result;
#else
    fragColor = result;
#endif
}
