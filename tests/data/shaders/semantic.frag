#version 450 core
#ifdef WRAPPED
#include "lib/undeclared.glsl"
#endif
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(undeclared(), 0.0, 0.0, 1.0); }
