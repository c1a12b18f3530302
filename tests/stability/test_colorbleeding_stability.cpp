// Extreme cases of color bleeding (issue: ColorBleeding): a radius under one voxel, a radius
// larger than the volume, a transfer function with zero alpha everywhere, a constant volume
// and non-finite voxels. Each runs LocalHistograms (device auto: CPU threads on llvmpipe, the
// compute shaders on a GPU) + ColorBleeding + Raycaster and checks the clustered environment
// against the exact CPU reference, finite pixels and no evaluation error. The reference shares
// the binning and the NaN rule with the CPU path, so these catch quantization, clustering and
// rendering faults; GpuAndCpuPathsAgree (e2e) holds the two devices to each other.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/io/volumeio.h"
#include "core/reference/referencecolorbleeding.h"
#include "processors/colorbleeding.h"
#include "processors/localhistograms.h"
#include "tests/e2e/testscene.h"

using namespace lucent;
using namespace lucent::test;

namespace {

const char* kTF = "0 0 0 0 0; 0.2 0 0 0 0; 0.4 1 0.3 0.2 0.6; 1 0.9 0.9 1 0.9";

struct Result {
    std::shared_ptr<const LocalHistogramData> histograms;
    std::shared_ptr<const ColorBleedingData> bleeding;
    ColorBleedingError error;
    Image image;
};

Result run(std::shared_ptr<Volume> volume, float radius, const std::string& tf, int clusters = 4096) {
    auto feed = std::make_unique<VolumeFeed>();
    feed->volume = volume;
    Scene s(std::move(feed));
    auto& lh = add<LocalHistograms>(*s.net, "histograms");
    auto& cb = add<ColorBleeding>(*s.net, "colorbleeding");
    s.net->connect(*s.source->outport("volume"), lh.volume);
    s.net->connect(lh.histograms, cb.histograms);
    s.net->connect(s.tf->tf, cb.tf);
    s.net->connect(cb.colorBleeding, s.rc->colorBleeding);
    s.net->setImageSize({32, 32});
    s.rc->shading.set("colorBleeding");
    s.eep->camera.fromString("eye=2.2 1.6 3.4;center=0 0 0;up=0 1 0;fovy=35");
    s.tf->keys.fromString(tf);
    lh.radius.set(radius);
    lh.clusters.set(clusters);
    lh.cache.set(false);
    s.run();
    Result r;
    r.histograms = lh.histograms.data();
    r.bleeding = cb.colorBleeding.data();
    r.image = s.grab->image;
    EXPECT_TRUE(r.histograms && r.bleeding);
    if (!r.histograms) return r;
    auto exact = referenceLocalHistograms(*volume, lh.params());
    auto tfData = s.tf->tf.data();
    r.error = compareColorBleeding(*r.histograms, referenceEnvironment(exact, *tfData), *tfData);
    std::printf("r %.2f: %d clusters of %zu distinct, RMSE E %.2e O %.2e\n", radius,
                r.histograms->clusters, r.histograms->uniqueHistograms, r.error.rmseColor,
                r.error.rmseOcclusion);
    for (float v : r.image.pixels) EXPECT_TRUE(std::isfinite(v));
    for (const glm::vec4& e : r.bleeding->perCluster)
        for (int c = 0; c < 4; ++c) {
            EXPECT_TRUE(std::isfinite(e[c]));
            EXPECT_GE(e[c], 0.0f);
            EXPECT_LE(e[c], 1.0f);
        }
    return r;
}

std::shared_ptr<Volume> sphere(int n) { return generateVolume("sphere", glm::ivec3(n), VoxelType::UInt8); }

TEST(ColorBleedingStability, RadiusBelowOneVoxelIsTheVoxelsOwnBin) {
    Result r = run(sphere(20), 0.4f, kTF);
    // One-hot histograms: as many clusters as occupied bins, and exact.
    EXPECT_LE(r.histograms->clusters, 16);
    EXPECT_LT(r.error.maxColor, 1e-6);
    EXPECT_LT(r.error.maxOcclusion, 1e-6);
}

TEST(ColorBleedingStability, RadiusLargerThanTheVolume) {
    // r = 20 voxels on a 10^3 volume: every cell sees the whole volume, weighted by distance.
    Result r = run(sphere(10), 20.0f, kTF, 64);
    EXPECT_EQ(r.histograms->cellCount(), 1000u);
    // Measured 6e-6: 37 distinct histograms, all kept; the exact cases' bound.
    EXPECT_LT(r.error.rmseColor, 1e-4);
    EXPECT_LT(r.error.rmseOcclusion, 1e-4);
}

TEST(ColorBleedingStability, ZeroAlphaEverywhereGivesZeroOcclusionNotNaN) {
    Result r = run(sphere(16), 3.0f, "0 1 0 0 0; 1 0 1 0 0", 32);
    for (const glm::vec4& e : r.bleeding->perCluster) EXPECT_EQ(e, glm::vec4(0.0f));
    // Nothing is visible: the background (black, opaque) exactly.
    for (float v : r.image.pixels) EXPECT_TRUE(v == 0.0f || v == 1.0f);
}

TEST(ColorBleedingStability, ConstantVolumeHasOneCluster) {
    auto v = std::make_shared<Volume>(glm::ivec3(12), VoxelType::UInt8);
    std::fill_n(v->as<std::uint8_t>(), v->voxelCount(), std::uint8_t(200));
    Result r = run(v, 4.0f, kTF, 16);
    ASSERT_EQ(r.histograms->clusters, 1);
    EXPECT_EQ(r.histograms->uniqueHistograms, 1u);
    // O_env = the TF's alpha averaged over the bin of 200/255 (bin 12 of 16), exactly.
    auto binned = binTransferFunction(transferFunctionFromString(kTF), 16);
    EXPECT_NEAR(r.bleeding->perCluster[0].a, binned.alpha[12], 1e-6);
    EXPECT_LT(r.error.maxOcclusion, 1e-6);
    // float32 constant: the data range is empty (span taken as 1), s = 0: bin 0, alpha 0.
    auto f = std::make_shared<Volume>(glm::ivec3(12), VoxelType::Float32);
    std::fill_n(f->as<float>(), f->voxelCount(), 3.5f);
    Result g = run(f, 4.0f, kTF, 16);
    ASSERT_EQ(g.histograms->clusters, 1);
    EXPECT_EQ(g.bleeding->perCluster[0], glm::vec4(0.0f));
}

TEST(ColorBleedingStability, NonFiniteVoxelsCountAsZero) {
    auto v = std::make_shared<Volume>(glm::ivec3(12), VoxelType::Float32);
    float* d = v->as<float>();
    for (std::size_t i = 0; i < v->voxelCount(); ++i) d[i] = float(i % 7) / 6.0f;
    d[100] = std::numeric_limits<float>::quiet_NaN();
    d[500] = std::numeric_limits<float>::infinity();
    Result r = run(v, 2.0f, kTF, 256);
    EXPECT_LT(r.error.rmseColor, 0.02);
    EXPECT_LT(r.error.rmseOcclusion, 0.02);
}

}  // namespace
