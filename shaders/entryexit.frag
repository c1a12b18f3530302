// Writes the texture coordinate of the proxy surface; alpha 1 marks a valid ray end.
in vec3 texCoord;
layout(location = 0) out vec4 color;
void main() { color = vec4(clamp(texCoord, 0.0, 1.0), 1.0); }
