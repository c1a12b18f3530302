// Kajiya-Kay strand lighting blended with Blinn-Phong (docs/anisotropic.md); the GLSL twin of
// modules/anisotropic/kajiyakay.h. Uses the light, material and view uniforms of core's
// lib/shading.glsl. Feature define:
//   FIBER_SOURCE  FIBER_AXIS: T = normalize(A - (A.N) N);
//                 FIBER_GRADIENT_TANGENT: T = normalize(N x A); A = fiberAxis (world space).
#pragma once

#include "lib/shading.glsl"

#define FIBER_AXIS 0
#define FIBER_GRADIENT_TANGENT 1
#ifndef FIBER_SOURCE
#define FIBER_SOURCE FIBER_AXIS
#endif

uniform vec3 fiberAxis;  // A, world space
uniform float blend;     // 0: Blinn-Phong, 1: Kajiya-Kay, linear in between
// Both read once per ray (raycaster.frag's SHADE_BEGIN, lib/hoisting.glsl), after
// beginShading().
vec3 rayFiberAxis = vec3(0.0);
float rayBlend = 0.0;
void beginAnisotropic() {
    rayFiberAxis = hoisted(fiberAxis);
    rayBlend = hoisted(blend);
}

const float FIBER_DEGENERATE = 1e-6;

// A unit tangent perpendicular to the unit normal n: n x e, e the coordinate axis least
// aligned with n (first of x, y, z on ties), so |n x e| >= sqrt(2/3) and never degenerates.
vec3 anyTangent(vec3 n) {
    vec3 a = abs(n);
    vec3 e = (a.x <= a.y && a.x <= a.z) ? vec3(1.0, 0.0, 0.0)
           : (a.y <= a.z)               ? vec3(0.0, 1.0, 0.0)
                                        : vec3(0.0, 0.0, 1.0);
    return normalize(cross(n, e));
}

// The strand tangent for the unit normal n; anyTangent(n) where A is parallel to n or zero.
vec3 fiberTangent(vec3 n) {
#if FIBER_SOURCE == FIBER_GRADIENT_TANGENT
    vec3 t = cross(n, rayFiberAxis);
#else
    vec3 t = rayFiberAxis - dot(rayFiberAxis, n) * n;
#endif
    float len = length(t);
    return len >= FIBER_DEGENERATE ? t / len : anyTangent(n);
}

// Kajiya & Kay 1989: for unit T, L (towards the light), V (towards the eye)
//   diffuse  = kd c I_d sin(T, L),           sin(T, L) = sqrt(1 - (T.L)^2)
//   specular = ks I_s max(sin(T, L) sin(T, V) - (T.L)(T.V), 0)^shininess,  x^0 = 1
// the cosine of the angle between V and the cone of mirror directions around T.
// Returns the lit part only (diffuse + specular, before attenuation).
vec3 kajiyaKayLit(vec3 c, vec3 T, vec3 L, vec3 V) {
    float tl = clamp(dot(T, L), -1.0, 1.0);
    float tv = clamp(dot(T, V), -1.0, 1.0);
    float sinTL = sqrt(max(1.0 - tl * tl, 0.0));
    float sinTV = sqrt(max(1.0 - tv * tv, 0.0));
    vec3 lit = vec3(0.0);
#if SHADE_DIFFUSE
    lit += shadeDiffuse * c * sinTL;
#endif
#if SHADE_SPECULAR
    lit += shadeSpecular * safePow(sinTL * sinTV - tl * tv, shadeShininess);
#endif
    return lit;
}

// Same arguments as shadeBlinnPhong (core lib/shading.glsl), which it blends with:
//   c_shaded = (1 - blend) BlinnPhong + blend (ka c I_a + att KajiyaKayLit).
// Zero gradient: ambient only, in both models.
vec3 shadeAnisotropic(vec3 c, vec3 gradWorld, float gradLength, vec3 x, float visibility) {
    vec3 phong = shadeBlinnPhong(c, gradWorld, gradLength, x, visibility);
    if (rayBlend <= 0.0 || gradLength < ZERO_GRADIENT) return phong;
    vec3 color = vec3(0.0);
#if SHADE_AMBIENT
    color += shadeAmbient * c;
#endif
    // N, V, L and att exactly as shadeBlinnPhong derives them (docs/shading-model.md).
    SurfaceLight s = surfaceLight(gradWorld, x, visibility);
    vec3 N = s.N, L = s.L, V = s.V;
    float att = s.att;
    color += att * kajiyaKayLit(c, fiberTangent(N), L, V);
    return mix(phong, color, rayBlend);
}
