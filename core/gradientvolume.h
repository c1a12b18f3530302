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
    /// coordinate in voxel units (docs/shading-model.md), w = the volume texture's own value
    /// at the voxel, so that one trilinear fetch gives a sample's value and its gradient
    /// (`carriesValue`). RGBA8_SNORM (`packed`): xyz = v = (g / |g|) sqrt(min(|g| /
    /// kPackedScale, 1)), w = |v|; a shader decodes g = v |v| kPackedScale. RGBA8
    /// (`packed` and `offsetBinary`): xyz = (128 + 127 v) / 255, so that 128 is exactly 0
    /// (a zero gradient stays zero through interpolation), w = the volume's value (exact for
    /// an 8-bit volume, where `carriesValue`): value and gradient in one 4-byte fetch.
    std::shared_ptr<Texture3D> texture;
    bool packed = false;
    bool offsetBinary = false;
    /// w holds the volume's value exactly enough to classify with: float32 texels, or
    /// float16 texels of an 8-bit volume (within 2^-11, an eighth of an 8-bit step), or
    /// offset-binary 8-bit texels of an 8-bit volume (exactly).
    bool carriesValue = false;
    /// The most w differs from the volume texture's value where carriesValue: 0 for float32
    /// and unorm8, 2^-11 for float16 (one unit in the last place of [0.5, 1)). Empty-space skipping
    /// widens its margin by it, so a brick's range holds every value a sample reads.
    float valueError = 0.0f;
    static constexpr float kPackedScale = 2.0f;
    glm::ivec3 dims{0};
    std::string method;  // the filter that computed it ("central", "sobel", ...)
};

template <> struct PortTraits<GradientVolume> {
    static constexpr const char* name = "GradientVolume";
    static constexpr const char* color = "#5cb85c";
};

}  // namespace lucent
