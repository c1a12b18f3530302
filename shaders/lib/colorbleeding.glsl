// Color bleeding and local ambient occlusion (docs/colorbleeding.md; Ropinski et al. 2008),
// included by raycaster.frag when COLOR_BLEEDING is 1. Needs lib/shading.glsl.
// Two lookups per sample: the cluster id of the sample's cell (nearest), then the cluster's
// environment color E_env (rgb) and local occlusion O_env (a). Combination in YUV (BT.601):
//   chroma:    UV = mix(UV(tau_rgb), UV(E_env / O_env), w), w = min(strength O_env, 1), at the
//              luminance of tau_rgb (the albedo keeps its brightness, takes the environment's hue);
//   luminance: albedo * (ka I_a (1 - O_env) + S att kd I_d min(1 - O_env, max(N.L, 0))),
//              i.e. Y = Y(albedo) min(1 - O_env, N.L) for white lights;
//   specular:  + S att ks I_s (N.H)^shininess (1 - O_env) (SHADE_SPECULAR, optional).
// Zero gradient: the ambient term only, as in shadeBlinnPhong. Every term is finite: O_env
// is in [0,1], E_env / O_env is only formed where O_env > 1e-6.
layout(binding = 6) uniform usampler3D colorBleedingClusters;
layout(binding = 7) uniform sampler2D colorBleedingEnvironment;
uniform ivec3 colorBleedingGrid;     // cells per axis of the cluster-id texture
uniform int colorBleedingWidth;      // texels per row of the environment texture
uniform float colorBleedingStrength;
// The three above, read once per invocation by beginColorBleeding() (lib/hoisting.glsl).
ivec3 bleedGrid = ivec3(0);
int bleedWidth = 0;
float bleedStrength = 0.0;
void beginColorBleeding() {
    bleedGrid = hoisted(colorBleedingGrid);
    bleedWidth = hoisted(colorBleedingWidth);
    bleedStrength = hoisted(colorBleedingStrength);
}

vec3 rgbToYuv(vec3 c) {
    float y = dot(c, vec3(0.299, 0.587, 0.114));
    return vec3(y, 0.492 * (c.b - y), 0.877 * (c.r - y));
}

vec3 yuvToRgb(vec3 yuv) {
    float r = yuv.x + yuv.z / 0.877;
    float b = yuv.x + yuv.y / 0.492;
    float g = (yuv.x - 0.299 * r - 0.114 * b) / 0.587;
    return vec3(r, g, b);
}

vec4 colorBleedingEnvironmentOfCell(ivec3 cell) {
    int id = int(texelFetch(colorBleedingClusters, cell, 0).r);
    return texelFetch(colorBleedingEnvironment, ivec2(id % bleedWidth, id / bleedWidth), 0);
}

// (E_env, O_env) at texture position p: the cell containing p (2 lookups), or with
// COLOR_BLEEDING_TRILINEAR (a define from the port data, as the deep shadow map's filter:
// llvmpipe pays for both sides of a branch on a uniform) the trilinear blend of the eight
// cells around p (16 lookups; cell centres at (c + 0.5) / grid, clamped at the border).
vec4 colorBleedingEnvironmentAt(vec3 p) {
    vec3 g = vec3(bleedGrid);
#if COLOR_BLEEDING_TRILINEAR
    vec3 q = p * g - 0.5;
    ivec3 c0 = ivec3(floor(q));
    vec3 f = q - vec3(c0);
    vec4 e = vec4(0.0);
    for (int k = 0; k < 8; ++k) {
        ivec3 o = ivec3(k & 1, (k >> 1) & 1, k >> 2);
        vec3 w = mix(1.0 - f, f, vec3(o));
        e += w.x * w.y * w.z *
             colorBleedingEnvironmentOfCell(clamp(c0 + o, ivec3(0), bleedGrid - 1));
    }
    return e;
#else
    return colorBleedingEnvironmentOfCell(clamp(ivec3(floor(p * g)), ivec3(0), bleedGrid - 1));
#endif
}

vec3 shadeColorBleeding(vec3 c, vec3 gWorld, float gLength, vec3 x, float visibility, vec3 p) {
    vec4 env = colorBleedingEnvironmentAt(p);
    float occlusion = clamp(env.a, 0.0, 1.0);
    float open = 1.0 - occlusion;
    vec3 albedo = c;
    if (occlusion > 1e-6) {
        vec3 environmentColor = env.rgb / occlusion;  // the neighbours' mean color
        float w = min(bleedStrength * occlusion, 1.0);
        vec3 yuv = rgbToYuv(c);
        yuv.yz = mix(yuv.yz, rgbToYuv(environmentColor).yz, w);
        albedo = max(yuvToRgb(yuv), vec3(0.0));
    }
    return shadeBlinnPhongOpen(albedo, gWorld, gLength, x, visibility, open);
}
