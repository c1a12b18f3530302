#pragma once
// Mirror reflection and refraction of the CPU reference, in double precision
// (docs/raytracing.md): the optics at a hit; the recursion lives in referencerenderer.cpp.
#include <vector>

#include <glm/glm.hpp>

namespace lucent {

/// The RayTracer's settings. depth 0 renders as the plain Raycaster.
struct ReferenceRayTracing {
    int depth = 0;
    /// true: a hit where s crosses hitValue; false: where the TF alpha crosses it.
    bool iso = false;
    double hitValue = 0.5;
    /// r and t with r + t <= 1 (RayTracingProperties::effective*).
    double reflectivity = 0.5;
    double transmissivity = 0.0;
    double indexOutside = 1.0;
    double indexInside = 1.5;
    /// (lo, hi, n): the index where the TF coordinate lies in [lo, hi) (a region reaching 0
    /// or 1 also holds what lies beyond); the first region that holds it wins; elsewhere
    /// indexOutside / indexInside by the side.
    std::vector<glm::dvec3> indexRegions;
    /// Rays leaving the volume see mix(background, sky, 0.5 + 0.5 y) (world y of their
    /// unit direction) instead of the background.
    bool environmentGradient = false;
    glm::dvec4 sky{0.55, 0.7, 0.95, 1.0};
};

/// Throws ValueError for depth outside 0..3, r or t outside [0,1] or r + t > 1 + 1e-6,
/// refraction indices not finite and positive, a hit value or sky not finite.
void validateReferenceRayTracing(const ReferenceRayTracing& rt);

/// The refraction index at TF coordinate s on the side `across` of the hit criterion.
double referenceRefractionIndex(const ReferenceRayTracing& rt, double s, bool across);

/// The secondary directions at a hit, in world space.
struct ReferenceBounce {
    bool surface = false;     // false: zero gradient, no secondary rays
    glm::dvec3 reflected{0.0};
    glm::dvec3 refracted{0.0};  // the reflected direction when `total`
    bool total = false;       // total internal reflection
};

/// d: the ray's direction (any length); g: the world-space gradient at the hit; eta =
/// n_from / n_to. With N = g / |g| turned against d, cos_i = -d.N:
///   R = d + 2 cos_i N,
///   k = 1 - eta^2 (1 - cos_i^2); k < 0: total (T = R); else T = eta d + (eta cos_i - sqrt k) N.
/// |g| below 1e-300 or a zero d: no surface.
ReferenceBounce referenceBounce(const glm::dvec3& d, const glm::dvec3& g, double eta);

/// What a ray leaving in world direction d sees (straight RGBA).
glm::dvec4 referenceEnvironment(const ReferenceRayTracing& rt, const glm::dvec4& background,
                                const glm::dvec3& d);

}  // namespace lucent
