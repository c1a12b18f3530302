#version 450 core
#include "lib/cycle_a.glsl"
void main() {}
