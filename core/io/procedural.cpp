// Procedural test volumes: analytic fields on [0,1]^3 sampled at voxel centres.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "core/io/volumeio.h"

namespace lucent {

namespace {

constexpr double kPi = std::numbers::pi;

// Quintic smootherstep (Perlin 2002): C2, 0 for t <= 0, 1 for t >= 1, 0.5 at t = 0.5.
double smoother(double t) {
    t = std::clamp(t, 0.0, 1.0);
    return t * t * t * (t * (6.0 * t - 15.0) + 10.0);
}
double smootherDeriv(double t) {
    if (t <= 0.0 || t >= 1.0) return 0.0;
    return 30.0 * t * t * (t - 1.0) * (t - 1.0);
}

// Sphere: 1 - smoother((r - 0.1) / 0.4), r = |p - 0.5|: 1 inside r 0.1, 0 beyond 0.5,
// iso value 0.5 at r = 0.3; flat at the centre, so C2 everywhere.
constexpr double kSphereInner = 0.1, kSphereWidth = 0.4;
// Torus around the z axis through the centre: d = distance to the core circle of radius
// 0.3; 1 - smoother((d - 0.04) / 0.16) puts the 0.5 iso surface at the minor radius 0.12.
constexpr double kTorusMajor = 0.3, kTorusInner = 0.04, kTorusWidth = 0.16;
// Marschner & Lobb, "An Evaluation of Reconstruction Filters for Volume Rendering" (1994).
constexpr double kMLAlpha = 0.25, kMLFreq = 6.0;

double sphereValue(const glm::dvec3& p) {
    double r = glm::length(p - 0.5);
    return 1.0 - smoother((r - kSphereInner) / kSphereWidth);
}
glm::dvec3 sphereGradient(const glm::dvec3& p) {
    glm::dvec3 q = p - 0.5;
    double r = glm::length(q);
    double dv = -smootherDeriv((r - kSphereInner) / kSphereWidth) / kSphereWidth;
    return dv == 0.0 ? glm::dvec3(0.0) : dv * q / r;
}

double torusDistance(const glm::dvec3& q, double& rho) {
    rho = std::sqrt(q.x * q.x + q.y * q.y);
    double a = rho - kTorusMajor;
    return std::sqrt(a * a + q.z * q.z);
}
double torusValue(const glm::dvec3& p) {
    double rho;
    double d = torusDistance(p - 0.5, rho);
    return 1.0 - smoother((d - kTorusInner) / kTorusWidth);
}
glm::dvec3 torusGradient(const glm::dvec3& p) {
    glm::dvec3 q = p - 0.5;
    double rho;
    double d = torusDistance(q, rho);
    double dv = -smootherDeriv((d - kTorusInner) / kTorusWidth) / kTorusWidth;
    // dv is 0 near the core circle (d < 0.04) and the axis (d >= 0.3), where d or rho vanish.
    if (dv == 0.0) return glm::dvec3(0.0);
    double radial = (rho - kTorusMajor) / (d * rho);
    return dv * glm::dvec3(radial * q.x, radial * q.y, q.z / d);
}

// rho(x,y,z) = (1 - sin(pi z / 2) + alpha (1 + rho_r(sqrt(x^2 + y^2)))) / (2 (1 + alpha)),
// rho_r(r) = cos(2 pi f_M cos(pi r / 2)), with x = 2p - 1.
double mlValue(const glm::dvec3& p) {
    glm::dvec3 x = 2.0 * p - 1.0;
    double r = std::sqrt(x.x * x.x + x.y * x.y);
    double rr = std::cos(2.0 * kPi * kMLFreq * std::cos(kPi * r / 2.0));
    return (1.0 - std::sin(kPi * x.z / 2.0) + kMLAlpha * (1.0 + rr)) / (2.0 * (1.0 + kMLAlpha));
}
glm::dvec3 mlGradient(const glm::dvec3& p) {
    glm::dvec3 x = 2.0 * p - 1.0;
    double r = std::sqrt(x.x * x.x + x.y * x.y);
    // d rho_r / dr = pi^2 f_M sin(2 pi f_M cos(pi r/2)) sin(pi r/2); dividing by r gives
    // the factor of (x, y); sin(pi r/2)/r -> pi/2 as r -> 0.
    double sincTerm = r > 1e-8 ? std::sin(kPi * r / 2.0) / r : kPi / 2.0;
    double drr = kPi * kPi * kMLFreq * std::sin(2.0 * kPi * kMLFreq * std::cos(kPi * r / 2.0)) * sincTerm;
    double norm = 1.0 / (2.0 * (1.0 + kMLAlpha));
    glm::dvec3 g(norm * kMLAlpha * drr * x.x, norm * kMLAlpha * drr * x.y,
                 -norm * (kPi / 2.0) * std::cos(kPi * x.z / 2.0));
    return 2.0 * g;  // chain rule: dx/dp = 2
}

// Hollow cube: 1 where the Chebyshev distance to the centre is in [0.2, 0.35].
double cubeInCubeValue(const glm::dvec3& p) {
    glm::dvec3 q = glm::abs(p - 0.5);
    double m = std::max({q.x, q.y, q.z});
    return (m <= 0.35 && m >= 0.2) ? 1.0 : 0.0;
}

// Cornell-like box, open at z = 1: left wall (x < 0.05) 0.25, right wall (x > 0.95) 0.5,
// floor, ceiling and back wall 0.75, and a sphere (1.0) standing on the floor.
constexpr double kWall = 0.05;
const glm::dvec3 kCornellSphereCentre(0.6, 0.25, 0.45);
constexpr double kCornellSphereRadius = 0.2;
double cornellValue(const glm::dvec3& p) {
    if (glm::length(p - kCornellSphereCentre) <= kCornellSphereRadius) return 1.0;
    if (p.x < kWall) return 0.25;
    if (p.x > 1.0 - kWall) return 0.5;
    if (p.y < kWall || p.y > 1.0 - kWall || p.z < kWall) return 0.75;
    return 0.0;
}

// The Cornell box for refraction: air 0.6 between walls below it (left 0.1, right 0.25,
// floor, ceiling and back 0.4) and a glass sphere above it (1.0), so that the ramp around
// the sphere runs from air to glass only, and no wall value lies on it: an iso surface
// between 0.6 and 1 (the ray tracer's hit) is the sphere and nothing else. The sphere's
// edge is a smooth ramp over kGlassEdge (0.8 at the radius), so that its normals are those
// of a sphere, not of voxel steps; the walls stay binary.
constexpr double kGlassEdge = 0.05;
double glassCornellValue(const glm::dvec3& p) {
    double r = glm::length(p - kCornellSphereCentre);
    double glass = smoother((kCornellSphereRadius - r) / kGlassEdge + 0.5);
    double base;
    if (p.x < kWall) base = 0.1;
    else if (p.x > 1.0 - kWall) base = 0.25;
    else if (p.y < kWall || p.y > 1.0 - kWall || p.z < kWall) base = 0.4;
    else return 0.6 + 0.4 * glass;
    return r <= kCornellSphereRadius ? 1.0 : base;
}

struct Shape {
    const char* name;
    double (*value)(const glm::dvec3&);
    glm::dvec3 (*gradient)(const glm::dvec3&);  // null: piecewise constant, gradient 0
};

const Shape kShapes[] = {
    {"sphere", sphereValue, sphereGradient},
    {"torus", torusValue, torusGradient},
    {"marschner-lobb", mlValue, mlGradient},
    {"cube-in-cube", cubeInCubeValue, nullptr},
    {"cornell", cornellValue, nullptr},
    {"glass-cornell", glassCornellValue, nullptr},
};

const Shape& findShape(const std::string& name) {
    for (const auto& s : kShapes)
        if (name == s.name) return s;
    std::string list;
    for (const auto& s : kShapes) list += (list.empty() ? "" : ", ") + std::string(s.name);
    throw std::invalid_argument("unknown procedural shape '" + name + "' (allowed: " + list + ")");
}

template <class T>
void fill(T* dst, glm::ivec3 dims, const Shape& shape, double scale, int z0, int z1) {
    for (int k = z0; k < z1; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) / glm::dvec3(dims);
                double v = shape.value(p);
                std::size_t idx = std::size_t(i) + std::size_t(dims.x) * (std::size_t(j) + std::size_t(dims.y) * k);
                if constexpr (std::is_floating_point_v<T>) dst[idx] = static_cast<T>(v);
                else dst[idx] = static_cast<T>(std::lround(v * scale));
            }
}

}  // namespace

std::vector<std::string> proceduralShapes() {
    std::vector<std::string> out;
    for (const auto& s : kShapes) out.emplace_back(s.name);
    return out;
}

double proceduralValue(const std::string& shape, const glm::dvec3& p) { return findShape(shape).value(p); }

glm::dvec3 proceduralGradient(const std::string& shape, const glm::dvec3& p) {
    const Shape& s = findShape(shape);
    return s.gradient ? s.gradient(p) : glm::dvec3(0.0);
}

std::shared_ptr<Volume> generateVolume(const std::string& shape, glm::ivec3 dims, VoxelType type) {
    const Shape& s = findShape(shape);
    for (int a = 0; a < 3; ++a)
        if (dims[a] < 1 || dims[a] > 4096)
            throw std::invalid_argument("procedural " + shape + ": dimensions must be 1..4096 each, got " +
                                        std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" +
                                        std::to_string(dims.z));
    // Spacing 1: the volume spans dims voxels in world units.
    auto vol = std::make_shared<Volume>(dims, type);
    vol->setProceduralShape(shape);
    vol->setSource("procedural " + shape + " " + std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" +
                   std::to_string(dims.z));

    // Stored as round(v * max) for integer types (int16 uses 0..32767), v for float32.
    auto run = [&](int z0, int z1) {
        switch (type) {
            case VoxelType::UInt8: fill(vol->as<std::uint8_t>(), dims, s, 255.0, z0, z1); break;
            case VoxelType::UInt16: fill(vol->as<std::uint16_t>(), dims, s, 65535.0, z0, z1); break;
            case VoxelType::Int16: fill(vol->as<std::int16_t>(), dims, s, 32767.0, z0, z1); break;
            case VoxelType::Float32: fill(vol->as<float>(), dims, s, 1.0, z0, z1); break;
        }
    };
    int threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 16u));
    threads = std::min(threads, dims.z);
    // Below about a million voxels threads cost more than they save.
    if (threads <= 1 || vol->voxelCount() < (std::size_t(1) << 20)) {
        run(0, dims.z);
        return vol;
    }
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(run, dims.z * t / threads, dims.z * (t + 1) / threads);
    for (auto& th : pool) th.join();
    return vol;
}

}  // namespace lucent
