#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/image/metrics.h"

using namespace lucent;

namespace {
Image noise(int w, int h, unsigned seed) {
    Image img(w, h, 4);
    unsigned s = seed;
    for (float& v : img.pixels) {
        s = s * 1664525u + 1013904223u;
        v = float(s >> 8) / float(1u << 24);
    }
    return img;
}
}  // namespace

TEST(MetricsTest, IdenticalImages) {
    Image a = noise(20, 10, 1);
    ImageMetrics m = compareImages(a, a);
    EXPECT_EQ(m.rmse, 0.0);
    EXPECT_TRUE(std::isinf(m.psnr));
    EXPECT_NEAR(m.ssim, 1.0, 1e-12);
    EXPECT_EQ(m.maxAbs, 0.0);
    EXPECT_EQ(m.nanPixels, 0u);
    EXPECT_EQ(m.pixels, 200u);
}

TEST(MetricsTest, ConstantOffsetHasClosedForms) {
    Image a = noise(16, 16, 2);
    Image b = a;
    for (float& v : b.pixels) v += 0.125f;
    ImageMetrics m = compareImages(a, b);
    // Sums above 1 round to float's 2^-23 spacing: half of it bounds the deviation.
    const double ulp = std::ldexp(1.0, -24);
    EXPECT_NEAR(m.rmse, 0.125, ulp);
    EXPECT_NEAR(m.psnr, 20.0 * std::log10(8.0), 1e-5);
    EXPECT_NEAR(m.maxAbs, 0.125, ulp);
    // A shift changes only the luminance term of SSIM: below 1, but structure is intact.
    EXPECT_LT(m.ssim, 1.0);
    EXPECT_GT(m.ssim, 0.5);
}

TEST(MetricsTest, StructureLossLowersSsimMoreThanAShift) {
    Image a = noise(32, 32, 3);
    Image shifted = a;
    for (float& v : shifted.pixels) v += 0.05f;
    Image other = noise(32, 32, 99);
    EXPECT_GT(compareImages(a, shifted).ssim, compareImages(a, other).ssim + 0.3);
}

TEST(MetricsTest, NonFinitePixelsAreCountedAndLeftOut) {
    Image a(4, 4, 4), b(4, 4, 4);
    b.at(1, 1, 2) = std::nanf("");
    a.at(2, 3, 0) = INFINITY;
    b.at(0, 0, 0) = 0.5f;
    ImageMetrics m = compareImages(a, b);
    EXPECT_EQ(m.nanPixels, 2u);
    EXPECT_NEAR(m.maxAbs, 0.5, 1e-12);
    EXPECT_NEAR(m.rmse, std::sqrt(0.25 / (14 * 4)), 1e-12);
    EXPECT_TRUE(std::isfinite(m.ssim));
    Image heat = errorHeatmap(a, b);
    EXPECT_EQ(heat.at(1, 1, 1), 1.0f);  // green marks non-finite
    EXPECT_EQ(heat.at(1, 1, 0), 0.0f);
    EXPECT_EQ(heat.at(0, 0, 0), 1.0f);  // the largest error is white
    EXPECT_EQ(heat.at(3, 0, 0), 0.0f);  // no error is black
}

TEST(MetricsTest, SizeMismatchIsAnError) {
    EXPECT_THROW(compareImages(Image(4, 4, 4), Image(4, 5, 4)), Error);
    EXPECT_THROW(compareImages(Image(4, 4, 4), Image(4, 4, 3)), Error);
}
