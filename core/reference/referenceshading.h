#pragma once
// Blinn-Phong local illumination of the CPU reference (docs/shading-model.md, "Shading").
#include <glm/glm.hpp>

#include "core/light.h"

namespace lucent {

/// Material and light of the Blinn-Phong model; each term can be switched off.
struct ReferencePhong {
    bool ambient = true;
    bool diffuse = true;
    bool specular = true;
    double ka = 1.0;
    double kd = 1.0;
    double ks = 1.0;
    double shininess = 20.0;
    Light light{};
};

/// Gradients shorter than this (voxel units) have no direction: ambient only.
inline constexpr double kReferenceZeroGradient = 1e-6;
/// Vectors shorter than this are not normalized (the documented fallbacks apply instead).
inline constexpr double kReferenceTinyLength = 1e-12;
/// Smallest attenuation denominator: 1 / (k_c + k_l d + k_q d^2) is at most 1e12. The light
/// property refuses all-zero coefficients; this only keeps hand-built lights finite.
inline constexpr double kReferenceMinAttenuationDenominator = 1e-12;

/// The world-space normal of a gradient: g_world = M^-T (g ⊙ dims), N = -g_world / |g_world|,
/// turned towards the viewer (N = -N when N . V < 0). Returns false (N untouched) when
/// |g| < kReferenceZeroGradient (g in voxel units) or g_world cannot be normalized.
bool referenceNormal(const glm::dmat3& normalMatrix, const glm::dvec3& dims,
                     const glm::dvec3& gradientVoxels, const glm::dvec3& viewVector,
                     glm::dvec3& normal);

/// Point-light attenuation att = 1 / (k_c + k_l d + k_q d^2), d = |p_L - x|; 1 for
/// directional lights. The denominator is clamped to kReferenceMinAttenuationDenominator.
double referenceAttenuation(const Light& light, const glm::dvec3& x);

/// c_shaded = ka c I_a + att (kd c I_d max(N.L, 0) + ks I_s max(N.H, 0)^shininess)
/// with L = normalize(p_L - x) (point) or normalize(d_L) (directional), H = normalize(V + L)
/// or N when |V + L| < 1e-6, x^0 = 1 (also 0^0). `normal` null: zero gradient, ambient term
/// only. A point light at the sample itself (|p_L - x| < 1e-12) shines along N. V must be a
/// unit vector towards the eye. `visibility` (the light's visibility at the sample from
/// referenceshadows.h, 1 without shadows) scales the diffuse and specular terms.
glm::dvec3 referenceBlinnPhong(const ReferencePhong& m, const glm::dvec3& color,
                               const glm::dvec3* normal, const glm::dvec3& x,
                               const glm::dvec3& viewVector, double visibility = 1.0);

}  // namespace lucent
