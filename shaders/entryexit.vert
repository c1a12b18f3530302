// Proxy geometry: the unit cube in texture coordinates, placed by textureToClip.
layout(location = 0) in vec3 position;
uniform mat4 textureToClip;
out vec3 texCoord;
void main() {
    texCoord = position;
    gl_Position = textureToClip * vec4(position, 1.0);
}
