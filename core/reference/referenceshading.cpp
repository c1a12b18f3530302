#include "core/reference/referenceshading.h"

#include <algorithm>
#include <cmath>

namespace lucent {

bool referenceNormal(const glm::dmat3& normalMatrix, const glm::dvec3& dims,
                     const glm::dvec3& gradientVoxels, const glm::dvec3& viewVector,
                     glm::dvec3& normal) {
    if (!(glm::length(gradientVoxels) >= kReferenceZeroGradient)) return false;
    glm::dvec3 gw = normalMatrix * (gradientVoxels * dims);
    double len = glm::length(gw);
    if (!(len >= kReferenceTinyLength) || !std::isfinite(len)) return false;
    glm::dvec3 n = -gw / len;
    if (glm::dot(n, viewVector) < 0.0) n = -n;
    normal = n;
    return true;
}

double referenceAttenuation(const Light& light, const glm::dvec3& x) {
    if (light.type == Light::Type::Directional) return 1.0;
    glm::dvec3 k(light.attenuation);
    double d = glm::length(glm::dvec3(light.position) - x);
    double denom = k.x + k.y * d + k.z * d * d;
    return 1.0 / std::max(denom, kReferenceMinAttenuationDenominator);
}

glm::dvec3 referenceBlinnPhong(const ReferencePhong& m, const glm::dvec3& color,
                               const glm::dvec3* normal, const glm::dvec3& x,
                               const glm::dvec3& viewVector, double visibility) {
    const Light& light = m.light;
    glm::dvec3 out(0.0);
    if (m.ambient) out += m.ka * color * glm::dvec3(light.ambient);
    if (!normal || !(m.diffuse || m.specular)) return out;
    const glm::dvec3& n = *normal;

    glm::dvec3 l;
    if (light.type == Light::Type::Directional) {
        glm::dvec3 d(light.position);
        double len = glm::length(d);
        l = len >= kReferenceTinyLength ? d / len : n;
    } else {
        glm::dvec3 d = glm::dvec3(light.position) - x;
        double len = glm::length(d);
        l = len >= kReferenceTinyLength ? d / len : n;
    }
    double att = referenceAttenuation(light, x);
    glm::dvec3 lit(0.0);
    if (m.diffuse) lit += m.kd * color * glm::dvec3(light.diffuse) * std::max(glm::dot(n, l), 0.0);
    if (m.specular) {
        glm::dvec3 vl = viewVector + l;
        double len = glm::length(vl);
        glm::dvec3 h = len < 1e-6 ? n : vl / len;
        // std::pow(0, 0) = 1, matching x^0 = 1; shininess >= 0 keeps 0^e finite.
        double spec = std::pow(std::max(glm::dot(n, h), 0.0), m.shininess);
        lit += m.ks * glm::dvec3(light.specular) * spec;
    }
    return out + (att * visibility) * lit;
}

}  // namespace lucent
