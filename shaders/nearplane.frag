// Entry points where the near plane cuts the volume (the camera is inside it or the front
// faces are clipped): the pixel's point on the near plane, kept if inside the box. Front faces
// drawn afterwards overwrite these where they are visible.
// The point is built from the camera frame (eye + near * ray direction) rather than by
// unprojecting through inverse(P V): with the tiny near plane of a camera inside the volume
// that inverse is ill-conditioned in float and the entry points come out faceted.
in vec2 ndc;
uniform mat4 worldToTexture;
uniform vec3 eye;
uniform vec3 right;      // camera frame in world space, unit vectors
uniform vec3 up;
uniform vec3 forward;
uniform vec2 halfExtent; // perspective: tan(fovy/2) * (aspect, 1); orthographic: half width, height
uniform float nearPlane;
uniform int orthographic;
layout(location = 0) out vec4 color;
void main() {
    vec3 world;
    if (orthographic != 0)
        world = eye + right * (ndc.x * halfExtent.x) + up * (ndc.y * halfExtent.y) + forward * nearPlane;
    else
        world = eye + nearPlane * (forward + right * (ndc.x * halfExtent.x) + up * (ndc.y * halfExtent.y));
    vec3 t = (worldToTexture * vec4(world, 1.0)).xyz;
    const float eps = 1e-6;
    if (any(lessThan(t, vec3(-eps))) || any(greaterThan(t, vec3(1.0 + eps)))) discard;
    color = vec4(clamp(t, 0.0, 1.0), 1.0);
}
