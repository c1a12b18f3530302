#pragma once
// Reconstruction, classification and gradients of the CPU reference, in double precision
// (docs/shading-model.md, "Reconstruction and classification" and "Gradients").
#include <string>

#include <glm/glm.hpp>

namespace lucent {

class Volume;
class TransferFunction;

/// The scalar field to take gradients of: the TF coordinate s, or the opacity a(s).
enum class ReferenceGradientSource { Data, Alpha };

/// The volume as a continuous field over texture coordinates t in [0,1]^3.
class ReferenceField {
public:
    explicit ReferenceField(const Volume& volume);

    const Volume& volume() const { return volume_; }
    glm::dvec3 dims() const { return dims_; }

    /// The stored value of voxel (i, j, k) as the GPU texture holds it (in stored units):
    /// non-finite float32 voxels are 0 (the upload replaces them), int16 -32768 is -32767
    /// (R16_SNORM gives max(d / 32767, -1)). Indices are clamped to the grid (CLAMP_TO_EDGE).
    double voxel(int i, int j, int k) const;

    /// Trilinear reconstruction: u = t dims - 1/2, i0 = floor(u), w = u - i0,
    /// v(t) = sum_{a,b,c in {0,1}} (a ? w_x : 1 - w_x) (b ? w_y : 1 - w_y) (c ? w_z : 1 - w_z)
    ///        voxel(i0 + (a, b, c)),
    /// with indices clamped to the edge voxels (GL_LINEAR with CLAMP_TO_EDGE, in double).
    double value(const glm::dvec3& t) const;

    /// s(t) = (v(t) - range.lo) / (range.hi - range.lo) with the volume's dataRange() (span 1
    /// when the range is empty), as volumeValueToTF. Not clamped.
    double tfCoordinate(const glm::dvec3& t) const { return value(t) * tfScale_ + tfOffset_; }
    /// ds/dv = 1 / span: TF coordinate per stored unit.
    double tfScale() const { return tfScale_; }

    /// True when the volume comes from a procedural shape with a smooth analytic field
    /// (sphere, torus, marschner-lobb). Piecewise-constant shapes (cube-in-cube, cornell) have
    /// no useful analytic gradient (zero almost everywhere, a delta at their faces), so they
    /// use central differences of the data like volumes from files.
    bool hasAnalyticGradient() const { return analytic_; }

    /// Gradient of s in voxel units, analytic: the procedural field p -> v_n(p) in [0,1] is
    /// stored as v_n * typeScale (255, 65535, 32767 or 1), so
    /// ds/dt = proceduralGradient(t) * typeScale / span and g = (ds/dt) / dims (per voxel
    /// length). Only valid when hasAnalyticGradient().
    glm::dvec3 analyticDataGradient(const glm::dvec3& t) const;

private:
    const Volume& volume_;
    glm::ivec3 idims_;
    glm::dvec3 dims_;
    double tfScale_ = 1.0;
    double tfOffset_ = 0.0;
    double typeScale_ = 1.0;
    bool analytic_ = false;
    std::string shape_;
};

/// Classification (c, a) = TF(clamp(s, 0, 1)), evaluated exactly from the keys
/// (TransferFunction::sample: linear between keys, constant beyond the first and last).
glm::dvec4 referenceClassify(const TransferFunction& tf, double s);

/// da/ds of the classification: the slope (a_{k+1} - a_k) / (x_{k+1} - x_k) of the segment
/// that TransferFunction::sample uses for s (the one starting at the last key x_k <= s);
/// 0 outside (first key, last key) and outside [0,1], where the classification is constant.
double referenceAlphaSlope(const TransferFunction& tf, double s);

/// How the reference takes gradients. Analytic: the procedural field's own gradient where
/// ReferenceField::hasAnalyticGradient() (the truth the gradient filters approximate),
/// central differences of the double trilinear field elsewhere. Central: central
/// differences everywhere (the converged form of the model's "central" filter, which the
/// GPU approaches at any volume resolution; the analytic gradient differs from every filter
/// of the sampled data near the box faces and where the field is under-sampled).
enum class ReferenceGradientMode { Analytic, Central };

/// The field f(t) = s(t) (Data) or a(clamp(s(t), 0, 1)) (Alpha).
double referenceGradientField(const ReferenceField& field, const TransferFunction& tf,
                              ReferenceGradientSource source, const glm::dvec3& t);

/// Central differences of f in voxel units, h_x = (1 / dims.x, 0, 0) in texture space:
/// g_x = (f(t + h_x) - f(t - h_x)) / 2, likewise y and z.
glm::dvec3 referenceCentralGradient(const ReferenceField& field, const TransferFunction& tf,
                                    ReferenceGradientSource source, const glm::dvec3& t);

/// The reference gradient in voxel units: analytic where `mode` is Analytic and
/// field.hasAnalyticGradient() (for Alpha by the chain rule, grad a(s) = a'(s) grad s, a'
/// from referenceAlphaSlope), central differences of the double trilinear field otherwise.
glm::dvec3 referenceGradient(const ReferenceField& field, const TransferFunction& tf,
                             ReferenceGradientSource source, const glm::dvec3& t,
                             ReferenceGradientMode mode = ReferenceGradientMode::Analytic);

}  // namespace lucent
