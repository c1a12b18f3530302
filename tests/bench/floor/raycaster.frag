// The llvmpipe floor of issue #10 (../shared/STACK.md): the bare front-to-back loop of a
// minimal ray caster, with nothing Lucent's raycaster.frag adds (no skipping, no opacity
// correction, no depth, no shading). scripts/floor_compare.py puts this directory first on
// LUCENT_SHADER_PATH, so that the Raycaster draws with this shader in its place and counts
// its samples the same way (COUNT_SAMPLES); the Raycaster's other defines and uniforms are
// ignored. Not a renderer: a yardstick for the time per sample.
layout(binding = 0) uniform sampler2D entryPoints;
layout(binding = 1) uniform sampler2D exitPoints;
layout(binding = 2) uniform sampler3D volume;
layout(binding = 3) uniform sampler1D transferFunction;
uniform vec3 volumeDims;
uniform float samplingRate;
uniform float ertThreshold;
uniform vec2 volumeToTF;

in vec2 uv;
layout(location = 0) out vec4 fragColor;

#ifdef COUNT_SAMPLES
layout(std430, binding = 0) buffer SampleCounter { uint samplesLow; uint samplesHigh; };
void countSamples(uint n) {
    uint before = atomicAdd(samplesLow, n);
    if (before + n < before) atomicAdd(samplesHigh, 1u);
}
#endif

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 entry = texelFetch(entryPoints, px, 0);
    vec4 exit = texelFetch(exitPoints, px, 0);
    fragColor = vec4(0.0);
    if (entry.a == 0.0 || exit.a == 0.0) return;
    vec3 dir = exit.xyz - entry.xyz;
    int n = int(ceil(length(dir * volumeDims) * samplingRate));
    vec4 acc = vec4(0.0);
    int taken = n;
    for (int i = 0; i < n; ++i) {
        vec3 p = entry.xyz + dir * ((float(i) + 0.5) / float(n));
        vec4 c = texture(transferFunction, texture(volume, p).r * volumeToTF.x + volumeToTF.y);
        acc += (1.0 - acc.a) * c.a * vec4(c.rgb, 1.0);
        if (acc.a >= ertThreshold) {
            taken = i + 1;
            break;
        }
    }
#ifdef COUNT_SAMPLES
    countSamples(uint(taken));
#endif
    fragColor = acc;
}
