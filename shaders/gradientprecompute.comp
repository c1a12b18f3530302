// One gradient per voxel centre, with the same estimators the raycaster uses per sample.
// GRADIENT_FORMAT is the image format qualifier (rgba16f, rgba32f, rgba8_snorm or rgba8);
// with GRADIENT_PACKED (rgba8_snorm, rgba8) a texel is the direction scaled by sqrt(min(|g| /
// packedScale, 1)) (core/gradientvolume.h), in offset binary with GRADIENT_OFFSET_BINARY.
layout(local_size_x = 8, local_size_y = 8, local_size_z = 4) in;

#include "lib/sampling.glsl"
layout(binding = 2) uniform sampler3D volume;
#include "lib/gradients.glsl"

layout(binding = 0, GRADIENT_FORMAT) uniform writeonly image3D gradientImage;
uniform ivec3 dims;
uniform float packedScale;

void main() {
    beginHoisting(gl_NumWorkGroups.x > 0u);  // lib/hoisting.glsl
    beginSampling();
    beginGradients();
    ivec3 v = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(v, dims))) return;
    vec3 g = computeGradient((vec3(v) + 0.5) / vec3(dims));
#ifdef GRADIENT_PACKED
    float len = length(g);
    // v = g sqrt(|g| / packedScale) / |g|: |v| = sqrt(|g| / packedScale). Interpolating v
    // weights each voxel's direction by the square root of its length (near what
    // interpolating g does), and the square root spends the 8 bits on small gradients.
    float w = sqrt(min(len / packedScale, 1.0));
    vec3 dir = len > 0.0 ? g / len * w : vec3(0.0);
#ifdef GRADIENT_OFFSET_BINARY
    // rgba8: 128 + 127 v in [1, 255], 128 exactly for a zero gradient; w the voxel's value.
    // Codes rounded here and stored a quarter above: the same code whether the conversion
    // to unorm rounds to nearest or truncates (GL allows either).
    vec4 code = vec4(round(128.0 + 127.0 * dir), round(texelFetch(volume, v, 0).r * 255.0));
    imageStore(gradientImage, v, (code + 0.25) / 255.0);
#else
    imageStore(gradientImage, v, vec4(dir, w));
#endif
#else
    // w: the volume texture's value at the voxel, so that a raycaster reads value and
    // gradient with one trilinear fetch (core/gradientvolume.h).
    imageStore(gradientImage, v, vec4(g, texelFetch(volume, v, 0).r));
#endif
}
