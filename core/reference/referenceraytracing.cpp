#include "core/reference/referenceraytracing.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/strutil.h"

namespace lucent {

void validateReferenceRayTracing(const ReferenceRayTracing& rt) {
    if (rt.depth < 0 || rt.depth > 3)
        throw ValueError("reference: ray-tracing depth must be 0..3, got " + std::to_string(rt.depth));
    auto unit = [](double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; };
    if (!unit(rt.reflectivity) || !unit(rt.transmissivity) ||
        rt.reflectivity + rt.transmissivity > 1.0 + 1e-6)
        throw ValueError("reference: reflectivity and transmissivity must be in [0,1] with a sum "
                         "<= 1, got " + formatDouble(rt.reflectivity) + " and " +
                         formatDouble(rt.transmissivity));
    if (!std::isfinite(rt.indexOutside) || !(rt.indexOutside > 0.0) ||
        !std::isfinite(rt.indexInside) || !(rt.indexInside > 0.0))
        throw ValueError("reference: refraction indices must be positive and finite");
    for (const glm::dvec3& r : rt.indexRegions)
        if (!std::isfinite(r.z) || !(r.z > 0.0) || !std::isfinite(r.x) || !std::isfinite(r.y))
            throw ValueError("reference: index regions need finite bounds and positive indices");
    if (!std::isfinite(rt.hitValue)) throw ValueError("reference: the hit value must be finite");
    for (int k = 0; k < 4; ++k)
        if (!std::isfinite(rt.sky[k])) throw ValueError("reference: the sky color must be finite");
}

double referenceRefractionIndex(const ReferenceRayTracing& rt, double s, bool across) {
    for (const glm::dvec3& r : rt.indexRegions)
        if ((s >= r.x || r.x <= 0.0) && (s < r.y || r.y >= 1.0)) return r.z;
    return across ? rt.indexInside : rt.indexOutside;
}

ReferenceBounce referenceBounce(const glm::dvec3& d, const glm::dvec3& g, double eta) {
    ReferenceBounce b;
    double gl = glm::length(g), dl = glm::length(d);
    if (!(gl >= 1e-300) || !(dl >= 1e-300) || !std::isfinite(gl) || !std::isfinite(dl)) return b;
    glm::dvec3 D = d / dl;
    glm::dvec3 N = g / gl;
    if (glm::dot(N, D) > 0.0) N = -N;
    double cosi = std::clamp(-glm::dot(D, N), 0.0, 1.0);
    b.surface = true;
    b.reflected = D + 2.0 * cosi * N;
    double k = 1.0 - eta * eta * (1.0 - cosi * cosi);
    if (k < 0.0) {
        b.total = true;
        b.refracted = b.reflected;
    } else {
        b.refracted = eta * D + (eta * cosi - std::sqrt(k)) * N;
    }
    return b;
}

glm::dvec4 referenceEnvironment(const ReferenceRayTracing& rt, const glm::dvec4& background,
                                const glm::dvec3& d) {
    if (!rt.environmentGradient) return background;
    double len = glm::length(d);
    double up = len > 0.0 ? 0.5 + 0.5 * d.y / len : 0.5;
    up = std::clamp(up, 0.0, 1.0);
    return background + (rt.sky - background) * up;
}

}  // namespace lucent
