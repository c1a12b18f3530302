#version 450 core
// common.glsl is first included inside a block that is compiled out, then unconditionally:
// the second include must still bring its text (include-once by guard, not by omission).
#ifdef NEVER_DEFINED
#include "common.glsl"
#endif
#include "common.glsl"
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(commonValue(), 0.0, 0.0, 1.0); }
