#pragma once
// Exact shadows of the CPU reference (docs/shadows.md, "The reference"): the ground truth of
// every shadow technique. Opaque: the light is blocked when any point of the shadow ray
// reaches the opacity threshold. Alpha: the transmittance prod (1 - a_i)^dt of the volume
// rendering integral toward the light, in double, at a fine step.
#include <glm/glm.hpp>

#include "core/light.h"

namespace lucent {

class ReferenceField;
class TransferFunction;

enum class ReferenceShadowMode { None, Opaque, Alpha };

struct ReferenceShadows {
    ReferenceShadowMode mode = ReferenceShadowMode::None;
    /// Opaque: a(s) >= threshold blocks the light (a the TF opacity per voxel length).
    double threshold = 0.5;
    /// Voxel lengths between the sample and the start of its shadow ray.
    double bias = 1.0;
    /// Samples per voxel length along the shadow ray (midpoint rule).
    double rate = 16.0;
};

/// The light in the volume's texture space: a position (point light) or a direction
/// towards it (directional).
struct ReferenceShadowLight {
    bool point = true;
    glm::dvec3 vector{0.0};
};
ReferenceShadowLight referenceShadowLight(const Light& light, const glm::dmat4& textureToWorld);

/// The shadow ray of texture point t: v = p_L - t (point) or the direction (directional),
/// u = v / |v dims| (one voxel length), start t' = t + bias u, length
/// min(box exit of t' along u, |v dims| - bias) voxel lengths. Returns false (the sample is
/// fully lit) when the light is closer than the bias, or t' lies outside [0,1]^3.
bool referenceShadowRay(const ReferenceShadowLight& light, const glm::dvec3& dims, double bias,
                        const glm::dvec3& t, glm::dvec3& start, glm::dvec3& u,
                        double& lengthVoxels);

/// The visibility of the light at t in [0,1]: 1 for mode None; opaque: 0 when some sample
/// t' + u (i + 0.5) L / n, n = clamp(ceil(L rate), 1, 2^20), has a >= threshold, else 1;
/// alpha: prod_i (1 - a_i)^(L / n), evaluated as exp(sum dt log1p(-a_i)) and ended once the
/// sum drops below -40 (T < 5e-18).
double referenceVisibility(const ReferenceField& field, const TransferFunction& tf,
                           const ReferenceShadowLight& light, const ReferenceShadows& shadows,
                           const glm::dvec3& t);

}  // namespace lucent
