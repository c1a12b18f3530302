// The llvmpipe floor of scripts/floor_compare.py (tests/bench/floor/raycaster.frag): the
// Raycaster draws it in place of its own shader when its folder comes first on
// LUCENT_SHADER_PATH, and counts its samples. If it stopped compiling or counting, the
// script's ratios would be nonsense.
#include <gtest/gtest.h>

#include "core/image/metrics.h"
#include "testscene.h"
#include "tests/common/scopedenv.h"

namespace lucent::test {
namespace {

void configure(Scene& s) {
    s.net->setImageSize({48, 48});
    s.tf->keys.fromString("0 0 0 0 0; 0.4 0 0 0 0; 0.6 1 0.7 0.4 0.6; 1 1 1 1 0.9");
    s.eep->camera.fromString("eye=1.2 2.2 3;center=0 0 0;up=0 1 0;fovy=35");
    s.rc->countSamples.set(true);
    s.rc->emptySpaceSkipping.set(false);
}

double samples(Scene& s) {
    EvaluationReport r = s.run();
    EXPECT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors.front());
    return r.find("raycaster")->stats.at("samples");
}

}  // namespace

TEST(FloorShader, RendersTheVolumeAndCountsItsSamples) {
    Scene lucent(generatedVolume("torus", 32));
    configure(lucent);
    const double own = samples(lucent);
    std::unique_ptr<Scene> made;
    {
        ScopedEnv path("LUCENT_SHADER_PATH", LUCENT_SOURCE_DIR "/tests/bench/floor");
        made = std::make_unique<Scene>(generatedVolume("torus", 32));  // its ShaderManager reads the path now
    }
    Scene& floor = *made;
    configure(floor);
    const double bare = samples(floor);
    // The same rays and sample counts; without opacity correction the floor's rays stop a
    // little sooner in the torus.
    EXPECT_GT(bare, 0.8 * own);
    EXPECT_LE(bare, own);
    int covered = 0;
    for (std::size_t i = 3; i < floor.grab->image.pixels.size(); i += 4)
        covered += floor.grab->image.pixels[i] > 0.5f;
    EXPECT_GT(covered, 100);
    // It is not Lucent's shader: no opacity correction, no background.
    ImageMetrics m = compareImages(floor.grab->image, lucent.grab->image);
    EXPECT_GT(m.maxAbs, 0.05);
}

}  // namespace lucent::test
