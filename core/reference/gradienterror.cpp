#include "core/reference/gradienterror.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/io/volumeio.h"

namespace lucent {

GradientError compareWithAnalyticGradient(const std::string& shape, glm::ivec3 dims,
                                          const std::vector<float>& estimates, int stride,
                                          double valueScale, int border) {
    const std::size_t n = std::size_t(dims.x) * dims.y * dims.z;
    if (stride < 3 || estimates.size() < n * std::size_t(stride))
        throw Error("gradient estimates: expected " + std::to_string(n) + " voxels of " +
                    std::to_string(stride) + " floats");
    GradientError e;
    double sumAngle = 0.0, sumLength = 0.0;
    for (int k = border; k < dims.z - border; ++k)
        for (int j = border; j < dims.y - border; ++j)
            for (int i = border; i < dims.x - border; ++i) {
                glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) / glm::dvec3(dims);
                // d/dp of the field, to voxel units: divide by dims.
                glm::dvec3 exact = proceduralGradient(shape, p) * valueScale / glm::dvec3(dims);
                std::size_t idx = (std::size_t(k) * dims.y + j) * dims.x + i;
                const float* g = &estimates[idx * std::size_t(stride)];
                glm::dvec3 est(g[0], g[1], g[2]);
                double le = glm::length(exact), lg = glm::length(est);
                if (le * dims.x < 1e-3) continue;
                double angle = 90.0;
                if (lg > 0.0) {
                    double c = glm::dot(exact, est) / (le * lg);
                    angle = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
                }
                sumAngle += angle;
                e.maxDegrees = std::max(e.maxDegrees, angle);
                sumLength += std::abs(lg / le - 1.0);
                ++e.voxels;
            }
    if (e.voxels) {
        e.meanDegrees = sumAngle / double(e.voxels);
        e.meanRelativeLength = sumLength / double(e.voxels);
    }
    return e;
}

}  // namespace lucent
