#version 450 core
// a.glsl includes sub/b.glsl (relative to lib/), which includes common.glsl (search path);
// common.glsl is included again directly, which include-once must absorb.
#include "lib/a.glsl"
#include "common.glsl"
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(fromA(), fromB(), commonValue(), 1.0); }
