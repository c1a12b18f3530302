#version 450 core
// order.glsl is not next to this file: the first search path that has it wins.
#include "order.glsl"
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(orderValue()); }
