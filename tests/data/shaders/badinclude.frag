#version 450 core
#include "common.glsl" junk
void main() {}
