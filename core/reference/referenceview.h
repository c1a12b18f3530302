#pragma once
// Camera rays of the CPU reference, in double precision (docs/shading-model.md, "Rays").
#include <glm/glm.hpp>

#include "core/camera.h"

namespace lucent {

class Volume;

/// The matrices of viewFrame (core/scene.h) recomputed in double from the same inputs.
struct ReferenceView {
    glm::dmat4 textureToWorld{1.0};
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};
    /// inverse(P V T): clip coordinates to texture coordinates.
    glm::dmat4 clipToTexture{1.0};
    /// M^-T, M the linear part of textureToWorld: turns gradients with respect to t into
    /// world-space gradients (g_world = M^-T grad_t f).
    glm::dmat3 normalMatrix{1.0};
    glm::dvec2 clip{0.1, 10.0};
    glm::dvec3 eye{0.0};
    /// normalize(center - eye).
    glm::dvec3 viewDirection{0.0, 0.0, -1.0};
    bool orthographic = false;
    glm::ivec2 size{1, 1};
};

/// T = W * translate(-size / 2) * scale(size), size = 2 (dims spacing) / max(dims spacing),
/// W the volume's world transform: volumeTextureToWorld in double.
glm::dmat4 referenceTextureToWorld(const Volume& volume);

/// viewFrame in double: the bounding sphere (c = T (0.5, 0.5, 0.5), r = |T (1,1,1) - c|)
/// gives d = (c - eye) . dir, far = max(d + 1.01 r, 1e-3), near = d - 1.01 r (orthographic)
/// or max(d - 1.01 r, 1e-4 far) (perspective), as Camera::clipPlanesFor; V = lookAt, P =
/// perspective(fovy, W / H, near, far) or ortho(+-h W/H, +-h, near, far), h = orthoHeight / 2.
ReferenceView makeReferenceView(const Camera& camera, const Volume& volume, glm::ivec2 size);

/// One ray segment inside the volume, in texture coordinates.
struct ReferenceRay {
    bool hit = false;
    glm::dvec3 entry{0.0};
    glm::dvec3 exit{0.0};
};

/// Clips the ray q(s) = origin + s dir, s >= 0, to the box [0,1]^3 (slab method):
/// s0 = max(0, max_i min(-o_i / d_i, (1 - o_i) / d_i)), s1 = min_i max(...). An axis with
/// d_i == 0 exactly keeps the ray when 0 <= o_i <= 1 and drops it otherwise, so rays
/// parallel to faces never divide 0 by 0. Returns false when s1 <= s0.
bool clipToUnitBox(const glm::dvec3& origin, const glm::dvec3& dir, double& s0, double& s1);

/// The unclipped ray of pixel (x, y): a = unproject(ndc, -1) and b - a as below; false when
/// they are not finite.
bool referencePixelRay(const ReferenceView& view, int x, int y, glm::dvec3& origin,
                       glm::dvec3& dir);

/// The ray of pixel (x, y), y counted from the bottom row: ndc = ((x + 0.5) / W * 2 - 1,
/// (y + 0.5) / H * 2 - 1); a = unproject(ndc, -1), b = unproject(ndc, +1) through
/// clipToTexture; the segment a + s (b - a), s >= 0 (beyond the near plane) clipped to the
/// box. Entry and exit are clamped to [0,1]^3 against rounding.
ReferenceRay referenceRay(const ReferenceView& view, int x, int y);

}  // namespace lucent
