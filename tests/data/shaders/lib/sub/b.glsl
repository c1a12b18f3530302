#include "common.glsl"
float fromB() { return commonValue() * 3.0; }
