#include "processors/colorbleeding.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace lucent {

ColorBleeding::ColorBleeding()
    : strength("strength", "Bleeding strength",
               "Weight of the environment's chroma (times O_env, at most 1)", 1.0f, 0.0f, 4.0f),
      filter("filter", "Lookup", "Environment per sample: the cell's, or blended over 8 cells",
             {{"nearest", "Nearest cell (2 lookups)"}, {"trilinear", "Trilinear (16 lookups)"}},
             "nearest") {
    addPort(histograms);
    addPort(tf);
    addPort(colorBleeding);
    addProperty(strength);
    addProperty(filter);
}

void ColorBleeding::process(ProcessContext& ctx) {
    auto lh = histograms.data();
    auto tfData = tf.data();
    if (!lh || lh->clusters < 1 || lh->bins < 2 ||
        lh->representatives.size() != std::size_t(lh->clusters) * lh->bins)
        throw Error("histograms: the LocalHistograms data is empty or inconsistent");
    auto out = std::make_shared<ColorBleedingData>();
    out->histograms = lh;
    out->strength = strength.get();
    out->trilinear = filter.get() == "trilinear";
    // Both are convex combinations of values in [0,1]; clamp against rounding only.
    for (const glm::dvec4& e : clusterEnvironments(*lh, *tfData))
        out->perCluster.push_back(glm::clamp(glm::vec4(e), glm::vec4(0.0f), glm::vec4(1.0f)));
    // Cluster id = x + width * y: rows of at most 1024 texels.
    out->width = std::min(lh->clusters, 1024);
    int height = (lh->clusters + out->width - 1) / out->width;
    std::vector<glm::vec4> texels(std::size_t(out->width) * height, glm::vec4(0.0f));
    std::copy(out->perCluster.begin(), out->perCluster.end(), texels.begin());
    out->environment = std::make_shared<Texture2D>(glm::ivec2(out->width, height), GL_RGBA32F);
    out->environment->setFilter(GL_NEAREST, GL_NEAREST);
    out->environment->upload(GL_RGBA, GL_FLOAT, texels.data());
    ctx.stats["clusters"] = lh->clusters;
    colorBleeding.setData(std::move(out));
}

}  // namespace lucent
