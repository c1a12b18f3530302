#version 450 core
#ifdef NEVER_DEFINED
#include "common.glsl"
#endif
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(undefinedAfterFalseBlock); }
