// Stiff and extreme cases of the shadow techniques (issue: shadows). Each renders a scene with
// every technique on the GPU beside the exact shadows of the ReferenceRaycaster and asserts no
// NaN or Inf pixel, no evaluation error, and RMSE under the bound stated with the case (about
// three times the largest value measured on llvmpipe, printed by each case).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "core/image/metrics.h"
#include "core/io/volumeio.h"
#include "processors/deepshadowmapper.h"
#include "processors/shadowmapper.h"
#include "processors/shadowvolume.h"
#include "tests/e2e/testscene.h"

using namespace lucent;
using namespace lucent::test;

namespace {

const char* const kTechniques[] = {"opaqueRays", "alphaRays", "shadowMap", "deepShadowMap",
                                   "shadowVolume"};

struct ShadowCase {
    std::shared_ptr<Volume> volume;
    std::string tf = "0 0 0 0 0; 0.3 0 0 0 0; 0.6 1 0.6 0.3 0.5; 1 1 1 1 1";
    std::string camera = "eye=2.2 1.6 3.4;center=0 0 0;up=0 1 0;fovy=35";
    std::string light = "type=point;position=2 3 4";
    int mapResolution = 64;  // shadow map and deep shadow map texels per side
    int dsmLayers = 16;
    float dsmErrorBound = 0.01f;
    int volumeResolution = 32;
    glm::ivec2 size{32, 32};
    double maxRmse = 0.05;
    bool expectContent = true;
};

class ShadowStabilityTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { ::setenv("LUCENT_NO_REFERENCE_CACHE", "1", 1); }

    /// Renders `c` with `technique` beside the reference; returns the RMSE.
    double check(const ShadowCase& c, const std::string& technique) {
        auto feed = std::make_unique<VolumeFeed>();
        feed->volume = c.volume;
        SideBySide s(std::move(feed));
        s.net->setImageSize(c.size);
        s.tf->keys.fromString(c.tf);
        s.eep->camera.fromString(c.camera);
        s.rc->shading.set("phong");
        s.rc->light.fromString(c.light);
        s.rc->shadowSamplingRate.set(4.0f);
        s.rc->shadows.set(technique);
        Processor& source = *s.net->processor("source");
        auto producer = [&](Processor& p, const std::string& port) {
            s.net->connect(*source.outport("volume"), *p.inport("volume"));
            s.net->connect(s.tf->tf, *p.inport("tf"));
            s.net->connect(*p.outport(port), *s.rc->inport(port));
            s.net->link(s.rc->light, *p.property("light"));
        };
        if (technique == "shadowMap") {
            auto& m = add<ShadowMapper>(*s.net, "mapper");
            producer(m, "shadowMap");
            s.net->link(s.rc->shadowThreshold, m.threshold);
            m.resolution.set(c.mapResolution);
            m.filterSize.set(1);
            m.samplingRate.set(4.0f);
        } else if (technique == "deepShadowMap") {
            auto& m = add<DeepShadowMapper>(*s.net, "dsm");
            producer(m, "deepShadowMap");
            m.resolution.set(c.mapResolution);
            m.layers.set(c.dsmLayers);
            m.errorBound.set(c.dsmErrorBound);
            m.samplingRate.set(4.0f);
        } else if (technique == "shadowVolume") {
            auto& v = add<ShadowVolumeProcessor>(*s.net, "shadowVolume");
            producer(v, "shadowVolume");
            v.resolution.set(c.volumeResolution);
            v.samplingRate.set(4.0f);
            v.format.set("float32");
        }
        s.configureGpu();
        s.ref->referenceRate.set(16.0f);
        s.ref->referenceShadowRate.set(8.0f);
        s.ref->referenceGradient.set("central");
        auto rep = s.ev->evaluate();
        EXPECT_TRUE(rep.ok()) << technique << ": " << (rep.errors.empty() ? "" : rep.errors.front());
        const Image& gpu = s.gpu->image;
        const Image& cpu = s.cpu->image;
        EXPECT_EQ(gpu.width, c.size.x) << technique;
        auto nonFinite = [](const Image& img) {
            return std::count_if(img.pixels.begin(), img.pixels.end(),
                                 [](float v) { return !std::isfinite(v); });
        };
        EXPECT_EQ(nonFinite(gpu), 0) << technique << ": GPU pixels not finite";
        EXPECT_EQ(nonFinite(cpu), 0) << technique << ": reference pixels not finite";
        if (c.expectContent) {
            float lo = 1e9f, hi = -1e9f;
            for (std::size_t i = 0; i < cpu.pixels.size(); i += 4) {
                lo = std::min(lo, cpu.pixels[i]);
                hi = std::max(hi, cpu.pixels[i]);
            }
            EXPECT_GT(hi - lo, 0.02f) << technique << ": the case shows nothing";
        }
        ImageMetrics m = compareImages(gpu, cpu);
        EXPECT_EQ(m.nanPixels, 0u) << technique;
        EXPECT_LE(m.rmse, c.maxRmse) << technique;
        std::printf("  %-14s rmse %.5f (bound %.3g), max %.4f\n", technique.c_str(), m.rmse,
                    c.maxRmse, m.maxAbs);
        return m.rmse;
    }

    void checkAll(const ShadowCase& c) {
        for (const char* t : kTechniques) check(c, t);
    }

    static std::shared_ptr<Volume> cornell(int n) {
        return generateVolume("cornell", glm::ivec3(n), VoxelType::UInt8);
    }
    static std::string cornellTF() {
        return "0 0 0 0 0; 0.15 0 0 0 0; 0.25 1 0.25 0.2 0.5; 0.5 0.25 1 0.3 0.5; "
               "0.75 0.9 0.9 0.85 0.5; 1 1 0.9 0.4 0.9";
    }
};

}  // namespace

// A point light inside the volume: the shadow rays end at the light, the maps take the
// octahedral frame.
TEST_F(ShadowStabilityTest, LightInsideTheVolume) {
    ShadowCase c;
    c.volume = cornell(24);
    c.tf = cornellTF();
    c.camera = "eye=0.3 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38";
    c.light = "type=point;position=0 0 0";
    c.maxRmse = 0.066;  // measured at most 0.022 (shadow map), the others below 0.01
    checkAll(c);
}

// A directional light a hair off the x axis: the shadow rays graze the faces.
TEST_F(ShadowStabilityTest, LightAtGrazingAngle) {
    ShadowCase c;
    c.volume = generateVolume("sphere", glm::ivec3(24), VoxelType::UInt8);
    c.light = "type=directional;position=1 0.0001 0";
    c.maxRmse = 0.012;  // measured at most 0.0039 (shadow map)
    checkAll(c);
}

// Exactly along an axis: the ray directions have zero components (slab divisions).
TEST_F(ShadowStabilityTest, LightExactlyAlongAVolumeAxis) {
    ShadowCase c;
    c.volume = generateVolume("torus", glm::ivec3(24), VoxelType::UInt8);
    for (const char* l : {"type=directional;position=0 0 1", "type=directional;position=0 -1 0",
                          "type=point;position=0 0 3"}) {
        c.light = l;
        c.maxRmse = 0.026;  // measured at most 0.0087 (shadow map)
        checkAll(c);
    }
}

// Opacity 1 everywhere the data is non-zero: every shadow ray is blocked at once.
TEST_F(ShadowStabilityTest, FullyOpaqueTransferFunction) {
    ShadowCase c;
    c.volume = generateVolume("sphere", glm::ivec3(20), VoxelType::UInt8);
    c.tf = "0 0 0 0 0; 0.2 0 0 0 0; 0.21 1 0.8 0.6 1; 1 1 0.8 0.6 1";
    c.maxRmse = 0.02;  // measured at most 0.0068 (shadow volume)
    checkAll(c);
}

// Opacity 0 everywhere: nothing to see and nothing to shadow; the background exactly.
TEST_F(ShadowStabilityTest, FullyTransparentTransferFunction) {
    ShadowCase c;
    c.volume = generateVolume("sphere", glm::ivec3(16), VoxelType::UInt8);
    c.tf = "0 1 1 1 0; 1 1 1 1 0";
    c.expectContent = false;
    c.maxRmse = 1e-6;
    checkAll(c);
}

// Error bound 0: the compression keeps every sample that is not on a line with its
// neighbours; the layers cap it, so it terminates and overflows instead of looping. With one
// layer every texel keeps only the ray's final point (a step at the box exit: unshadowed
// inside), hence the large error; measured 0.059, 0.015, 0.0099 for 1, 2, 64 layers.
TEST_F(ShadowStabilityTest, DeepShadowMapErrorBoundZero) {
    ShadowCase c;
    c.volume = cornell(24);
    c.tf = cornellTF();
    c.camera = "eye=0.3 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38";
    c.light = "type=point;position=-0.2 0.7 0.4";
    c.dsmErrorBound = 0.0f;
    for (auto [layers, bound] : {std::pair{1, 0.18}, {2, 0.045}, {64, 0.03}}) {
        c.dsmLayers = layers;
        c.maxRmse = bound;
        check(c, "deepShadowMap");
    }
}

// Maps of 1, 2 and 3 texels per side (and a 1-cell shadow volume): coarse but finite.
// Measured at most 0.195.
TEST_F(ShadowStabilityTest, ShadowMapsSmallerThanFourByFour) {
    ShadowCase c;
    c.volume = cornell(16);
    c.tf = cornellTF();
    c.camera = "eye=0.3 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38";
    c.light = "type=point;position=-0.2 0.7 0.4";
    c.maxRmse = 0.3;
    for (int res : {1, 2, 3}) {
        c.mapResolution = res;
        check(c, "shadowMap");
        check(c, "deepShadowMap");
    }
    c.volumeResolution = 1;
    check(c, "shadowVolume");
}
