#include "core/colorbleedingdata.h"

#include <algorithm>

#include "core/gl/glprogram.h"
#include "core/transferfunction.h"

namespace lucent {

BinnedTransferFunction binTransferFunction(const TransferFunction& tf, int bins) {
    constexpr int kSubSamples = 16;
    BinnedTransferFunction out;
    out.alpha.assign(std::size_t(bins), 0.0);
    out.colorAlpha.assign(std::size_t(bins), glm::dvec3(0.0));
    for (int j = 0; j < bins; ++j) {
        for (int m = 0; m < kSubSamples; ++m) {
            glm::dvec4 c = tf.sample((j + (m + 0.5) / kSubSamples) / bins);
            out.alpha[j] += c.a;
            out.colorAlpha[j] += c.a * glm::dvec3(c);
        }
        out.alpha[j] /= kSubSamples;
        out.colorAlpha[j] /= double(kSubSamples);
    }
    return out;
}

namespace {
template <class T>
glm::dvec4 environment(const BinnedTransferFunction& tf, const T* h, int bins) {
    glm::dvec4 e(0.0);
    for (int j = 0; j < bins; ++j) {
        e += glm::dvec4(tf.colorAlpha[j], tf.alpha[j]) * double(h[j]);
    }
    return e;
}
}  // namespace

glm::dvec4 environmentOf(const BinnedTransferFunction& tf, const double* h, int bins) {
    return environment(tf, h, bins);
}
glm::dvec4 environmentOf(const BinnedTransferFunction& tf, const float* h, int bins) {
    return environment(tf, h, bins);
}

std::vector<glm::dvec4> clusterEnvironments(const LocalHistogramData& lh, const TransferFunction& tf) {
    const BinnedTransferFunction binned = binTransferFunction(tf, lh.bins);
    std::vector<glm::dvec4> out(std::size_t(std::max(lh.clusters, 0)));
    for (int c = 0; c < lh.clusters; ++c) out[std::size_t(c)] = environmentOf(binned, lh.histogram(c), lh.bins);
    return out;
}

void bindColorBleeding(Program& program, const ColorBleedingData& data) {
    if (data.histograms && data.histograms->clusterIds) data.histograms->clusterIds->bind(6);
    if (data.environment) data.environment->bind(7);
    if (data.histograms) program.setUniform("colorBleedingGrid", data.histograms->grid);
    program.setUniform("colorBleedingWidth", std::max(data.width, 1));
    program.setUniform("colorBleedingStrength", data.strength);
}

}  // namespace lucent
