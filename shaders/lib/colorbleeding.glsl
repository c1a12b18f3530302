// Color bleeding and local ambient occlusion (docs/colorbleeding.md), included by
// raycaster.frag when COLOR_BLEEDING is 1. Needs lib/shading.glsl.
layout(binding = 6) uniform sampler3D colorBleedingClusters;
layout(binding = 7) uniform sampler2D colorBleedingEnvironment;

vec3 shadeColorBleeding(vec3 c, vec3 gWorld, float gLength, vec3 x, float visibility, vec3 p) {
    return shadeBlinnPhong(c, gWorld, gLength, x, visibility);
}
