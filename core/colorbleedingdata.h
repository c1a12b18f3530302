#pragma once
// Port data of color bleeding and local ambient occlusion (docs/colorbleeding.md): made by
// the ColorBleeding processor, read by the Raycaster with shading = colorBleeding.
#include <memory>

#include "core/gl/gltexture.h"
#include "core/port.h"

namespace lucent {

class Program;

/// Per voxel a cluster id, per cluster the environment color E_env and occlusion O_env for
/// the current transfer function.
struct ColorBleedingData {
    std::shared_ptr<Texture3D> clusterIds;   // one id per voxel
    std::shared_ptr<Texture2D> environment;  // per cluster: rgb = E_env, a = O_env
    int clusters = 0;
};

/// Binds the textures to units 6 and 7 and sets the uniforms that lib/colorbleeding.glsl
/// reads. Called by the Raycaster after it bound its own textures.
void bindColorBleeding(Program& program, const ColorBleedingData& data);

template <> struct PortTraits<ColorBleedingData> {
    static constexpr const char* name = "ColorBleeding";
    static constexpr const char* color = "#aa5522";
};

}  // namespace lucent
