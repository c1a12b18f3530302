// emptyOctant (lib/emptyspace.glsl) at the points of `points` for the octant of signs
// `points[k].w` (bits x, y, z set for minus), for EmptySpaceSkipping.OctantBoxesAreEmpty:
// per point (empty 0 or 1, lo) and hi.
layout(local_size_x = 16) in;
uniform vec3 volumeDims;
#define SKIP_OCTANTS 1
#include "lib/emptyspace.glsl"
layout(std430, binding = 1) buffer Points { vec4 points[]; };
layout(std430, binding = 2) buffer Boxes { vec4 boxes[]; };  // 2 per point
uniform int count;

void main() {
    beginHoisting(gl_NumWorkGroups.x > 0u);
    beginEmptySpace();
    int k = int(gl_GlobalInvocationID.x);
    if (k >= count) return;
    int octant = int(points[k].w);
    // The direction of that octant, and the octant's reading of it (octantRay).
    vec3 dir = vec3((octant & 1) != 0 ? -1.0 : 1.0, (octant & 2) != 0 ? -1.0 : 1.0,
                    (octant & 4) != 0 ? -1.0 : 1.0);
    OctantRay r = octantRay(dir);
    vec3 lo, hi;
    bool empty = emptyOctant(points[k].xyz, r.aheadTexel, r.aheadChannel, r.aheadUp, lo, hi);
    boxes[2 * k] = vec4(empty ? 1.0 : 0.0, lo);
    boxes[2 * k + 1] = vec4(hi, 0.0);
}
