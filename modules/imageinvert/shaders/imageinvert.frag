// Inverts straight color, working on premultiplied input: c' = a (1 - c/a) = a - c.
layout(binding = 0) uniform sampler2D inputImage;
uniform float amount;
layout(location = 0) out vec4 color;
void main() {
    vec4 c = texelFetch(inputImage, ivec2(gl_FragCoord.xy), 0);
    vec3 inverted = vec3(c.a) - c.rgb;
    color = vec4(mix(c.rgb, inverted, amount), c.a);
}
