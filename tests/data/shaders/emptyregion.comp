// emptyRegion (lib/emptyspace.glsl) at the points of `points`, for EmptySpaceSkipping.
// PointsOnTheFarFaceBelongToTheLastVoxel: 1 where it reports empty space, else 0.
layout(local_size_x = 16) in;
uniform vec3 volumeDims;
#include "lib/emptyspace.glsl"
layout(std430, binding = 1) buffer Points { vec4 points[]; };
layout(std430, binding = 2) buffer Empty { float empty[]; };
uniform int count;

void main() {
    beginHoisting(gl_NumWorkGroups.x > 0u);
    beginEmptySpace();
    int k = int(gl_GlobalInvocationID.x);
    if (k >= count) return;
    vec3 lo, hi;
    empty[k] = emptyRegion(points[k].xyz, lo, hi) ? 1.0 : 0.0;
}
