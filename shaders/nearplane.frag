// Entry points where the near plane cuts the volume (the camera is inside it or the front
// faces are clipped): unproject the pixel onto the near plane and keep it if inside the box.
// Front faces drawn afterwards overwrite these where they are visible.
in vec2 ndc;
uniform mat4 clipToTexture;
layout(location = 0) out vec4 color;
void main() {
    vec4 p = clipToTexture * vec4(ndc, -1.0, 1.0);
    vec3 t = p.xyz / p.w;
    const float eps = 1e-6;
    if (any(lessThan(t, vec3(-eps))) || any(greaterThan(t, vec3(1.0 + eps)))) discard;
    color = vec4(clamp(t, 0.0, 1.0), 1.0);
}
