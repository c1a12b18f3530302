// Gamma on straight color; input and output are premultiplied.
layout(binding = 0) uniform sampler2D inputImage;
uniform float inverseGamma;
layout(location = 0) out vec4 color;
void main() {
    vec4 c = texelFetch(inputImage, ivec2(gl_FragCoord.xy), 0);
    vec3 straight = c.a > 0.0 ? c.rgb / c.a : vec3(0.0);
    color = vec4(pow(straight, vec3(inverseGamma)) * c.a, c.a);
}
