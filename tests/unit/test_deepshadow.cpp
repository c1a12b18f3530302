// The CPU mirror of the deep shadow map compression (core/deepshadow.h) against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/deepshadow.h"

using namespace lucent;

namespace {

using Points = std::vector<DeepShadowPoint>;

/// A random monotone transmittance: n steps of random length, each absorbing with a random
/// opacity, about a third of them empty.
Points randomFunction(std::mt19937& rng, int n) {
    std::uniform_real_distribution<double> step(0.05, 1.0), opacity(0.0, 1.0);
    Points s{{0.5, 1.0}};
    double T = 1.0;
    for (int i = 0; i < n; ++i) {
        double a = opacity(rng);
        if (a < 0.35) a = 0.0;
        T *= std::pow(1.0 - a * a, 0.7);
        s.push_back({s.back().depth + step(rng), T});
    }
    return s;
}

void expectWellFormed(const Points& p) {
    for (std::size_t k = 0; k < p.size(); ++k) {
        EXPECT_GE(p[k].T, 0.0);
        EXPECT_LE(p[k].T, 1.0);
        if (k > 0) EXPECT_GT(p[k].depth, p[k - 1].depth) << "point " << k;
    }
}

}  // namespace

TEST(DeepShadowSampling, ConstantOpacityGivesAGeometricSequence) {
    Points s = sampleTransmittance(2.0, 12.0, 1.0, 1.0, [](double) { return 0.2; });
    ASSERT_EQ(s.size(), 11u);
    for (int i = 0; i <= 10; ++i) {
        EXPECT_DOUBLE_EQ(s[i].depth, 2.0 + i);
        EXPECT_NEAR(s[i].T, std::pow(0.8, i), 1e-15);
    }
    // Half-voxel steps at rate 2: the same T at whole voxels (opacity is per voxel length).
    Points fine = sampleTransmittance(2.0, 12.0, 1.0, 2.0, [](double) { return 0.2; });
    ASSERT_EQ(fine.size(), 21u);
    EXPECT_NEAR(fine[20].T, std::pow(0.8, 10), 1e-14);
    // The opacity is taken at each step's midpoint.
    Points mid =
        sampleTransmittance(0.0, 2.0, 1.0, 1.0, [](double d) { return d < 1.0 ? 0.5 : 0.0; });
    ASSERT_EQ(mid.size(), 3u);
    EXPECT_DOUBLE_EQ(mid[1].T, 0.5);
    EXPECT_DOUBLE_EQ(mid[2].T, 0.5);
}

// Whole steps (DSM_FIXED_STEP): 10.5 voxels at rate 1 are ten steps of one voxel and a
// partial one of half a voxel up to the exit, its opacity taken at its own midpoint; at rate 2
// the same ray is 21 whole steps, and at rate 1/2 five of two voxels and one of half a voxel.
TEST(DeepShadowSampling, WholeStepsEndInOnePartialStep) {
    Points s = sampleTransmittance(2.0, 12.5, 1.0, 1.0, [](double) { return 0.2; }, 0);
    ASSERT_EQ(s.size(), 12u);
    for (int i = 0; i <= 10; ++i) {
        EXPECT_DOUBLE_EQ(s[i].depth, 2.0 + i);
        EXPECT_NEAR(s[i].T, std::pow(0.8, i), 1e-15);
    }
    EXPECT_DOUBLE_EQ(s[11].depth, 12.5);
    EXPECT_NEAR(s[11].T, std::pow(0.8, 10.5), 1e-15);
    Points fine = sampleTransmittance(2.0, 12.5, 1.0, 2.0, [](double) { return 0.2; }, 1);
    ASSERT_EQ(fine.size(), 22u);
    EXPECT_DOUBLE_EQ(fine[21].depth, 12.5);
    EXPECT_NEAR(fine[21].T, std::pow(0.8, 10.5), 1e-14);
    Points coarse = sampleTransmittance(2.0, 12.5, 1.0, 0.5, [](double) { return 0.2; }, -1);
    ASSERT_EQ(coarse.size(), 7u);
    EXPECT_DOUBLE_EQ(coarse[5].depth, 12.0);
    EXPECT_NEAR(coarse[6].T, std::pow(0.8, 10.5), 1e-14);
    // Opacity only in the last half voxel: the partial step samples it at depth 12.25.
    Points mid = sampleTransmittance(2.0, 12.5, 1.0, 1.0,
                                     [](double d) { return d > 12.2 && d < 12.3 ? 0.5 : 0.0; }, 0);
    ASSERT_EQ(mid.size(), 12u);
    EXPECT_DOUBLE_EQ(mid[10].T, 1.0);
    EXPECT_NEAR(mid[11].T, std::sqrt(0.5), 1e-15);
    // Shorter than a step: only the partial one, of 0.4 voxels.
    Points brief = sampleTransmittance(2.0, 2.4, 1.0, 1.0, [](double) { return 0.2; }, 0);
    ASSERT_EQ(brief.size(), 2u);
    EXPECT_DOUBLE_EQ(brief[1].depth, 2.4);
    EXPECT_NEAR(brief[1].T, std::pow(0.8, 0.4), 1e-15);
    // A ray of no length has only its entry.
    EXPECT_EQ(sampleTransmittance(2.0, 2.0, 1.0, 1.0, [](double) { return 0.2; }, 0).size(), 1u);
}

TEST(DeepShadowCompression, ALinearFunctionNeedsTwoPoints) {
    // Depths and values exact in binary, so even bound 0 sees the samples on one line.
    Points s;
    for (int j = 0; j <= 40; ++j) s.push_back({1.0 + j * 0.125, 1.0 - j / 64.0});
    for (double bound : {0.01, 0.0}) {
        DeepShadowCompression c = compressTransmittance(s, bound, 16);
        ASSERT_EQ(c.points.size(), 2u) << bound;
        EXPECT_FALSE(c.overflowed);
        EXPECT_EQ(c.pointsNeeded, 2);
        EXPECT_EQ(c.points[0], s.front());
        EXPECT_EQ(c.points[1], s.back());
        EXPECT_EQ(maxDeepShadowError(c.points, s), 0.0);
    }
}

TEST(DeepShadowCompression, AStepNeedsTwoPointsAndEndsFlat) {
    // T = 1 up to depth 5, 0.25 from depth 6: the flat start and the flat end need no points
    // of their own (1 holds before the first point, the last T after the last).
    Points s;
    for (int j = 0; j <= 20; ++j) s.push_back({double(j), j <= 5 ? 1.0 : 0.25});
    DeepShadowCompression c = compressTransmittance(s, 0.01, 16);
    ASSERT_EQ(c.points.size(), 2u);
    EXPECT_EQ(c.points[0], (DeepShadowPoint{5.0, 1.0}));
    EXPECT_EQ(c.points[1], (DeepShadowPoint{6.0, 0.25}));
    EXPECT_EQ(maxDeepShadowError(c.points, s), 0.0);
    EXPECT_EQ(evaluateDeepShadow(c.points, -100.0), 1.0);
    EXPECT_DOUBLE_EQ(evaluateDeepShadow(c.points, 5.5), 0.625);
    EXPECT_EQ(evaluateDeepShadow(c.points, 1e6), 0.25);
}

TEST(DeepShadowCompression, ATransparentRayIsOnePoint) {
    Points s;
    for (int j = 0; j <= 30; ++j) s.push_back({0.1 * j, 1.0});
    for (double bound : {0.01, 0.0}) {
        DeepShadowCompression c = compressTransmittance(s, bound, 1);
        ASSERT_EQ(c.points.size(), 1u);
        EXPECT_FALSE(c.overflowed);
        EXPECT_EQ(c.points[0].T, 1.0);
        EXPECT_EQ(maxDeepShadowError(c.points, s), 0.0);
    }
    EXPECT_TRUE(compressTransmittance({}, 0.01, 4).points.empty());
}

TEST(DeepShadowCompression, HonoursTheBoundOnRandomMonotoneFunctions) {
    std::mt19937 rng(7);
    for (double bound : {0.1, 0.01, 0.001, 0.0001, 0.00005}) {
        int needed = 0;
        for (int trial = 0; trial < 200; ++trial) {
            Points s = randomFunction(rng, 150);
            DeepShadowCompression c = compressTransmittance(s, bound, 1000);
            ASSERT_FALSE(c.overflowed);
            ASSERT_EQ(int(c.points.size()), c.pointsNeeded);
            ASSERT_LE(c.points.size(), s.size());
            expectWellFormed(c.points);
            ASSERT_LE(maxDeepShadowError(c.points, s), bound * (1.0 + 1e-9) + 1e-15)
                << "bound " << bound << ", trial " << trial;
            // The function between the samples is the line between them: the error at the
            // midpoints of the sample intervals is within the bound of the samples' chord.
            for (std::size_t j = 1; j < s.size(); ++j) {
                double d = 0.5 * (s[j - 1].depth + s[j].depth);
                double chord = 0.5 * (s[j - 1].T + s[j].T);
                ASSERT_LE(std::abs(evaluateDeepShadow(c.points, d) - chord), bound + 1e-12);
            }
            needed += c.pointsNeeded;
        }
        std::printf("  bound %g: %.1f points per function of 151 samples\n", bound,
                    needed / 200.0);
    }
}

TEST(DeepShadowCompression, AFunctionBeyondTheLayersKeepsItsStartAndItsEnd) {
    // A staircase: 6 drops, each one sample wide, needs 2 points per drop.
    Points s{{0.0, 1.0}};
    double T = 1.0;
    for (int j = 1; j <= 60; ++j) {
        if (j % 10 == 5) T *= 0.7;
        s.push_back({double(j), T});
    }
    DeepShadowCompression full = compressTransmittance(s, 0.001, 64);
    ASSERT_FALSE(full.overflowed);
    EXPECT_EQ(full.pointsNeeded, 12);
    EXPECT_LE(maxDeepShadowError(full.points, s), 0.001);

    DeepShadowCompression c = compressTransmittance(s, 0.001, 5);
    EXPECT_TRUE(c.overflowed);
    EXPECT_EQ(c.pointsNeeded, 12);
    ASSERT_EQ(c.points.size(), 5u);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(c.points[k], full.points[k]) << k;
    EXPECT_EQ(c.points[4], s.back());
    expectWellFormed(c.points);
    // Exact up to the fourth point and from the end of the ray on; off in between.
    for (const DeepShadowPoint& p : s)
        if (p.depth <= c.points[3].depth)
            EXPECT_NEAR(evaluateDeepShadow(c.points, p.depth), p.T, 0.001);
    EXPECT_EQ(evaluateDeepShadow(c.points, 60.0), s.back().T);
    EXPECT_EQ(evaluateDeepShadow(c.points, 1e9), s.back().T);
    EXPECT_GT(maxDeepShadowError(c.points, s), 0.001);

    // One layer: the final sample alone, a step at the end of the ray.
    DeepShadowCompression one = compressTransmittance(s, 0.001, 1);
    EXPECT_TRUE(one.overflowed);
    ASSERT_EQ(one.points.size(), 1u);
    EXPECT_EQ(one.points[0], s.back());
    EXPECT_TRUE(compressTransmittance(s, 0.001, 0).overflowed);  // counts as 1
}

TEST(DeepShadowCompression, BoundZeroTerminatesAndTheLayersCapIt) {
    std::mt19937 rng(3);
    Points s = randomFunction(rng, 400);
    DeepShadowCompression all = compressTransmittance(s, 0.0, 1000);
    EXPECT_FALSE(all.overflowed);
    EXPECT_LE(all.points.size(), s.size());
    EXPECT_LE(maxDeepShadowError(all.points, s), 1e-15);  // exact but for rounding
    for (double bad : {-1.0, std::nan("")}) {
        DeepShadowCompression c = compressTransmittance(s, bad, 1000);
        EXPECT_EQ(c.points, all.points) << "a bound of " << bad << " counts as 0";
    }
    DeepShadowCompression capped = compressTransmittance(s, 0.0, 16);
    EXPECT_TRUE(capped.overflowed);
    ASSERT_EQ(capped.points.size(), 16u);
    EXPECT_EQ(capped.points.back(), s.back());
}

TEST(DeepShadowLayers, UnusedLayersRepeatTheLastValue) {
    Points p{{1.0, 1.0}, {2.0, 0.5}};
    Points l = deepShadowLayers(p, 4);
    ASSERT_EQ(l.size(), 4u);
    EXPECT_EQ(l[2], (DeepShadowPoint{double(kDeepShadowUnused), 0.5}));
    EXPECT_EQ(l[3], l[2]);
    for (double d : {0.0, 1.0, 1.25, 2.0, 3.0, 1e30})
        EXPECT_EQ(evaluateDeepShadow(l, d), evaluateDeepShadow(p, d)) << d;
    EXPECT_DOUBLE_EQ(evaluateDeepShadow(l, 1.25), 0.875);
    // A missed ray: every layer unused, T = 1 everywhere.
    Points miss = deepShadowLayers({}, 3);
    EXPECT_EQ(miss[0], (DeepShadowPoint{double(kDeepShadowUnused), 1.0}));
    EXPECT_EQ(evaluateDeepShadow(miss, 5.0), 1.0);
    // Points sharing a depth: the later one's value beyond it.
    EXPECT_EQ(evaluateDeepShadow({{1.0, 1.0}, {1.0, 0.3}}, 1.0), 1.0);
    EXPECT_EQ(evaluateDeepShadow({{0.5, 1.0}, {1.0, 0.8}, {1.0, 0.3}}, 1.0), 0.8);
}
