#version 450 core
#include "common.glsl"  // a comment after the file name is allowed
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(commonValue(), 0.0, 0.0, 1.0); }
