// Blinn-Phong shading with distance attenuation (docs/shading-model.md). Terms are compiled
// in by SHADE_AMBIENT, SHADE_DIFFUSE, SHADE_SPECULAR (0 or 1). SHADE_DISTANT 1: the light and
// the viewer at infinity, seen from the volume's centre (the Raycaster's `lighting =
// distant`): every sample shares one light vector, view vector, half vector and attenuation
// (core/shadinguniforms.h setDistantShadingUniforms), and only its normal differs.
// SHADE_VIEW_VECTOR: an expression for the view vector of every sample of the ray being cast,
// where it is the same along the ray (lib/rayview.glsl: primary rays, and the ray tracer's
// reflected and refracted rays).
#pragma once
#include "lib/hoisting.glsl"

#ifndef SHADE_AMBIENT
#define SHADE_AMBIENT 1
#endif
#ifndef SHADE_DIFFUSE
#define SHADE_DIFFUSE 1
#endif
#ifndef SHADE_SPECULAR
#define SHADE_SPECULAR 1
#endif

uniform int lightType;          // 0 point, 1 directional
uniform vec3 lightPosition;     // world position, or direction towards the light
uniform vec3 lightAmbient;      // the light's colors and the material's reflectances, set
uniform vec3 lightDiffuse;      // for shaders that want them apart; the shading functions
uniform vec3 lightSpecular;     // here read their products (ambientTerm ...) instead
uniform vec3 lightAttenuation;  // constant, linear, quadratic
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
uniform vec3 ambientTerm;       // ka lightAmbient, kd lightDiffuse, ks lightSpecular:
uniform vec3 diffuseTerm;       // the products once on the CPU (core/shadinguniforms.cpp)
uniform vec3 specularTerm;
uniform int cameraOrthographic;
uniform vec3 eyePosition;
uniform vec3 viewDirection;     // orthographic cameras: the direction rays travel

#ifndef SHADE_DISTANT
#define SHADE_DISTANT 0
#endif
#if SHADE_DISTANT
uniform vec3 distantView;         // unit vector from the volume's centre toward the viewer
uniform vec3 distantLight;        // and toward the light
uniform vec3 distantHalf;         // normalize(distantView + distantLight), 0 where that is 0
uniform float distantAttenuation; // the light's attenuation at the centre
#endif

const float ZERO_GRADIENT = 1e-6;

// What the shading functions read of the uniforms above, read once per invocation by
// beginShading() (lib/hoisting.glsl): a uniform read in the sampling loop costs every sample.
vec3 shadeAmbient = vec3(0.0), shadeDiffuse = vec3(0.0), shadeSpecular = vec3(0.0);
float shadeShininess = 0.0;
vec3 shadeLight = vec3(0.0);        // lightPosition
vec3 shadeAttenuation = vec3(0.0);  // lightAttenuation
vec3 shadeEye = vec3(0.0);          // eyePosition
vec3 shadeViewDirection = vec3(0.0);
#if SHADE_DISTANT
vec3 shadeDistantView = vec3(0.0), shadeDistantLight = vec3(0.0), shadeDistantHalf = vec3(0.0);
float shadeDistantAttenuation = 0.0;
#endif
// SHININESS_BITS n (core/shadinguniforms.h addShininessDefine): the shininess is an integer
// of n binary digits, whose bits are read here once per invocation for specularPow().
#ifdef SHININESS_BITS
bool shadeShininessBit[SHININESS_BITS > 0 ? SHININESS_BITS : 1];
#endif
void beginShading() {
    shadeAmbient = hoisted(ambientTerm);
    shadeDiffuse = hoisted(diffuseTerm);
    shadeSpecular = hoisted(specularTerm);
    shadeShininess = hoisted(shininess);
#ifdef SHININESS_BITS
    int shininessBits = int(shadeShininess);
    for (int k = 0; k < SHININESS_BITS; ++k) shadeShininessBit[k] = ((shininessBits >> k) & 1) != 0;
#endif
    shadeLight = hoisted(lightPosition);
    shadeAttenuation = hoisted(lightAttenuation);
    shadeEye = hoisted(eyePosition);
    shadeViewDirection = hoisted(viewDirection);
#if SHADE_DISTANT
    shadeDistantView = hoisted(distantView);
    shadeDistantLight = hoisted(distantLight);
    shadeDistantHalf = hoisted(distantHalf);
    shadeDistantAttenuation = hoisted(distantAttenuation);
#endif
}

// The light's and the camera's kind: compile-time where the raycaster defines them
// (core/shadinguniforms.h addShadingDefines), else from the uniforms.
#ifdef LIGHT_DIRECTIONAL
const bool shadePointLight = LIGHT_DIRECTIONAL == 0;
#else
#define shadePointLight (lightType == 0)
#endif
#ifdef CAMERA_ORTHOGRAPHIC
const bool shadeOrthographic = CAMERA_ORTHOGRAPHIC != 0;
#else
#define shadeOrthographic (cameraOrthographic != 0)
#endif

// A directional light seen along a ray of one view vector (SHADE_VIEW_VECTOR): L and H are
// the same for every sample of the ray. beginShadingRay(), once the ray's view vector is set,
// computes them; where V + L = 0 the samples take their normal as H, as surfaceLight does.
// A light without a direction (LIGHT_NO_DIRECTION, core/shadinguniforms.cpp) lights each
// sample along its own normal: the per-sample path. A shader that defines
// SHADE_VIEW_VECTOR must call beginShadingRay() for every ray before shading (raycaster.frag
// does).
#ifndef LIGHT_NO_DIRECTION
#define LIGHT_NO_DIRECTION 0
#endif
// LIGHT_UNATTENUATED 1: a point light of attenuation (1, 0, 0) (core/shadinguniforms.cpp):
// its attenuation is 1 at every distance.
#ifndef LIGHT_UNATTENUATED
#define LIGHT_UNATTENUATED 0
#endif
#if defined(SHADE_VIEW_VECTOR) && defined(LIGHT_DIRECTIONAL) && !SHADE_DISTANT
#if LIGHT_DIRECTIONAL && !LIGHT_NO_DIRECTION
#define SHADE_PER_RAY_LIGHT 1
#endif
#endif
#ifdef SHADE_PER_RAY_LIGHT
vec3 rayLightVector = vec3(0.0, 0.0, 1.0);
vec3 rayHalfVector = vec3(0.0, 0.0, 1.0);
bool rayHalfValid = false;
void beginShadingRay() {
    rayLightVector = lightPosition / length(lightPosition);  // not 0: LIGHT_NO_DIRECTION
    vec3 h = SHADE_VIEW_VECTOR + rayLightVector;
    rayHalfValid = !(length(h) < 1e-6);
    rayHalfVector = rayHalfValid ? normalize(h) : vec3(0.0, 0.0, 1.0);
}
#else
void beginShadingRay() {}
#endif

// x^s with x^0 = 1 for every x, including 0 (pow(0, 0) is undefined in GLSL).
float safePow(float x, float s) { return s == 0.0 ? 1.0 : pow(max(x, 0.0), s); }

// x^shininess for the specular term. With SHININESS_BITS, by squaring: x^(2^k) for each set
// bit k multiplied in, the same value as safePow but for float rounding (llvmpipe's pow is
// exp2(s log2 x) in polynomial approximations), in an eighth of its instructions.
float specularPow(float x) {
#ifdef SHININESS_BITS
    x = max(x, 0.0);
    float r = 1.0;
#if SHININESS_BITS > 10
#error "SHININESS_BITS: at most 10 (shininess up to 1023)"
#endif
    // A constant trip count: NIR unrolls it (callgrind counts the same instructions as for
    // the chain written out).
    for (int k = 0; k < SHININESS_BITS; ++k) {
        if (k > 0) x *= x;
        r *= shadeShininessBit[k] ? x : 1.0;
    }
    return r;
#else
    return safePow(x, shadeShininess);
#endif
}

// What the light does at a sample position x before its normal is known (lightAt): the view
// vector V, the unit vector L toward the light, the half vector H = normalize(V + L) and the
// light's attenuation. None of it depends on the gradient, so raycaster.frag computes it
// before the sample's fetch, whose latency it then overlaps (0.97-0.99x on the MRI's Phong frame):
// after the fetch, the half vector's square root and division lay on the sample's chain of
// dependent instructions.
//
// A point light that sits on x (|p_L - x| <= 1e-12, or NaN) shines along the sample's normal, as in
// the reference: L and H then come from N (atLight). LIGHT_OFF_SAMPLES 1 (Raycaster::
// definesFor: a point light outside the volume's box, where no sample can lie) compiles
// that case out; without it every sample takes H from V + L after its normal, as before.
struct LightAt {
    vec3 V;
    vec3 L;        // toward the light; undefined where atLight
    vec3 H;        // normalize(V + L) where hValid
    bool hValid;   // V + L does not vanish (|V + L| >= 1e-6)
    bool atLight;  // the light sits on the sample
    float att;     // attenuation, without the visibility
};

#ifndef LIGHT_OFF_SAMPLES
#define LIGHT_OFF_SAMPLES 0
#endif
// The per-sample light (neither SHADE_DISTANT nor SHADE_PER_RAY_LIGHT) that may sit on a
// sample: the one case where L and H wait for the normal.
#if !SHADE_DISTANT && !defined(SHADE_PER_RAY_LIGHT) && !LIGHT_OFF_SAMPLES
#define LIGHT_MAY_SIT_ON_SAMPLE 1
#else
#define LIGHT_MAY_SIT_ON_SAMPLE 0
#endif

LightAt lightAt(vec3 x) {
    LightAt a;
#ifdef SHADE_VIEW_VECTOR
    a.V = SHADE_VIEW_VECTOR;  // the way back along the ray, set once per ray
#elif SHADE_DISTANT
    a.V = shadeDistantView;
#else
    a.V = shadeOrthographic ? -shadeViewDirection : normalize(shadeEye - x);
#endif
    a.atLight = false;
#if SHADE_DISTANT
    a.L = shadeDistantLight;
    a.att = shadeDistantAttenuation;
#if !defined(SHADE_VIEW_VECTOR)
    // distantHalf is 0 where the light is opposite the viewer: N then, as per sample.
    a.H = shadeDistantHalf;
    a.hValid = dot(shadeDistantHalf, shadeDistantHalf) > 0.0;
    return a;
#endif
#elif defined(SHADE_PER_RAY_LIGHT)
    // V + L is the ray's own: where it vanishes, every sample takes N, as below.
    a.L = rayLightVector;
    a.H = rayHalfVector;
    a.hValid = rayHalfValid;
    a.att = 1.0;
    return a;
#else
    vec3 toLight = shadePointLight ? shadeLight - x : shadeLight;
    float toLightLength = length(toLight);
    a.atLight = !(toLightLength > 1e-12) && bool(LIGHT_MAY_SIT_ON_SAMPLE);
    a.L = toLight / toLightLength;
    a.att = 1.0;
    if (shadePointLight && !bool(LIGHT_UNATTENUATED)) {
        float d = toLightLength;
        // Clamped as in the reference: a light with no constant term sitting on a sample.
        a.att = 1.0 / max(shadeAttenuation.x + shadeAttenuation.y * d + shadeAttenuation.z * d * d,
                          1e-12);
    }
#endif
#if LIGHT_MAY_SIT_ON_SAMPLE
    a.hValid = false;  // surfaceLightAt takes H from V + L itself
    a.H = vec3(0.0, 0.0, 1.0);
#else
    vec3 h = a.V + a.L;
    a.hValid = !(length(h) < 1e-6);
    a.H = a.hValid ? normalize(h) : vec3(0.0, 0.0, 1.0);
#endif
    return a;
}

// What the light does at a surface sample (docs/shading-model.md): the view vector V, the
// normal N (two-sided: turned toward V), the unit vector L toward the light (N where the light
// sits on the sample), the half vector H (N where V + L vanishes) and the light's attenuation
// times its visibility. Every local lighting model (Blinn-Phong, color bleeding, plugins'
// SHADE_FUNCTIONs) starts from it.
struct SurfaceLight {
    vec3 V;
    vec3 N;
    vec3 L;
    vec3 H;
    float att;
};
SurfaceLight surfaceLightAt(vec3 gradWorld, LightAt a, float visibility) {
    SurfaceLight s;
    s.V = a.V;
    s.N = -normalize(gradWorld);
    if (dot(s.N, s.V) < 0.0) s.N = -s.N;  // two-sided: boundaries are lit from either side
    s.att = a.att * visibility;
#if LIGHT_MAY_SIT_ON_SAMPLE
    // L = N where the light sits on the sample, and H from V + L after the normal.
    s.L = a.atLight ? s.N : a.L;
    vec3 h = s.V + s.L;
    s.H = length(h) < 1e-6 ? s.N : normalize(h);
#else
    s.L = a.L;
    s.H = a.hValid ? a.H : s.N;
#endif
    return s;
}
SurfaceLight surfaceLight(vec3 gradWorld, vec3 x, float visibility) {
    return surfaceLightAt(gradWorld, lightAt(x), visibility);
}

// Blinn-Phong where only the fraction `open` in [0,1] of the surroundings lets light in (the
// local occlusion of lib/colorbleeding.glsl; 1 for plain Blinn-Phong): the ambient and
// specular terms scale with it, the diffuse cosine is limited to it. `light` is lightAt(x)
// of the sample's world position x.
vec3 shadeBlinnPhongOpenAt(vec3 c, vec3 gradWorld, float gradLength, LightAt light,
                           float visibility, float open) {
    vec3 ambient = vec3(0.0);
#if SHADE_AMBIENT
    ambient = shadeAmbient * c * open;
#endif
    vec3 color = ambient;
    SurfaceLight s = surfaceLightAt(gradWorld, light, visibility);
#if SHADE_DIFFUSE
    color += s.att * shadeDiffuse * c * min(open, max(dot(s.N, s.L), 0.0));
#endif
#if SHADE_SPECULAR
    color += s.att * shadeSpecular * specularPow(dot(s.N, s.H)) * open;
#endif
    // No surface: ambient only. A select rather than an early return, which costs llvmpipe
    // its masks on every line after it (3 % of the precomputed MRI's fragment instructions);
    // what a zero gradient's normalize gives above is discarded here.
    return gradLength < ZERO_GRADIENT ? ambient : color;
}

vec3 shadeBlinnPhongOpen(vec3 c, vec3 gradWorld, float gradLength, vec3 x, float visibility,
                         float open) {
    return shadeBlinnPhongOpenAt(c, gradWorld, gradLength, lightAt(x), visibility, open);
}

// c: transfer-function color; gradWorld: the world-space gradient, or any positive multiple
// of it (pointing to higher values; only its direction is used: raycaster.frag passes a
// vector along it, worldAlong); gradLength: the gradient's length in voxel units; x: world position of the sample; visibility:
// the light's visibility at the sample in [0,1] (lib/shadows.glsl; 1 without shadows), which
// scales the diffuse and specular terms.
vec3 shadeBlinnPhong(vec3 c, vec3 gradWorld, float gradLength, vec3 x, float visibility) {
    return shadeBlinnPhongOpenAt(c, gradWorld, gradLength, lightAt(x), visibility, 1.0);
}

// shadeBlinnPhong with the sample's light computed before (lightAt(x)).
vec3 shadeBlinnPhongAt(vec3 c, vec3 gradWorld, float gradLength, LightAt light, float visibility) {
    return shadeBlinnPhongOpenAt(c, gradWorld, gradLength, light, visibility, 1.0);
}
