// Front-to-back direct volume rendering between entry and exit points.
#include "lib/sampling.glsl"
#include "lib/compositing.glsl"

layout(binding = 0) uniform sampler2D entryPoints;
layout(binding = 1) uniform sampler2D exitPoints;
layout(binding = 2) uniform sampler3D volume;
layout(binding = 3) uniform sampler1D transferFunction;

uniform vec3 volumeDims;       // voxels per axis
uniform float samplingRate;    // samples per voxel length
uniform float ertThreshold;    // early ray termination when accumulated alpha reaches this
uniform vec4 background;       // straight (not premultiplied) color
uniform mat4 textureToClip;    // for the depth of the first contributing sample

in vec2 uv;
layout(location = 0) out vec4 fragColor;

const int MAX_SAMPLES = 1 << 20;

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 entry = texelFetch(entryPoints, px, 0);
    vec4 exit = texelFetch(exitPoints, px, 0);
    gl_FragDepth = 1.0;
    if (entry.a == 0.0 || exit.a == 0.0) {
        fragColor = overBackground(vec4(0.0), background);
        return;
    }
    vec3 dir = exit.xyz - entry.xyz;
    float lengthVoxels = length(dir * volumeDims);
    int n = int(clamp(ceil(lengthVoxels * samplingRate), 1.0, float(MAX_SAMPLES)));
    float stepVoxels = lengthVoxels / float(n);

    vec4 acc = vec4(0.0);
    bool hit = false;
    for (int i = 0; i < n; ++i) {
        // Midpoint rule: sample i sits at the centre of its segment.
        vec3 p = entry.xyz + dir * ((float(i) + 0.5) / float(n));
        vec4 c = classify(transferFunction, sampleIntensity(volume, p));
        if (c.a > 0.0) {
            if (!hit) {
                vec4 clip = textureToClip * vec4(p, 1.0);
                gl_FragDepth = clamp(clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);
                hit = true;
            }
            compositeFrontToBack(acc, correctOpacity(c, stepVoxels));
            if (acc.a >= ertThreshold) break;
        }
    }
    fragColor = overBackground(acc, background);
}
