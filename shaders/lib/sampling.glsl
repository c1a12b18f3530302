// Volume sampling shared by every raycaster.
#pragma once
#include "lib/hoisting.glsl"

// Maps a sampled texture value to the transfer-function coordinate: t * s + o (see
// core/scene.h, volumeTextureToTF).
uniform vec2 volumeToTF;
vec2 sampleToTF = vec2(0.0);  // volumeToTF, read once by beginSampling() (lib/hoisting.glsl)

// Call once per invocation, after beginHoisting().
void beginSampling() { sampleToTF = hoisted(volumeToTF); }

float sampleIntensity(sampler3D volume, vec3 p) {
    return texture(volume, p).r * sampleToTF.x + sampleToTF.y;
}

vec4 classify(sampler1D transferFunction, float intensity) {
    return texture(transferFunction, clamp(intensity, 0.0, 1.0));
}

// The classified opacity at texture position p: what the light's passes and the shadow rays
// sample, and the field GRADIENT_FROM_ALPHA differentiates.
float opacityAt(sampler3D volume, sampler1D transferFunction, vec3 p) {
    return classify(transferFunction, sampleIntensity(volume, p)).a;
}
