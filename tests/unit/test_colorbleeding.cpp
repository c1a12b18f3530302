// The CPU side of color bleeding (core/colorbleedingcluster.h, core/colorbleedingdata.h) and
// its exact reference (core/reference/referencecolorbleeding.h) against closed forms.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/colorbleedingcluster.h"
#include "core/colorbleedingdata.h"
#include "core/reference/referencecolorbleeding.h"
#include "core/transferfunction.h"
#include "core/volume.h"

namespace lucent {
namespace {

TEST(ColorBleedingNeighbourhood, SmallRadiusIsTheVoxelItself) {
    auto n = neighbourhood(0.5f, glm::vec3(1.0f));
    ASSERT_EQ(n.size(), 1u);
    EXPECT_EQ(n[0].offset, glm::ivec3(0));
    EXPECT_EQ(n[0].weight, 1.0f);
    EXPECT_EQ(neighbourhood(0.0f, glm::vec3(1.0f)).size(), 1u);
}

TEST(ColorBleedingNeighbourhood, InverseSquareFalloffInsideTheSphere) {
    // r = 2: the 33 integer points of |d| <= 2 (1 + 6 + 12 + 8 + 6).
    auto n = neighbourhood(2.0f, glm::vec3(1.0f));
    ASSERT_EQ(n.size(), 33u);
    for (const auto& o : n) {
        double d = glm::length(glm::dvec3(o.offset));
        EXPECT_LE(d, 2.0);
        EXPECT_NEAR(o.weight, 1.0 / std::max(d * d, 1.0), 1e-6);
    }
    // Anisotropic spacing: distances in units of the smallest spacing, so z (spacing 2)
    // reaches one voxel where x reaches two.
    auto a = neighbourhood(2.0f, glm::vec3(1.0f, 1.0f, 2.0f));
    for (const auto& o : a) EXPECT_LE(std::abs(o.offset.z), 1);
}

TEST(ColorBleedingBins, ClampAndNonFinite) {
    EXPECT_EQ(histogramBin(0.0, 16), 0);
    EXPECT_EQ(histogramBin(1.0, 16), 15);
    EXPECT_EQ(histogramBin(0.5, 16), 8);
    EXPECT_EQ(histogramBin(-3.0, 16), 0);
    EXPECT_EQ(histogramBin(7.0, 16), 15);
    EXPECT_EQ(histogramBin(std::nan(""), 16), 0);
}

TEST(ColorBleedingGrid, CellCentresAndResolution) {
    EXPECT_EQ(localHistogramGrid({10, 20, 40}, 0), glm::ivec3(10, 20, 40));
    EXPECT_EQ(localHistogramGrid({10, 20, 40}, 8), glm::ivec3(2, 4, 8));
    EXPECT_EQ(localHistogramGrid({10, 20, 40}, 100), glm::ivec3(10, 20, 40));  // never finer than voxels
    // Cell i of 2 over 10 voxels: centre (i + 0.5) / 2 * 10 = 2.5 and 7.5: voxels 2 and 7.
    EXPECT_EQ(cellCentreVoxel({0, 1, 0}, {2, 2, 2}, {10, 10, 10}), glm::ivec3(2, 7, 2));
    EXPECT_EQ(cellCentreVoxel({3, 4, 5}, {10, 10, 10}, {10, 10, 10}), glm::ivec3(3, 4, 5));
}

TEST(ColorBleedingDedup, CountsEqualHistograms) {
    const std::uint16_t q[] = {1, 2, 3, 4, 1, 2, 5, 6, 3, 4};  // bins 2: (1,2)(3,4)(1,2)(5,6)(3,4)
    UniqueHistograms u = deduplicateHistograms(q, 5, 2);
    ASSERT_EQ(u.size(), 3u);
    EXPECT_EQ(u.counts[0], 2.0);
    EXPECT_EQ(u.counts[1], 2.0);
    EXPECT_EQ(u.counts[2], 1.0);
    EXPECT_EQ(u.cellToUnique, (std::vector<std::uint32_t>{0, 1, 0, 2, 1}));
}

TEST(ColorBleedingKMeans, RecoversSeparatedClustersExactly) {
    // Three tight groups in 4 bins; k = 3 must find their means, whatever the order.
    std::vector<float> pts;
    std::vector<double> w;
    const float centres[3][4] = {{1, 0, 0, 0}, {0, 0.5f, 0.5f, 0}, {0, 0, 0, 1}};
    for (int g = 0; g < 3; ++g)
        for (int i = 0; i < 10; ++i) {
            for (int b = 0; b < 4; ++b) pts.push_back(centres[g][b] + (b == 3 ? 0.001f * (i - 4.5f) : 0.0f));
            w.push_back(1.0);
        }
    KMeansResult r = kmeansHistograms(pts.data(), w.data(), w.size(), 4, 3, 10, assignNearestCpu);
    ASSERT_EQ(r.centres.size(), 12u);
    for (int g = 0; g < 3; ++g) {
        double best = 1e9;
        for (int c = 0; c < 3; ++c) {
            double d = 0;
            for (int b = 0; b < 4; ++b) d += std::pow(r.centres[c * 4 + b] - centres[g][b], 2);
            best = std::min(best, d);
        }
        EXPECT_LT(best, 1e-10) << "group " << g;
    }
    // SSE: only the spread along bin 3 is left, sum of (0.001 (i - 4.5))^2 over 3 groups.
    double sse = 0;
    for (int i = 0; i < 10; ++i) sse += 3 * std::pow(0.001 * (i - 4.5), 2);
    EXPECT_NEAR(r.sse, sse, 1e-9);
    // Deterministic: the same input gives the same centres.
    KMeansResult again = kmeansHistograms(pts.data(), w.data(), w.size(), 4, 3, 10, assignNearestCpu);
    EXPECT_EQ(again.centres, r.centres);
}

TEST(ColorBleedingKMeans, FewerDistinctPointsThanClusters) {
    std::vector<float> pts = {1, 0, 1, 0, 0, 1};
    std::vector<double> w = {1, 1, 1};
    KMeansResult r = kmeansHistograms(pts.data(), w.data(), 3, 2, 8, 5, assignNearestCpu);
    EXPECT_EQ(r.centres.size() / 2, 2u);  // two distinct points, no empty clusters
    EXPECT_EQ(r.sse, 0.0);
}

TEST(ColorBleedingEnvironment, ZeroAlphaIsExactlyZeroAndConstantTfIsClosedForm) {
    auto zero = transferFunctionFromString("0 1 0 0 0; 1 0 1 0 0");
    auto binned = binTransferFunction(zero, 16);
    std::vector<double> h(16, 1.0 / 16);
    glm::dvec4 e = environmentOf(binned, h.data(), 16);
    EXPECT_EQ(e, glm::dvec4(0.0));
    // Constant TF (0.2, 0.4, 0.6, a = 0.5): E = a c, O = a for any normalized histogram.
    auto constant = transferFunctionFromString("0 0.2 0.4 0.6 0.5; 1 0.2 0.4 0.6 0.5");
    std::vector<double> g(16, 0.0);
    g[3] = 0.25;
    g[11] = 0.75;
    glm::dvec4 f = environmentOf(binTransferFunction(constant, 16), g.data(), 16);
    // (the keys are floats: 1e-7)
    EXPECT_NEAR(f.r, 0.1, 1e-7);
    EXPECT_NEAR(f.g, 0.2, 1e-7);
    EXPECT_NEAR(f.b, 0.3, 1e-7);
    EXPECT_NEAR(f.a, 0.5, 1e-7);
    // A ramp alpha = x averaged over bin j of 4: (j + 0.5) / 4 (linear: the midpoint rule is exact).
    auto ramp = binTransferFunction(transferFunctionFromString("0 1 1 1 0; 1 1 1 1 1"), 4);
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(ramp.alpha[j], (j + 0.5) / 4, 1e-7);
}

TEST(ColorBleedingReference, HalfSpaceHistogramIsTheWeightedFraction) {
    // x < 4 holds 0, x >= 4 holds 255 (uint8: TF 0 and 1). Voxel (3, y, z) in the interior
    // with r = 1.5: its 19 neighbours (weights 1 for |d| <= 1, 1/2 for |d| = sqrt 2) split
    // by x + dx >= 4, i.e. dx = +1: weights 1 (axis) + 4 * 1/2 (diagonals) = 3 of 1 + 6 + 6.
    Volume v({8, 8, 8}, VoxelType::UInt8);
    for (int k = 0; k < 8; ++k)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i) v.setVoxel(i, j, k, i >= 4 ? 255 : 0);
    LocalHistogramParams p;
    p.radius = 1.5f;
    p.binsLog2 = 1;
    auto ref = referenceLocalHistograms(v, p, 1);
    ASSERT_EQ(ref.grid, glm::ivec3(8));
    std::size_t cell = 3 + 8 * (4 + 8 * 4);
    EXPECT_NEAR(ref.histograms[cell * 2 + 1], 3.0 / 13.0, 1e-12);
    EXPECT_NEAR(ref.histograms[cell * 2 + 0], 10.0 / 13.0, 1e-12);
    // At the border only inside neighbours count: every row still sums to 1.
    for (std::size_t c = 0; c < ref.histograms.size() / 2; ++c)
        EXPECT_NEAR(ref.histograms[2 * c] + ref.histograms[2 * c + 1], 1.0, 1e-12);
}

TEST(ColorBleedingCache, RoundTripAndRejectsCorruptFiles) {
    auto dir = std::filesystem::temp_directory_path() / ("lucent-lhc-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    LocalHistogramData d;
    d.grid = {2, 1, 2};
    d.bins = 2;
    d.clusters = 2;
    d.uniqueHistograms = 3;
    d.cellClusters = {0, 1, 1, 0};
    d.representatives = {1.0f, 0.0f, 0.25f, 0.75f};
    Volume v({2, 1, 2}, VoxelType::UInt8);
    LocalHistogramParams p;
    std::string key = localHistogramCacheKey(v, p);
    auto file = localHistogramCacheFile(dir, key);
    writeLocalHistogramCache(file, key, d);
    LocalHistogramData back;
    ASSERT_TRUE(readLocalHistogramCache(file, key, back));
    EXPECT_EQ(back.grid, d.grid);
    EXPECT_EQ(back.cellClusters, d.cellClusters);
    EXPECT_EQ(back.representatives, d.representatives);
    EXPECT_EQ(back.uniqueHistograms, 3u);
    // Another parameter is another key; a changed voxel too.
    p.radius = 3.0f;
    EXPECT_NE(localHistogramCacheKey(v, p), key);
    LocalHistogramData other;
    EXPECT_FALSE(readLocalHistogramCache(file, localHistogramCacheKey(v, p), other));
    // A truncated file and an id out of range are refused.
    std::string bytes;
    {
        std::ifstream in(file, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    std::ofstream(file, std::ios::binary) << bytes.substr(0, bytes.size() - 3);
    EXPECT_FALSE(readLocalHistogramCache(file, key, other));
    d.cellClusters[2] = 7;
    writeLocalHistogramCache(file, key, d);
    EXPECT_FALSE(readLocalHistogramCache(file, key, other));
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lucent
