#pragma once
// How far estimated gradients are from the analytic gradient of a procedural volume.
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lucent {

struct GradientError {
    double meanDegrees = 0.0;  // mean angle between estimate and analytic gradient
    double maxDegrees = 0.0;
    double meanRelativeLength = 0.0;  // mean | |est| / |exact| - 1 |, both in voxel units
    std::size_t voxels = 0;           // voxels compared
};

/// Compares per-voxel gradient estimates (xyz per voxel, `stride` floats apart, voxel order as
/// in Volume, in voxel units of the transfer-function coordinate) with the analytic gradient
/// of `shape` on a grid of `dims`, with the stored values scaled by `valueScale` (the
/// TF-coordinate change per unit of the normalized field: 1 for the default data range).
/// Voxels within `border` of the faces, where every estimator is clamped, and voxels whose
/// analytic gradient is below 1e-3 per unit are skipped.
GradientError compareWithAnalyticGradient(const std::string& shape, glm::ivec3 dims,
                                          const std::vector<float>& estimates, int stride,
                                          double valueScale = 1.0, int border = 3);

}  // namespace lucent
