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
    /// RGBA16F or RGBA32F, one texel per voxel: xyz = gradient of the transfer-function
    /// coordinate in voxel units (docs/shading-model.md), w = its length.
    std::shared_ptr<Texture3D> texture;
    glm::ivec3 dims{0};
    std::string method;  // the filter that computed it ("central", "sobel", ...)
};

template <> struct PortTraits<GradientVolume> {
    static constexpr const char* name = "GradientVolume";
    static constexpr const char* color = "#5cb85c";
};

}  // namespace lucent
