// Shadows (docs/shadows.md): every technique on the GPU against the exact shadows of the CPU
// reference, on a Cornell-box volume whose sphere shadows the floor and the walls.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/image/metrics.h"
#include "core/io/volumeio.h"
#include "tests/common/referencecacheenv.h"
#include "tests/e2e/testscene.h"

using namespace lucent;
using namespace lucent::test;

namespace {

[[maybe_unused]] auto* const kEnvironment =
    ::testing::AddGlobalTestEnvironment(new test::ReferenceCacheEnvironment("e2e"));

constexpr const char* kCornellTF =
    "0 0 0 0 0; 0.15 0 0 0 0; 0.25 1 0.25 0.2 0.5; 0.5 0.25 1 0.3 0.5; 0.75 0.9 0.9 0.85 0.5; "
    "1 1 0.9 0.4 0.9";
constexpr const char* kCornellCamera = "eye=0.3 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38";
constexpr const char* kSideLight =
    "type=directional;position=0.6 1 0.5;ambient=0.2 0.2 0.2;diffuse=0.9 0.9 0.9;"
    "specular=0.3 0.3 0.3;attenuation=1 0 0";

/// The Cornell volume beside its reference, Phong-shaded, with the GPU at fine settings.
struct ShadowScene : SideBySide {
    explicit ShadowScene(int n = 32, glm::ivec2 image = {48, 48})
        : SideBySide(feed(n)) {
        net->setImageSize(image);
        tf->keys.fromString(kCornellTF);
        eep->camera.fromString(kCornellCamera);
        rc->property("shading")->fromString("phong");
        rc->property("light")->fromString(kSideLight);
        rc->property("shadowSamplingRate")->fromString("4");
        configureGpu();
    }
    static std::unique_ptr<VolumeFeed> feed(int n) {
        auto f = std::make_unique<VolumeFeed>();
        f->volume = generateVolume("cornell", glm::ivec3(n), VoxelType::UInt8);
        return f;
    }
    /// Sets `shadows` on both sides (and every other shared property again).
    void setShadows(const std::string& mode) {
        rc->property("shadows")->fromString(mode);
        configureGpu();
    }
    ImageMetrics difference(const char* label) {
        run();
        ImageMetrics m = compareImages(gpu->image, cpu->image);
        std::printf("  %s: rmse %.3g, max %.3g\n", label, m.rmse, m.maxAbs);
        EXPECT_EQ(m.nanPixels, 0u) << label;
        EXPECT_EQ(compareImages(cpu->image, cpu->image).nanPixels, 0u) << label;
        return m;
    }
};

}  // namespace

/// Renders `mode` beside the exact reference and checks that the shadows are there to be
/// tested (the shadowed reference differs from the unshadowed one by more than 0.03 RMSE) and
/// that the GPU is within `fraction` of that effect.
void expectMatchesReference(ShadowScene& s, const std::string& mode, double fraction) {
    s.setShadows("none");
    s.run();
    Image unshadowed = s.cpu->image;
    s.setShadows(mode);
    ImageMetrics m = s.difference(mode.c_str());
    double effect = compareImages(unshadowed, s.cpu->image).rmse;
    std::printf("  shadow effect: rmse %.3g\n", effect);
    EXPECT_GT(effect, 0.03);
    EXPECT_LT(m.rmse, fraction * effect);
}

// Measured RMSE 8e-4 against an effect of 0.16.
TEST(ShadowRaysTest, AlphaRaysMatchTheExactReference) {
    ShadowScene s;
    expectMatchesReference(s, "alphaRays", 0.02);
}

// Measured 3.8e-3 against 0.18: the binary test flips where the float and double fields cross
// the threshold at slightly different points.
TEST(ShadowRaysTest, OpaqueRaysMatchTheExactReference) {
    ShadowScene s;
    expectMatchesReference(s, "opaqueRays", 0.06);
}
