// The slab tests of lib/box.glsl side by side, for EmptySpaceSkipping.BoxRayJumpsAsTheGeneralSlabTest:
// per case the general boxExit and boxEntry, then those of the ray prepared by boxRay.
layout(local_size_x = 16) in;
#include "lib/box.glsl"
struct Case {
    vec4 o, d, lo, hi;
};
layout(std430, binding = 1) buffer Cases { Case cases[]; };
layout(std430, binding = 2) buffer Results { vec4 results[]; };
uniform int count;

void main() {
    int k = int(gl_GlobalInvocationID.x);
    if (k >= count) return;
    Case c = cases[k];
    BoxRay r = boxRay(c.o.xyz, c.d.xyz);
    results[k] = vec4(boxExit(c.o.xyz, c.d.xyz, c.lo.xyz, c.hi.xyz),
                      boxEntry(c.o.xyz, c.d.xyz, c.lo.xyz, c.hi.xyz),
                      boxExit(r, c.lo.xyz, c.hi.xyz), boxEntry(r, c.lo.xyz, c.hi.xyz));
}
