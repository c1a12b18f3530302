// The interactive-quality controller: the scale that keeps a frame within its budget.
#include <gtest/gtest.h>

#include <cmath>

#include "core/adaptiveresolution.h"
#include "core/error.h"

using namespace lucent;

TEST(AdaptiveResolution, ScalesByTheSquareRootOfTheTimeRatio) {
    AdaptiveResolution a(100.0, 0.25);
    EXPECT_EQ(a.scale(), 1.0);
    // 400 ms at full size: a quarter of the pixels takes 100 ms, half the width and height.
    EXPECT_DOUBLE_EQ(a.update(400.0), 0.5);
    // Within 15 % of the budget: kept, no flicker between two sizes.
    EXPECT_DOUBLE_EQ(a.update(110.0), 0.5);
    EXPECT_DOUBLE_EQ(a.update(90.0), 0.5);
    // Much faster than the budget: back up, never above full size.
    EXPECT_DOUBLE_EQ(a.update(20.0), 1.0);
    // Slower: down to the step below the ideal (0.5 sqrt(100 / 130) = 0.4385 -> 7/16).
    EXPECT_DOUBLE_EQ(a.update(400.0), 0.5);
    EXPECT_DOUBLE_EQ(a.update(130.0), 0.4375);
}

// The frame's own scale is what the time was measured at, whatever scale() says (the
// controller may have rendered a full frame meanwhile).
TEST(AdaptiveResolution, PredictsFromTheScaleTheFrameRenderedAt) {
    AdaptiveResolution a(100.0, 0.25);
    EXPECT_DOUBLE_EQ(a.update(400.0), 0.5);
    EXPECT_DOUBLE_EQ(a.update(100.0, 1.0), 1.0) << "within the band at full size";
    EXPECT_DOUBLE_EQ(a.update(25.0, 0.5), 1.0);
    EXPECT_DOUBLE_EQ(a.update(1600.0, 1.0), 0.25);
    EXPECT_DOUBLE_EQ(a.update(10.0, 0.0), 0.25) << "no such scale: ignored";
}

TEST(AdaptiveResolution, StaysWithinItsLimitsAndIgnoresBadTimes) {
    AdaptiveResolution a(50.0, 0.3);
    EXPECT_DOUBLE_EQ(a.minScale(), 0.3125) << "rounded up to a step of 1/16";
    EXPECT_DOUBLE_EQ(a.update(1e9), 0.3125);
    EXPECT_DOUBLE_EQ(a.update(std::nan("")), 0.3125);
    EXPECT_DOUBLE_EQ(a.update(-1.0), 0.3125);
    EXPECT_DOUBLE_EQ(a.update(0.0), 1.0);
    for (double s = 1.0; s > 0.2; s = a.update(1e9)) {
        EXPECT_EQ(std::fmod(s * 16.0, 1.0), 0.0) << s;
        if (s == a.minScale()) break;
    }
    EXPECT_THROW(AdaptiveResolution(0.0), ValueError);
    EXPECT_THROW(AdaptiveResolution(std::nan("")), ValueError);
    EXPECT_THROW(AdaptiveResolution(100.0, 0.0), ValueError);
    EXPECT_THROW(AdaptiveResolution(100.0, 1.5), ValueError);
}
