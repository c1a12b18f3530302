#version 450 core

#include "lib/does_not_exist.glsl"
out vec4 c;
void main() { c = vec4(1.0); }
