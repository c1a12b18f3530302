// One gradient per voxel centre, with the same estimators the raycaster uses per sample.
// GRADIENT_FORMAT is the image format qualifier (rgba16f or rgba32f).
layout(local_size_x = 8, local_size_y = 8, local_size_z = 4) in;

#include "lib/sampling.glsl"
layout(binding = 2) uniform sampler3D volume;
#include "lib/gradients.glsl"

layout(binding = 0, GRADIENT_FORMAT) uniform writeonly image3D gradientImage;
uniform ivec3 dims;

void main() {
    ivec3 v = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(v, dims))) return;
    vec3 g = computeGradient((vec3(v) + 0.5) / vec3(dims));
    imageStore(gradientImage, v, vec4(g, length(g)));
}
