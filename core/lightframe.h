#pragma once
// The light's view of a volume, shared by every shadow technique (docs/shadows.md): the
// ShadowMapper and DeepShadowMapper render along its rays, the Raycaster projects samples
// into it, and the CPU tests check both against this double-precision definition. The GLSL
// twin is shaders/lib/lightspace.glsl; keep the two in step.
#include <glm/glm.hpp>

#include "core/light.h"

namespace lucent {

/// Maps world points to light-map coordinates (u, v) in [0,1]^2 and a depth, and map
/// coordinates back to rays. Depth is the distance travelled along the light's ray: from the
/// light plane (orthographic) or from the light's position (perspective, omnidirectional), in
/// world units; the ray of (u, v) reaches depth s at origin + s * direction, |direction| = 1.
struct LightFrame {
    enum class Projection {
        /// Directional light: parallel rays along `forward` from a plane of half-width
        /// `extent` centred at `origin`, outside the volume's bounding sphere.
        Orthographic = 0,
        /// Point light outside the bounding sphere (distance > 1.05 r): a frustum from
        /// `origin` along `forward` whose half-angle has tangent `extent` (covers the sphere).
        Perspective = 1,
        /// Point light inside or near the bounding sphere: every direction from `origin`,
        /// octahedral map of the unit sphere in the (right, up, forward) frame.
        Omnidirectional = 2,
    };
    Projection projection = Projection::Orthographic;
    glm::dvec3 origin{0.0};
    glm::dvec3 forward{0.0, 0.0, -1.0};
    glm::dvec3 right{1.0, 0.0, 0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    double extent = 1.0;

    /// (u, v, depth) of world point x. Returns false when x is outside the map (behind a
    /// perspective light, or outside the plane of an orthographic one); x inside the volume's
    /// bounding sphere is always inside.
    bool project(const glm::dvec3& x, glm::dvec3& uvDepth) const;
    /// The ray of map coordinate uv: origin o and unit direction d.
    void ray(const glm::dvec2& uv, glm::dvec3& o, glm::dvec3& d) const;
    /// Orthographic frames only: the affine map of world points to (u, v, depth), the
    /// projection of `project` as one matrix (its last row is (0, 0, 0, 1)). Along a ray the
    /// coordinates then step by a constant, which the Raycaster uses (LIGHT_AFFINE).
    glm::dmat4 orthographicProjection() const;
};

/// The frame of `light` around the box textureToWorld([0,1]^3): centre c = T(0.5, 0.5, 0.5),
/// radius r = the largest distance from c to a corner. Directional: forward = -normalize(
/// position) ((0, 0, -1) when it is zero), origin = c - 1.01 r forward, extent = 1.01 r.
/// Point: forward = normalize(c - p); perspective with extent = 1.01 tan(asin(r / |c - p|))
/// when |c - p| > 1.05 r, omnidirectional otherwise. right and up complete an orthonormal
/// frame (right = normalize(forward x a), a = +y unless forward is within 8 degrees of it,
/// then +x; up = right x forward).
LightFrame makeLightFrame(const Light& light, const glm::dmat4& textureToWorld);

/// Octahedral map of unit vectors (local frame) to [0,1]^2 and back. The lower hemisphere
/// folds onto the corners; the map is continuous and covers the sphere once.
glm::dvec2 octahedralEncode(const glm::dvec3& n);
glm::dvec3 octahedralDecode(const glm::dvec2& uv);

}  // namespace lucent
