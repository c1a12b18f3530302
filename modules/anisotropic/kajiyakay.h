#pragma once
// CPU reference of the AnisotropicRaycaster's shading (docs/anisotropic.md), in double
// precision. Header-only: the plugin, its tests and anyone comparing against it need nothing
// but lucent_core (for the Blinn-Phong reference that blend = 0 reduces to).
//
// Kajiya-Kay strand lighting (J. T. Kajiya, T. L. Kay, "Rendering fur with three dimensional
// textures", SIGGRAPH 1989, section 4.3). A strand of tangent T reflects light into a cone
// around T; with L towards the light and V towards the eye (unit vectors):
//   diffuse  = kd c I_d sin(T, L)                       = kd c I_d sqrt(1 - (T.L)^2)
//   specular = ks I_s cos(angle between V and the cone)^p
//            = ks I_s max(sqrt(1 - (T.L)^2) sqrt(1 - (T.V)^2) - (T.L)(T.V), 0)^p,   x^0 = 1
// (the cone's half-angle is pi - angle(T, L), so cos(pi - theta_L - theta_V)
//  = sin(theta_L) sin(theta_V) - cos(theta_L) cos(theta_V)).
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "core/light.h"
#include "core/reference/referenceshading.h"

namespace lucent::anisotropic {

/// Where the strand tangent T comes from (the fiberSource property).
enum class FiberSource {
    /// T = normalize(A - (A.N) N): the fixed world direction A projected onto the tangent
    /// plane of the iso-surface.
    Axis,
    /// T = normalize(N x A): the tangent that runs around A (rings about the axis A, e.g.
    /// along the ring of a torus whose symmetry axis is A).
    GradientTangent,
};

/// Material of the strand model: the ka, kd, ks and shininess properties.
struct KajiyaKayMaterial {
    double ka = 1.0;
    double kd = 1.0;
    double ks = 1.0;
    double shininess = 20.0;
};

/// Projections shorter than this have no direction; the fallback tangent is used instead.
inline constexpr double kFiberDegenerate = 1e-6;

/// A unit tangent perpendicular to the unit normal n: n x e, e the coordinate axis least
/// aligned with n (the first of x, y, z on ties), so |n x e| >= sqrt(2/3).
inline glm::dvec3 anyTangent(const glm::dvec3& n) {
    glm::dvec3 a = glm::abs(n);
    glm::dvec3 e = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                   : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                            : glm::dvec3(0, 0, 1);
    return glm::normalize(glm::cross(n, e));
}

/// The strand tangent T for the unit normal n (see FiberSource). When the construction
/// degenerates (A parallel to n, or A = 0) T = anyTangent(n).
inline glm::dvec3 fiberTangent(FiberSource source, const glm::dvec3& axis, const glm::dvec3& n) {
    glm::dvec3 t = source == FiberSource::Axis ? axis - glm::dot(axis, n) * n : glm::cross(n, axis);
    double len = glm::length(t);
    return len >= kFiberDegenerate ? t / len : anyTangent(n);
}

/// The two Kajiya-Kay factors for unit T, L, V: diffuse sin(T, L) and specular
/// max(sin(T,L) sin(T,V) - (T.L)(T.V), 0)^shininess with x^0 = 1. Every square root is of a
/// clamped non-negative number.
struct KajiyaKayFactors {
    double diffuse;
    double specular;
};
inline KajiyaKayFactors kajiyaKayFactors(const glm::dvec3& t, const glm::dvec3& l,
                                         const glm::dvec3& v, double shininess) {
    double tl = std::clamp(glm::dot(t, l), -1.0, 1.0);
    double tv = std::clamp(glm::dot(t, v), -1.0, 1.0);
    double sinTL = std::sqrt(std::max(1.0 - tl * tl, 0.0));
    double sinTV = std::sqrt(std::max(1.0 - tv * tv, 0.0));
    double cone = std::max(sinTL * sinTV - tl * tv, 0.0);
    return {sinTL, shininess == 0.0 ? 1.0 : std::pow(cone, shininess)};
}

/// Kajiya-Kay color for given unit T, L, V and attenuation att:
///   ka c I_a + att (kd c I_d sin(T, L) + ks I_s max(sin(T,L) sin(T,V) - (T.L)(T.V), 0)^p).
inline glm::dvec3 kajiyaKay(const KajiyaKayMaterial& m, const Light& light,
                            const glm::dvec3& color, const glm::dvec3& t, const glm::dvec3& l,
                            const glm::dvec3& v, double att = 1.0) {
    KajiyaKayFactors f = kajiyaKayFactors(t, l, v, m.shininess);
    return m.ka * color * glm::dvec3(light.ambient) +
           att * (m.kd * color * glm::dvec3(light.diffuse) * f.diffuse +
                  m.ks * glm::dvec3(light.specular) * f.specular);
}

/// Everything the AnisotropicRaycaster does to one sample of TF color c at world position x:
///   c_shaded = (1 - blend) BlinnPhong + blend KajiyaKay,
/// both with L = normalize(p_L - x) (point) or normalize(d_L) (directional), the
/// attenuation of docs/shading-model.md, and T = fiberTangent(source, axis, N). `normal`
/// null (zero gradient): ka c I_a only. V must be a unit vector towards the eye and N a unit
/// normal already turned towards it (referenceNormal does both).
inline glm::dvec3 anisotropicShade(const KajiyaKayMaterial& m, const Light& light,
                                   const glm::dvec3& color, const glm::dvec3* normal,
                                   const glm::dvec3& x, const glm::dvec3& v, FiberSource source,
                                   const glm::dvec3& axis, double blend) {
    ReferencePhong phong;
    phong.ka = m.ka;
    phong.kd = m.kd;
    phong.ks = m.ks;
    phong.shininess = m.shininess;
    phong.light = light;
    glm::dvec3 bp = referenceBlinnPhong(phong, color, normal, x, v);
    if (!normal) return bp;  // ambient only, the same term in both models
    const glm::dvec3& n = *normal;
    glm::dvec3 d = light.type == Light::Type::Directional ? glm::dvec3(light.position)
                                                          : glm::dvec3(light.position) - x;
    double len = glm::length(d);
    glm::dvec3 l = len >= kReferenceTinyLength ? d / len : n;  // a light at the sample: along N
    glm::dvec3 kk = kajiyaKay(m, light, color, fiberTangent(source, axis, n), l, v,
                              referenceAttenuation(light, x));
    return (1.0 - blend) * bp + blend * kk;
}

}  // namespace lucent::anisotropic
