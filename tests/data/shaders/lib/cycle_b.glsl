// Back to a: a cycle.
#include "cycle_a.glsl"
