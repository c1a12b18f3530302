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
    const CellHistograms cells(volume, p);
    ReferenceLocalHistograms out;
    out.grid = cells.grid;
    out.bins = cells.bins;
    const int bins = out.bins;
    const glm::ivec3 g = out.grid;
    out.histograms.assign(std::size_t(g.x) * g.y * g.z * bins, 0.0);
    cells.forSlabs(
        [&](int z0, int z1) {
            for (int k = z0; k < z1; ++k)
                for (int j = 0; j < g.y; ++j)
                    for (int i = 0; i < g.x; ++i) {
                        double* dst = out.histograms.data() + cells.cellIndex(i, j, k) * bins;
                        const double total = cells.accumulate(i, j, k, dst);
                        for (int b = 0; b < bins; ++b) dst[b] /= total;
                    }
        },
        threads);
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
    const std::vector<glm::dvec4> perCluster = clusterEnvironments(clustered, tf);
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
