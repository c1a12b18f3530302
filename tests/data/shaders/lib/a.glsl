#include "sub/b.glsl"
float fromA() { return 0.5; }
