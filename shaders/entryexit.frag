// One pass for both ends of every ray (EntryExitPoints): the box's back faces, each pixel's
// exit point (the face's texture coordinate, output 0), and its entry point (output 1): where
// the pixel's ray from the camera enters the box, or crosses the near plane where that is
// later (a camera inside the volume, or a near plane cutting the box). The ray is built from
// the camera frame and the exit point, not by unprojecting through inverse(P V): with the tiny
// near plane of a camera inside the volume that inverse is ill-conditioned in float.
#include "lib/box.glsl"
in vec3 texCoord;
uniform mat4 textureToWorld;
uniform mat4 worldToTexture;
uniform vec3 eye;
uniform vec3 forward;      // unit view direction, world space
uniform float nearPlane;
uniform int orthographic;
layout(location = 0) out vec4 exitPoint;
layout(location = 1) out vec4 entryPoint;

void main() {
    vec3 exitTexture = clamp(texCoord, 0.0, 1.0);
    exitPoint = vec4(exitTexture, 1.0);
    vec3 exitWorld = (textureToWorld * vec4(texCoord, 1.0)).xyz;
    float depth = dot(exitWorld - eye, forward);  // at least nearPlane: the rasterizer clipped
    // The ray o + t (exit - o), t in [0, 1]: from the eye (perspective, the near plane at
    // t = near / depth) or from the exit's foot on the near plane (orthographic, at t = 0).
    vec3 originWorld = orthographic != 0 ? exitWorld - forward * (depth - nearPlane) : eye;
    float tNear = orthographic != 0 ? 0.0 : nearPlane / depth;
    vec3 o = (worldToTexture * vec4(originWorld, 1.0)).xyz;
    vec3 d = texCoord - o;
    float t = max(boxEntry(o, d, vec3(0.0), vec3(1.0)), tNear);
    // t beyond the exit: a ray that grazes an edge (no length either way).
    vec3 entry = clamp(o + min(t, 1.0) * d, 0.0, 1.0);
    entryPoint = vec4(entry, t <= 1.0 ? 1.0 : 0.0);
}
