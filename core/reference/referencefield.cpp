#include "core/reference/referencefield.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/io/volumeio.h"
#include "core/transferfunction.h"
#include "core/volume.h"

namespace lucent {

namespace {

// Stored units per unit of the normalized procedural field (generateVolume stores
// round(v * max) for integer types, v for float32), which is also the GL texel scale.
bool isSmoothProceduralShape(const std::string& shape) {
    return shape == "sphere" || shape == "torus" || shape == "marschner-lobb";
}

}  // namespace

ReferenceField::ReferenceField(const Volume& volume)
    : volume_(volume), idims_(volume.dims()), dims_(glm::dvec3(volume.dims())) {
    glm::dvec2 r = volume.dataRange();
    double span = r.y - r.x;
    if (!(span > 0.0)) span = 1.0;
    tfScale_ = 1.0 / span;
    tfOffset_ = -r.x / span;
    typeScale_ = volume.textureValueScale();
    shape_ = volume.proceduralShape();
    analytic_ = isSmoothProceduralShape(shape_);
}

namespace {

// The stored value as the GPU texture holds it (see ReferenceField::voxel).
template <class T> inline double texelValue(T v) { return double(v); }
template <> inline double texelValue<std::int16_t>(std::int16_t v) {
    return std::max<double>(v, -32767.0);
}
template <> inline double texelValue<float>(float v) { return std::isfinite(v) ? double(v) : 0.0; }

template <class T>
double fetch(const T* data, glm::ivec3 dims, int i, int j, int k) {
    i = std::clamp(i, 0, dims.x - 1);
    j = std::clamp(j, 0, dims.y - 1);
    k = std::clamp(k, 0, dims.z - 1);
    std::size_t idx = std::size_t(i) + std::size_t(dims.x) * (std::size_t(j) + std::size_t(dims.y) * std::size_t(k));
    return texelValue(data[idx]);
}

template <class T>
double trilinear(const T* data, glm::ivec3 dims, const glm::dvec3& ddims, const glm::dvec3& t) {
    glm::dvec3 u = t * ddims - 0.5;
    glm::dvec3 f = glm::floor(u);
    glm::dvec3 w = u - f;
    // Far outside the box int(floor(u)) could overflow; clamping first keeps the edge voxels.
    glm::dvec3 lo = glm::clamp(f, glm::dvec3(-1.0), ddims);
    int i0 = int(lo.x), j0 = int(lo.y), k0 = int(lo.z);
    double c000 = fetch(data, dims, i0, j0, k0), c100 = fetch(data, dims, i0 + 1, j0, k0);
    double c010 = fetch(data, dims, i0, j0 + 1, k0), c110 = fetch(data, dims, i0 + 1, j0 + 1, k0);
    double c001 = fetch(data, dims, i0, j0, k0 + 1), c101 = fetch(data, dims, i0 + 1, j0, k0 + 1);
    double c011 = fetch(data, dims, i0, j0 + 1, k0 + 1), c111 = fetch(data, dims, i0 + 1, j0 + 1, k0 + 1);
    double c00 = c000 + w.x * (c100 - c000), c10 = c010 + w.x * (c110 - c010);
    double c01 = c001 + w.x * (c101 - c001), c11 = c011 + w.x * (c111 - c011);
    double c0 = c00 + w.y * (c10 - c00), c1 = c01 + w.y * (c11 - c01);
    return c0 + w.z * (c1 - c0);
}

}  // namespace

double ReferenceField::voxel(int i, int j, int k) const {
    switch (volume_.type()) {
        case VoxelType::UInt8: return fetch(volume_.as<std::uint8_t>(), idims_, i, j, k);
        case VoxelType::UInt16: return fetch(volume_.as<std::uint16_t>(), idims_, i, j, k);
        case VoxelType::Int16: return fetch(volume_.as<std::int16_t>(), idims_, i, j, k);
        case VoxelType::Float32: return fetch(volume_.as<float>(), idims_, i, j, k);
    }
    return 0.0;
}

double ReferenceField::value(const glm::dvec3& t) const {
    switch (volume_.type()) {
        case VoxelType::UInt8: return trilinear(volume_.as<std::uint8_t>(), idims_, dims_, t);
        case VoxelType::UInt16: return trilinear(volume_.as<std::uint16_t>(), idims_, dims_, t);
        case VoxelType::Int16: return trilinear(volume_.as<std::int16_t>(), idims_, dims_, t);
        case VoxelType::Float32: return trilinear(volume_.as<float>(), idims_, dims_, t);
    }
    return 0.0;
}

glm::dvec3 ReferenceField::analyticDataGradient(const glm::dvec3& t) const {
    glm::dvec3 gp = proceduralGradient(shape_, t);
    // ds/dt = dv_n/dt * typeScale / span; per voxel length divide by dims.
    return gp * (typeScale_ * tfScale_) / dims_;
}

glm::dvec4 referenceClassify(const TransferFunction& tf, double s) {
    return tf.sample(std::clamp(s, 0.0, 1.0));
}

double referenceAlphaSlope(const TransferFunction& tf, double s) {
    const auto& keys = tf.keys();
    if (!(s > 0.0 && s < 1.0)) return 0.0;
    if (s <= keys.front().x || s >= keys.back().x) return 0.0;
    auto it = std::upper_bound(keys.begin(), keys.end(), s,
                               [](double v, const TFKey& k) { return v < k.x; });
    const TFKey& b = *it;
    const TFKey& a = *(it - 1);
    double span = double(b.x) - double(a.x);
    if (!(span > 0.0)) return 0.0;
    return (double(b.rgba.a) - double(a.rgba.a)) / span;
}

double referenceGradientField(const ReferenceField& field, const TransferFunction& tf,
                              ReferenceGradientSource source, const glm::dvec3& t) {
    double s = field.tfCoordinate(t);
    return source == ReferenceGradientSource::Data ? s : referenceClassify(tf, s).a;
}

glm::dvec3 referenceCentralGradient(const ReferenceField& field, const TransferFunction& tf,
                                    ReferenceGradientSource source, const glm::dvec3& t) {
    glm::dvec3 h = 1.0 / field.dims();
    glm::dvec3 g;
    for (int a = 0; a < 3; ++a) {
        glm::dvec3 d(0.0);
        d[a] = h[a];
        g[a] = (referenceGradientField(field, tf, source, t + d) -
                referenceGradientField(field, tf, source, t - d)) * 0.5;
    }
    return g;
}

glm::dvec3 referenceGradient(const ReferenceField& field, const TransferFunction& tf,
                             ReferenceGradientSource source, const glm::dvec3& t,
                             ReferenceGradientMode mode) {
    if (mode == ReferenceGradientMode::Central || !field.hasAnalyticGradient()) return referenceCentralGradient(field, tf, source, t);
    glm::dvec3 g = field.analyticDataGradient(t);
    if (source == ReferenceGradientSource::Alpha)
        g *= referenceAlphaSlope(tf, field.tfCoordinate(t));
    return g;
}

}  // namespace lucent
