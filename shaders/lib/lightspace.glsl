// The light's view of the volume: the GLSL twin of core/lightframe.h (keep them in step).
// Uniforms are set by setLightFrameUniforms (core/shadinguniforms.h).
#pragma once
#include "lib/hoisting.glsl"

uniform int lightProjection;  // 0 orthographic, 1 perspective, 2 omnidirectional
uniform vec3 lightOrigin;
uniform vec3 lightForward;
uniform vec3 lightRight;
uniform vec3 lightUp;
uniform float lightExtent;

// The uniforms above, read once per invocation by beginLightSpace() (after beginHoisting();
// lib/hoisting.glsl): shadow-map lookups run inside the sampling loop.
int lightFrameProjection = 0;
vec3 lightFrameOrigin = vec3(0.0), lightFrameForward = vec3(0.0);
vec3 lightFrameRight = vec3(0.0), lightFrameUp = vec3(0.0);
float lightFrameExtent = 0.0;
void beginLightSpace() {
    lightFrameProjection = hoisted(lightProjection);
    lightFrameOrigin = hoisted(lightOrigin);
    lightFrameForward = hoisted(lightForward);
    lightFrameRight = hoisted(lightRight);
    lightFrameUp = hoisted(lightUp);
    lightFrameExtent = hoisted(lightExtent);
}

float signNotZero(float v) { return v < 0.0 ? -1.0 : 1.0; }

vec2 octahedralEncode(vec3 n) {
    float l1 = abs(n.x) + abs(n.y) + abs(n.z);
    if (!(l1 > 0.0)) return vec2(0.5);
    vec2 p = n.xy / l1;
    if (n.z < 0.0)
        p = vec2((1.0 - abs(p.y)) * signNotZero(p.x), (1.0 - abs(p.x)) * signNotZero(p.y));
    return p * 0.5 + 0.5;
}

vec3 octahedralDecode(vec2 uv) {
    vec2 p = uv * 2.0 - 1.0;
    vec3 n = vec3(p, 1.0 - abs(p.x) - abs(p.y));
    if (n.z < 0.0) {
        float x = n.x;
        n.x = (1.0 - abs(n.y)) * signNotZero(x);
        n.y = (1.0 - abs(x)) * signNotZero(n.y);
    }
    return normalize(n);
}

// (u, v, depth) of world point x; false outside the map.
bool lightProject(vec3 x, out vec3 uvd) {
    vec3 d = x - lightFrameOrigin;
    if (lightFrameProjection == 0) {
        uvd = vec3(dot(d, lightFrameRight) / (2.0 * lightFrameExtent) + 0.5,
                   dot(d, lightFrameUp) / (2.0 * lightFrameExtent) + 0.5, dot(d, lightFrameForward));
    } else if (lightFrameProjection == 1) {
        float z = dot(d, lightFrameForward);
        if (!(z > 0.0)) return false;
        uvd = vec3(dot(d, lightFrameRight) / (z * lightFrameExtent) * 0.5 + 0.5,
                   dot(d, lightFrameUp) / (z * lightFrameExtent) * 0.5 + 0.5, length(d));
    } else {
        float len = length(d);
        vec3 n = len > 0.0 ? d / len : lightFrameForward;
        uvd = vec3(octahedralEncode(vec3(dot(n, lightFrameRight), dot(n, lightFrameUp), dot(n, lightFrameForward))),
                   len);
        return true;
    }
    return all(greaterThanEqual(uvd.xy, vec2(0.0))) && all(lessThanEqual(uvd.xy, vec2(1.0)));
}

// The ray of map coordinate uv: origin o, unit direction d (world space).
void lightRay(vec2 uv, out vec3 o, out vec3 d) {
    vec2 p = uv * 2.0 - 1.0;
    if (lightFrameProjection == 0) {
        o = lightFrameOrigin + lightFrameRight * (p.x * lightFrameExtent) + lightFrameUp * (p.y * lightFrameExtent);
        d = lightFrameForward;
    } else if (lightFrameProjection == 1) {
        o = lightFrameOrigin;
        d = normalize(lightFrameForward + lightFrameRight * (p.x * lightFrameExtent) + lightFrameUp * (p.y * lightFrameExtent));
    } else {
        vec3 n = octahedralDecode(uv);
        o = lightFrameOrigin;
        d = n.x * lightFrameRight + n.y * lightFrameUp + n.z * lightFrameForward;
    }
}
