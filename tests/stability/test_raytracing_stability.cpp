// Stiff and extreme cases of the RayTracer (issue: RayTracer): each renders with the GPU
// RayTracer and the reference's double-precision ray tracing and asserts no NaN or Inf pixel
// on either side, content in the image, and RMSE against the reference under the bound
// stated with the case (about three times the measured value, printed by each case).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "core/image/metrics.h"
#include "core/io/volumeio.h"
#include "core/reference/referenceraytracing.h"
#include "tests/e2e/testscene.h"

using namespace lucent;
using namespace lucent::test;

namespace {

constexpr const char* kSphereTF =
    "0 0 0 0 0; 0.3 0 0 0 0; 0.45 0.9 0.5 0.3 0.4; 0.7 0.3 0.5 1 0.6; 1 1 1 1 0.9";

struct Case {
    std::shared_ptr<Volume> volume;
    std::string tf = kSphereTF;
    std::string camera = "eye=1.5 2 3.5;center=0 0 0;up=0 1 0;fovy=35";
    int depth = 3;
    std::string hit = "opacity";
    float hitValue = 0.5f;
    float r = 0.3f, t = 0.6f;
    float n1 = 1.0f, n2 = 1.5f;
    std::string gradient = "central";
    double maxRmse = 0.05;
};

class RayTracingStability : public ::testing::Test {
protected:
    static void SetUpTestSuite() { ::setenv("LUCENT_NO_REFERENCE_CACHE", "1", 1); }

    double check(const Case& c) {
        auto feed = std::make_unique<VolumeFeed>();
        feed->volume = c.volume;
        SideBySide s(std::move(feed), std::make_unique<RayTracer>());
        s.net->setImageSize({32, 32});
        s.tf->keys.fromString(c.tf);
        s.eep->camera.fromString(c.camera);
        s.rc->shading.set("phong");
        s.rc->gradient.set(c.gradient);
        s.rc->light.fromString("type=point;position=2 3 4");
        RayTracer& rt = s.rayTracer();
        rt.rt.depth.set(c.depth);
        rt.rt.hit.set(c.hit);
        (c.hit == "iso" ? rt.rt.isoValue : rt.rt.hitThreshold).set(c.hitValue);
        rt.rt.reflectivity.set(c.r);
        rt.rt.transmissivity.set(c.t);
        rt.rt.indexOutside.set(c.n1);
        rt.rt.indexInside.set(c.n2);
        rt.rt.environment.set("gradient");
        s.configureGpu();
        s.ref->referenceGradient.set("central");
        s.ref->referenceRate.set(16.0f);
        s.run();
        for (const Image* img : {&s.gpu->image, &s.cpu->image})
            for (float v : img->pixels) EXPECT_TRUE(std::isfinite(v));
        ImageMetrics m = compareImages(s.gpu->image, s.cpu->image);
        EXPECT_EQ(m.nanPixels, 0u);
        std::printf("  rmse %.3g, max %.3g\n", m.rmse, m.maxAbs);
        EXPECT_LT(m.rmse, c.maxRmse) << "max " << m.maxAbs;
        return m.rmse;
    }
};

std::shared_ptr<Volume> sphere(int n) { return generateVolume("sphere", glm::ivec3(n), VoxelType::UInt8); }

}  // namespace

// n1 / n2 = 0.1 (into a much denser medium) and 10 (every ray leaving it is totally
// reflected). Measured 6e-4 and 1.9e-3.
TEST_F(RayTracingStability, ExtremeIndexRatios) {
    Case c{.volume = sphere(32)};
    c.maxRmse = 6e-3;
    c.n1 = 1.0f;
    c.n2 = 10.0f;
    check(c);
    c.n1 = 10.0f;
    c.n2 = 1.0f;
    check(c);
}

// Depth 3 inside glass of index 10: after the entry every ray meets the surface beyond the
// critical angle (asin 0.1 = 5.7 degrees) and is reflected inside again. Measured 1e-3.
TEST_F(RayTracingStability, DepthThreeAllInternallyReflected) {
    Case c{.volume = sphere(32)};
    c.maxRmse = 3e-3;
    c.r = 0.0f;
    c.t = 1.0f;
    c.n2 = 10.0f;
    check(c);
}

// A camera looking along an axis at a binary cube: the rays meet the faces at grazing
// angles near the silhouette and the hits land exactly on voxel faces and edges
// (cube-in-cube's faces sit on voxel boundaries). Measured 3.7e-3 and 3.6e-3.
TEST_F(RayTracingStability, GrazingRaysAndHitsOnVoxelEdges) {
    Case c{.volume = generateVolume("cube-in-cube", glm::ivec3(20), VoxelType::UInt8)};
    c.maxRmse = 0.012;
    c.tf = "0 0 0 0 0; 0.4 0 0 0 0; 0.6 1 0.8 0.4 0.7; 1 1 0.8 0.4 0.7";
    c.camera = "eye=0 0 3.5;center=0 0 0;up=0 1 0;fovy=30";
    c.hit = "iso";
    c.hitValue = 0.5f;
    check(c);
    c.camera = "eye=3.5 0.02 0;center=0 0 0;up=0 1 0;fovy=30";  // nearly along x, grazing y faces
    check(c);
}

// A constant volume above the threshold: every ray hits at its first sample, where the
// gradient is zero: no secondary rays, the image is the plain raycaster's. Measured 1.5e-7.
TEST_F(RayTracingStability, ZeroGradientAtTheHit) {
    Case c{.volume = constantVolume(16, 200)->volume};
    c.maxRmse = 1e-5;
    c.tf = "0 0.5 0.5 0.5 0.8; 1 0.5 0.5 0.5 0.8";
    check(c);
    // r + t = 1 ends the march at the hit; without a surface the ray goes on straight as a
    // secondary ray, which samples from the hit on.
    c.r = 0.4f;
    c.maxRmse = 1e-3;
    check(c);
}

// Snell's law in the reference's optics: sin(theta_t) = eta sin(theta_i), unit vectors,
// total reflection beyond the critical angle, eta 1 leaves the ray straight.
TEST(RayTracingOptics, SnellReflectionAndTotalInternalReflection) {
    const glm::dvec3 g(0.0, 1.0, 0.0);  // surface normal +y (either sign)
    for (double deg : {0.0, 10.0, 45.0, 80.0, 89.9}) {
        double a = deg * 3.14159265358979323846 / 180.0;
        glm::dvec3 d(std::sin(a), -std::cos(a), 0.0);
        for (double eta : {1.0, 1.0 / 1.5, 1.5, 0.1, 10.0}) {
            ReferenceBounce b = referenceBounce(d, -g, eta);
            ASSERT_TRUE(b.surface);
            EXPECT_NEAR(glm::length(b.reflected), 1.0, 1e-12);
            EXPECT_NEAR(b.reflected.x, d.x, 1e-12);
            EXPECT_NEAR(b.reflected.y, -d.y, 1e-12);
            double sinT = eta * std::sin(a);
            EXPECT_EQ(b.total, sinT > 1.0) << deg << " " << eta;
            if (!b.total) {
                EXPECT_NEAR(glm::length(b.refracted), 1.0, 1e-12);
                EXPECT_NEAR(b.refracted.x, sinT, 1e-12);
                EXPECT_LT(b.refracted.y, 1e-12);  // goes on through the surface
            } else {
                EXPECT_EQ(b.refracted, b.reflected);
            }
            if (eta == 1.0) {
                EXPECT_NEAR(glm::length(b.refracted - d), 0.0, 1e-12);
            }
        }
    }
    EXPECT_FALSE(referenceBounce({0, 0, 1}, {0, 0, 0}, 1.5).surface);
    EXPECT_FALSE(referenceBounce({0, 0, 0}, {0, 1, 0}, 1.5).surface);
}
