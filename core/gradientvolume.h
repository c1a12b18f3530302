#pragma once
// Port data: gradients precomputed per voxel (GradientPrecompute), read by raycasters with one
// trilinear lookup instead of evaluating a gradient filter per sample.
#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "core/gl/gltexture.h"
#include "core/port.h"

namespace lucent {

struct GradientVolume {
    /// One texel per voxel. RGBA16F or RGBA32F: xyz = gradient of the transfer-function
    /// coordinate in voxel units (docs/shading-model.md), w = its length. RGBA8_SNORM
    /// (`packed`): xyz = v = (g / |g|) sqrt(min(|g| / kPackedScale, 1)), w = |v|; a shader
    /// decodes g = v |v| kPackedScale.
    std::shared_ptr<Texture3D> texture;
    bool packed = false;
    static constexpr float kPackedScale = 2.0f;
    glm::ivec3 dims{0};
    std::string method;  // the filter that computed it ("central", "sobel", ...)
};

template <> struct PortTraits<GradientVolume> {
    static constexpr const char* name = "GradientVolume";
    static constexpr const char* color = "#5cb85c";
};

}  // namespace lucent
