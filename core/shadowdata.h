#pragma once
// Port data of the shadow techniques (docs/shadows.md). Each is made by one processor and read
// by the Raycaster (shadows = shadowMap | deepShadowMap | shadowVolume).
#include <cstdint>
#include <memory>

#include <glm/glm.hpp>

#include "core/gl/gltexture.h"
#include "core/light.h"
#include "core/lightframe.h"
#include "core/port.h"

namespace lucent {

/// ShadowMapper: per texel of the light's map, the depth (LightFrame units) of the first
/// point along the texel's ray whose opacity reaches `threshold`, or kNoOccluder.
struct ShadowMap {
    static constexpr float kNoOccluder = 1e30f;
    std::shared_ptr<Texture2D> depth;  // R32F, nearest
    LightFrame frame;
    Light light;                        // the light it was made for
    glm::ivec2 size{0};
    float threshold = 0.5f;
    /// Percentage-closer filter: the Raycaster averages the depth tests of the
    /// (2 * filterRadius + 1)^2 texels around the sample's texel.
    int filterRadius = 0;
};

/// DeepShadowMapper: per texel a piecewise-linear transmittance T(depth) along the texel's
/// ray, as up to `layers` control points (depth, T) in an RG32F 3D texture of size
/// (layers, size.x, size.y): texel (k, x, y) = point k of map texel (x, y), so one texel's
/// points lie together in memory. Depths increase; T is 1 before the first point and the
/// last point's value after it. Unused layers hold (kUnused, T of the last point).
struct DeepShadowMap {
    static constexpr float kUnused = 3.0e38f;
    std::shared_ptr<Texture3D> points;  // RG32F, layers x size.x x size.y, nearest
    LightFrame frame;
    Light light;
    glm::ivec2 size{0};
    int layers = 0;
    float errorBound = 0.0f;
    /// The Raycaster's lookup: bilinear between the four texels around a sample (smooth
    /// shadow edges, four searches) or the nearest texel (one search).
    bool bilinear = true;
    /// Texels whose transmittance needed more control points than `layers` (their last
    /// segment runs straight to the end of the ray and may exceed the bound).
    std::int64_t overflowTexels = 0;
};

/// ShadowVolume: transmittance from each cell centre to the light, on a cell-centred grid
/// over the volume's texture space, read with one trilinear lookup.
struct ShadowVolume {
    std::shared_ptr<Texture3D> transmittance;  // R16F or R32F
    glm::ivec3 dims{0};
    Light light;
};

template <> struct PortTraits<ShadowMap> {
    static constexpr const char* name = "ShadowMap";
    static constexpr const char* color = "#555555";
};
template <> struct PortTraits<DeepShadowMap> {
    static constexpr const char* name = "DeepShadowMap";
    static constexpr const char* color = "#333366";
};
template <> struct PortTraits<ShadowVolume> {
    static constexpr const char* name = "ShadowVolume";
    static constexpr const char* color = "#666633";
};

}  // namespace lucent
