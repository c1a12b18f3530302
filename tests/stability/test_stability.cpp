// Stiff and extreme cases (issue: local illumination). Each renders the same scene with the GPU
// Raycaster and the double-precision ReferenceRaycaster and asserts: no NaN or Inf pixel in
// either, no GL error, and RMSE against the reference under the bound stated with the case
// (about three times what was measured on llvmpipe, printed by each case). Add a case whenever a
// bug is found.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/error.h"
#include "core/image/metrics.h"
#include "core/io/volumeio.h"
#include "processors/referenceraycaster.h"
#include "tests/e2e/testscene.h"

using namespace lucent;
using namespace lucent::test;

namespace {

struct Case {
    std::shared_ptr<Volume> volume;
    std::string tf = "0 0 0 0 0; 0.3 0 0 0 0; 0.6 1 0.6 0.3 0.5; 1 1 1 1 1";
    std::string camera = "eye=2.2 1.6 3.4;center=0 0 0;up=0 1 0;fovy=35";
    std::string light = "type=point;position=2 3 4";
    bool phong = true;
    float samplingRate = 4.0f;
    float shininess = 20.0f;
    std::string gradient = "central";
    glm::ivec2 size{32, 32};
    double maxRmse = 0.02;
    bool expectContent = true;  // the reference image must not be uniform
};

class StabilityTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { ::setenv("LUCENT_NO_REFERENCE_CACHE", "1", 1); }

    /// Renders the case both ways and checks the invariants; returns the RMSE.
    double check(const Case& c) {
        auto feed = std::make_unique<VolumeFeed>();
        feed->volume = c.volume;
        Scene s(std::move(feed));
        auto& ref = add<ReferenceRaycaster>(*s.net, "reference");
        auto& refGrab = add<ImageGrab>(*s.net, "refGrab");
        s.net->connect(*s.source->outport("volume"), ref.volume);
        s.net->connect(s.tf->tf, ref.tf);
        s.net->connect(ref.image, refGrab.in);
        s.net->setImageSize(c.size);
        s.tf->keys.fromString(c.tf);
        s.eep->camera.fromString(c.camera);
        s.rc->samplingRate.set(c.samplingRate);
        s.rc->ertThreshold.set(1.0f);
        s.rc->shading.set(c.phong ? "phong" : "none");
        s.rc->shininess.set(c.shininess);
        s.rc->gradient.set(c.gradient);
        s.rc->light.fromString(c.light);
        // The reference takes every value the raycaster has, by property id.
        for (Property* p : s.rc->properties())
            if (Property* q = ref.property(p->id())) q->setFrom(*p);
        ref.referenceRate.set(16.0f);
        // Same model on both sides: the reference differentiates the same trilinear field
        // (central differences in double), so what is measured is numerics, not the
        // estimator's quality (that is the gradient sweep's job).
        ref.referenceGradient.set("central");
        auto rep = s.ev->evaluate();
        EXPECT_TRUE(rep.ok()) << (rep.errors.empty() ? "" : rep.errors.front());
        const Image& gpu = s.grab->image;
        const Image& cpu = refGrab.image;
        EXPECT_EQ(gpu.width, c.size.x);
        for (float v : gpu.pixels) EXPECT_TRUE(std::isfinite(v)) << "GPU pixel not finite";
        for (float v : cpu.pixels) EXPECT_TRUE(std::isfinite(v)) << "reference pixel not finite";
        if (c.expectContent) {
            float lo = 1e9f, hi = -1e9f;
            for (std::size_t i = 0; i < cpu.pixels.size(); i += 4) {
                lo = std::min(lo, cpu.pixels[i]);
                hi = std::max(hi, cpu.pixels[i]);
            }
            EXPECT_GT(hi - lo, 0.02f) << "the case shows nothing: it would test nothing";
        }
        ImageMetrics m = compareImages(gpu, cpu);
        EXPECT_EQ(m.nanPixels, 0u);
        EXPECT_LE(m.rmse, c.maxRmse);
        std::printf("  rmse vs reference %.5f (bound %.4g), max %.4f\n", m.rmse, c.maxRmse,
                    m.maxAbs);
        return m.rmse;
    }

    static std::shared_ptr<Volume> procedural(const std::string& shape, int n,
                                              VoxelType t = VoxelType::UInt8) {
        return generateVolume(shape, glm::ivec3(n), t);
    }
};

}  // namespace

TEST_F(StabilityTest, ConstantVolumeHasOnlyZeroGradients) {
    Case c;
    c.volume = std::make_shared<Volume>(glm::ivec3(12), VoxelType::UInt8);
    std::fill_n(c.volume->as<std::uint8_t>(), c.volume->voxelCount(), 150);
    c.tf = "0 0.8 0.6 0.4 0.05; 1 0.8 0.6 0.4 0.05";
    for (const char* g : {"forward", "central", "sobel", "filteredSobel"}) {
        c.gradient = g;
        c.maxRmse = 1e-4;
        check(c);
    }
}

TEST_F(StabilityTest, BinaryVolume) {
    Case c;
    c.volume = procedural("cube-in-cube", 24);
    c.maxRmse = 0.008;
    check(c);
}

TEST_F(StabilityTest, SingleVoxelAndTwoCubedVolumes) {
    for (int n : {1, 2}) {
        Case c;
        c.volume = std::make_shared<Volume>(glm::ivec3(n), VoxelType::UInt8);
        for (std::size_t i = 0; i < c.volume->voxelCount(); ++i)
            c.volume->as<std::uint8_t>()[i] = std::uint8_t(100 + 50 * i);
        c.tf = "0 0 0 0 0; 0.3 1 0.5 0.2 0.4; 1 1 1 1 0.8";
        c.maxRmse = 0.006;
        check(c);
    }
}

TEST_F(StabilityTest, AnisotropicSpacing) {
    Case c;
    c.volume = procedural("sphere", 20);
    c.volume->setSpacing({0.1f, 1.0f, 10.0f});
    c.maxRmse = 2e-4;
    check(c);
}

TEST_F(StabilityTest, NaNAndInfVoxelsInFloatData) {
    Case c;
    c.volume = procedural("sphere", 16, VoxelType::Float32);
    float* v = c.volume->as<float>();
    for (std::size_t i = 0; i < c.volume->voxelCount(); i += 7) v[i] = std::nanf("");
    for (std::size_t i = 3; i < c.volume->voxelCount(); i += 11) v[i] = INFINITY;
    c.volume->setDataRange({0.0, 1.0});
    c.volume->setProceduralShape("");  // no longer the analytic sphere: holes have gradients
    c.maxRmse = 0.005;
    check(c);
}

TEST_F(StabilityTest, FullRangeUInt16AndInt16) {
    for (VoxelType t : {VoxelType::UInt16, VoxelType::Int16}) {
        Case c;
        c.volume = std::make_shared<Volume>(glm::ivec3(10), t);
        for (int k = 0; k < 10; ++k)
            for (int j = 0; j < 10; ++j)
                for (int i = 0; i < 10; ++i)
                    c.volume->setVoxel(
                        i, j, k,
                        t == VoxelType::UInt16 ? (i % 2 ? 65535 : 0) : (i % 2 ? 32767 : -32768));
        c.tf = "0 0 0 0 0; 0.5 1 0.5 0 0.3; 1 1 1 1 0.9";
        check(c);
    }
}

TEST_F(StabilityTest, OpaqueTransferFunctionWithSamplingRate16) {
    Case c;
    c.volume = procedural("sphere", 20);
    c.tf = "0 0 0 0 0; 0.45 0 0 0 0; 0.5 1 0.7 0.4 1; 1 1 0.7 0.4 1";
    c.samplingRate = 16.0f;
    c.maxRmse = 0.004;
    check(c);
}

TEST_F(StabilityTest, SamplingRate005) {
    Case c;
    c.volume = procedural("sphere", 20);
    c.samplingRate = 0.05f;
    c.phong = false;
    c.maxRmse = 0.25;  // one or two samples per ray: finite, but far from converged
    check(c);
}

TEST_F(StabilityTest, CameraInsideTheVolume) {
    Case c;
    c.volume = procedural("torus", 24);
    // In the hole of the torus, looking at the inside of the ring. (Not inside the dense tube:
    // at the field's maximum the gradient vanishes and its direction is ill-conditioned, so
    // GPU texture filtering's 8-bit sub-texel weights alone turn the normals.)
    c.camera = "eye=0 0 0.05;center=1 0 0.05;up=0 0 1;fovy=70";
    c.maxRmse = 0.009;
    check(c);
}

TEST_F(StabilityTest, LightInsideTheVolumeAndOnASample) {
    Case c;
    c.volume = procedural("sphere", 20);
    c.light = "type=point;position=0 0 0;attenuation=1 0.5 0.25";
    c.maxRmse = 0.003;
    check(c);
}

TEST_F(StabilityTest, AllZeroAttenuationIsRefused) {
    Raycaster rc;
    EXPECT_THROW(rc.light.fromString("attenuation=0 0 0"), ValueError);
    ReferenceRaycaster ref;
    EXPECT_THROW(ref.light.fromString("attenuation=0 0 0"), ValueError);
}

TEST_F(StabilityTest, ShininessZeroAndThousand) {
    for (float s : {0.0f, 1000.0f}) {
        Case c;
        c.volume = procedural("sphere", 20);
        c.shininess = s;
        c.maxRmse = 1.2e-3;
        check(c);
    }
}

TEST_F(StabilityTest, RaysParallelToTheFaces) {
    Case c;
    c.volume = procedural("cube-in-cube", 16);
    c.camera = "eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=2";
    c.maxRmse = 0.017;
    check(c);
}
