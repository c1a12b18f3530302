#version 450 core
#include "lib/value.glsl"
layout(location = 0) out vec4 fragColor;
void main() {
    fragColor = vec4(undefinedThing, 0.0, 0.0, 1.0);
}
