// The light's view of the volume: the GLSL twin of core/lightframe.h (keep them in step).
// Uniforms are set by setLightFrameUniforms (core/shadinguniforms.h).
#pragma once

uniform int lightProjection;  // 0 orthographic, 1 perspective, 2 omnidirectional
uniform vec3 lightOrigin;
uniform vec3 lightForward;
uniform vec3 lightRight;
uniform vec3 lightUp;
uniform float lightExtent;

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
    vec3 d = x - lightOrigin;
    if (lightProjection == 0) {
        uvd = vec3(dot(d, lightRight) / (2.0 * lightExtent) + 0.5,
                   dot(d, lightUp) / (2.0 * lightExtent) + 0.5, dot(d, lightForward));
    } else if (lightProjection == 1) {
        float z = dot(d, lightForward);
        if (!(z > 0.0)) return false;
        uvd = vec3(dot(d, lightRight) / (z * lightExtent) * 0.5 + 0.5,
                   dot(d, lightUp) / (z * lightExtent) * 0.5 + 0.5, length(d));
    } else {
        float len = length(d);
        vec3 n = len > 0.0 ? d / len : lightForward;
        uvd = vec3(octahedralEncode(vec3(dot(n, lightRight), dot(n, lightUp), dot(n, lightForward))),
                   len);
        return true;
    }
    return all(greaterThanEqual(uvd.xy, vec2(0.0))) && all(lessThanEqual(uvd.xy, vec2(1.0)));
}

// The ray of map coordinate uv: origin o, unit direction d (world space).
void lightRay(vec2 uv, out vec3 o, out vec3 d) {
    vec2 p = uv * 2.0 - 1.0;
    if (lightProjection == 0) {
        o = lightOrigin + lightRight * (p.x * lightExtent) + lightUp * (p.y * lightExtent);
        d = lightForward;
    } else if (lightProjection == 1) {
        o = lightOrigin;
        d = normalize(lightForward + lightRight * (p.x * lightExtent) + lightUp * (p.y * lightExtent));
    } else {
        vec3 n = octahedralDecode(uv);
        o = lightOrigin;
        d = n.x * lightRight + n.y * lightUp + n.z * lightForward;
    }
}
