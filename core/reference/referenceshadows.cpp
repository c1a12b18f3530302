#include "core/reference/referenceshadows.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/reference/referencefield.h"

namespace lucent {

namespace {
constexpr std::int64_t kMaxShadowSamples = std::int64_t(1) << 20;
constexpr double kMinLogTransmittance = -40.0;

double axisExit(double o, double d) {
    if (d > 0.0) return (1.0 - o) / d;
    if (d < 0.0) return -o / d;
    return 1e300;
}
}  // namespace

ReferenceShadowLight referenceShadowLight(const Light& light, const glm::dmat4& textureToWorld) {
    glm::dmat4 inv = glm::inverse(textureToWorld);
    ReferenceShadowLight l;
    l.point = light.type == Light::Type::Point;
    l.vector = glm::dvec3(inv * glm::dvec4(glm::dvec3(light.position), l.point ? 1.0 : 0.0));
    return l;
}

bool referenceShadowRay(const ReferenceShadowLight& light, const glm::dvec3& dims, double bias,
                        const glm::dvec3& t, glm::dvec3& start, glm::dvec3& u,
                        double& lengthVoxels) {
    glm::dvec3 v = light.point ? light.vector - t : light.vector;
    double vLen = glm::length(v * dims);
    if (!(vLen > 1e-12)) return false;
    u = v / vLen;
    double toLight = light.point ? vLen : 1e300;
    if (bias >= toLight) return false;
    start = t + u * bias;
    for (int i = 0; i < 3; ++i)
        if (start[i] < 0.0 || start[i] > 1.0) return false;
    double exitAt = std::min({axisExit(start.x, u.x), axisExit(start.y, u.y), axisExit(start.z, u.z)});
    lengthVoxels = std::min(exitAt, toLight - bias);
    return lengthVoxels > 0.0;
}

double referenceVisibility(const ReferenceField& field, const TransferFunction& tf,
                           const ReferenceShadowLight& light, const ReferenceShadows& s,
                           const glm::dvec3& t) {
    if (s.mode == ReferenceShadowMode::None) return 1.0;
    glm::dvec3 o, u;
    double len = 0.0;
    if (!referenceShadowRay(light, field.dims(), s.bias, t, o, u, len)) return 1.0;
    double nd = std::ceil(len * s.rate);
    std::int64_t n = !(nd >= 1.0) ? 1 : nd >= double(kMaxShadowSamples) ? kMaxShadowSamples
                                                                          : std::int64_t(nd);
    double dt = len / double(n);
    double logT = 0.0;
    for (std::int64_t i = 0; i < n; ++i) {
        glm::dvec3 p = o + u * ((double(i) + 0.5) * dt);
        double a = referenceClassify(tf, field.tfCoordinate(p)).a;
        if (s.mode == ReferenceShadowMode::Opaque) {
            if (a >= s.threshold) return 0.0;
            continue;
        }
        if (!(a > 0.0)) continue;
        if (a >= 1.0) return 0.0;
        logT += dt * std::log1p(-a);
        if (logT < kMinLogTransmittance) return 0.0;
    }
    return s.mode == ReferenceShadowMode::Opaque ? 1.0 : std::exp(logT);
}

}  // namespace lucent
