#include "core/reference/referencecolorbleeding.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/colorbleedingdata.h"
#include "core/error.h"
#include "core/reference/referencerenderer.h"
#include "core/scene.h"
#include "core/transferfunction.h"
#include "core/volume.h"

namespace lucent {

ReferenceLocalHistograms referenceLocalHistograms(const Volume& volume, const LocalHistogramParams& p,
                                                  int threads) {
    ReferenceLocalHistograms out;
    const glm::ivec3 dims = volume.dims();
    out.grid = localHistogramGrid(dims, p.resolution);
    out.bins = p.bins();
    const int bins = out.bins;
    // Bins of every voxel once (non-finite values count as 0, like the texture upload).
    std::vector<std::uint8_t> voxelBin(volume.voxelCount());
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                double v = volume.voxel(i, j, k);
                if (!std::isfinite(v)) v = 0.0;
                voxelBin[std::size_t(i) + std::size_t(dims.x) * (j + std::size_t(dims.y) * k)] =
                    std::uint8_t(histogramBin(volumeValueToTF(volume, v), bins));
            }
    const auto offsets = neighbourhood(p.radius, volume.spacing());
    const glm::ivec3 g = out.grid;
    out.histograms.assign(std::size_t(g.x) * g.y * g.z * bins, 0.0);
    auto slab = [&](int z0, int z1) {
        std::vector<double> h(static_cast<std::size_t>(bins));
        for (int k = z0; k < z1; ++k)
            for (int j = 0; j < g.y; ++j)
                for (int i = 0; i < g.x; ++i) {
                    glm::ivec3 x = cellCentreVoxel({i, j, k}, g, dims);
                    std::fill(h.begin(), h.end(), 0.0);
                    double total = 0.0;
                    for (const auto& o : offsets) {
                        glm::ivec3 y = x + o.offset;
                        if (glm::any(glm::lessThan(y, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(y, dims)))
                            continue;
                        double w = o.weight;
                        h[voxelBin[std::size_t(y.x) + std::size_t(dims.x) * (y.y + std::size_t(dims.y) * y.z)]] += w;
                        total += w;
                    }
                    // total >= 1: the centre voxel is always inside.
                    double* dst = out.histograms.data() +
                                  (std::size_t(i) + std::size_t(g.x) * (j + std::size_t(g.y) * k)) * bins;
                    for (int b = 0; b < bins; ++b) dst[b] = h[b] / total;
                }
    };
    int n = threads > 0 ? threads : defaultReferenceThreads();
    n = std::clamp(n, 1, g.z);
    std::vector<std::thread> pool;
    for (int t = 0; t < n; ++t) pool.emplace_back(slab, g.z * t / n, g.z * (t + 1) / n);
    for (auto& t : pool) t.join();
    return out;
}

std::vector<glm::dvec4> referenceEnvironment(const ReferenceLocalHistograms& exact,
                                             const TransferFunction& tf) {
    BinnedTransferFunction binned = binTransferFunction(tf, exact.bins);
    std::size_t cells = exact.histograms.size() / std::size_t(std::max(exact.bins, 1));
    std::vector<glm::dvec4> out(cells);
    for (std::size_t c = 0; c < cells; ++c)
        out[c] = environmentOf(binned, exact.histograms.data() + c * exact.bins, exact.bins);
    return out;
}

ColorBleedingError compareColorBleeding(const LocalHistogramData& clustered,
                                        const std::vector<glm::dvec4>& exact,
                                        const TransferFunction& tf) {
    if (clustered.cellClusters.size() != exact.size())
        throw Error("compareColorBleeding: the clustered data has " +
                    std::to_string(clustered.cellClusters.size()) + " cells but the reference " +
                    std::to_string(exact.size()));
    BinnedTransferFunction binned = binTransferFunction(tf, clustered.bins);
    std::vector<glm::dvec4> perCluster(std::size_t(clustered.clusters));
    for (int c = 0; c < clustered.clusters; ++c)
        perCluster[c] = environmentOf(binned, clustered.histogram(c), clustered.bins);
    ColorBleedingError e;
    double sc = 0.0, so = 0.0;
    for (std::size_t i = 0; i < exact.size(); ++i) {
        glm::dvec4 d = perCluster[clustered.cellClusters[i]] - exact[i];
        sc += d.x * d.x + d.y * d.y + d.z * d.z;
        so += d.w * d.w;
        e.maxColor = std::max({e.maxColor, std::abs(d.x), std::abs(d.y), std::abs(d.z)});
        e.maxOcclusion = std::max(e.maxOcclusion, std::abs(d.w));
    }
    double n = double(std::max<std::size_t>(exact.size(), 1));
    e.rmseColor = std::sqrt(sc / (3.0 * n));
    e.rmseOcclusion = std::sqrt(so / n);
    return e;
}

}  // namespace lucent
