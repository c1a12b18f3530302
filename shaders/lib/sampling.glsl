// Volume sampling shared by every raycaster.
#pragma once

// Maps a sampled texture value to the transfer-function coordinate: t * s + o (see
// core/scene.h, volumeTextureToTF).
uniform vec2 volumeToTF;

float sampleIntensity(sampler3D volume, vec3 p) {
    return texture(volume, p).r * volumeToTF.x + volumeToTF.y;
}

vec4 classify(sampler1D transferFunction, float intensity) {
    return texture(transferFunction, clamp(intensity, 0.0, 1.0));
}
