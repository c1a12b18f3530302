#pragma once
// The exact reference of color bleeding and local occlusion (docs/colorbleeding.md): the
// local histogram of every cell in double, without quantization or clustering, and E_env,
// O_env per cell from it. The clustered GPU path is measured against it.
#include <vector>

#include <glm/glm.hpp>

#include "core/colorbleedingcluster.h"

namespace lucent {

class TransferFunction;
struct LocalHistogramData;

struct ReferenceLocalHistograms {
    glm::ivec3 grid{0};
    int bins = 0;
    std::vector<double> histograms;  // cells x bins, each row sums to 1
};

/// LH_j(x) = sum_{x~ inside} f_dist(|x - x~| / d_min) [bin(x~) = j] / sum_{x~ inside} f_dist,
/// over the neighbourhood() of the cell's centre voxel; neighbours outside the volume are
/// not counted (the outside is unknown, not empty). `threads` 0: all cores.
ReferenceLocalHistograms referenceLocalHistograms(const Volume& volume, const LocalHistogramParams& params,
                                                  int threads = 0);

/// Per cell (E_env, O_env) from exact histograms.
std::vector<glm::dvec4> referenceEnvironment(const ReferenceLocalHistograms& exact,
                                             const TransferFunction& tf);

/// The clustered data's per-cell environment against the exact one.
struct ColorBleedingError {
    double rmseColor = 0.0;      // over cells and the three channels of E_env
    double rmseOcclusion = 0.0;  // over cells, O_env
    double maxColor = 0.0;
    double maxOcclusion = 0.0;
};
ColorBleedingError compareColorBleeding(const LocalHistogramData& clustered,
                                        const std::vector<glm::dvec4>& exact,
                                        const TransferFunction& tf);

}  // namespace lucent
