// Procedural volumes: analytic values at known points, gradients against finite differences,
// sampling and storage scaling, validation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "core/io/volumeio.h"

namespace lucent {
namespace {

TEST(ProceduralShapes, ListsAllShapes) {
    EXPECT_EQ(proceduralShapes(),
              (std::vector<std::string>{"sphere", "torus", "marschner-lobb", "cube-in-cube", "cornell",
                                        "glass-cornell"}));
}

// The ray tracer's glass box: no wall value lies between the air's 0.6 and the sphere's 1,
// and the sphere's smooth edge puts the iso value 0.8 on its radius (0.2 about (0.6 0.25 0.45)).
TEST(ProceduralValues, GlassCornell) {
    EXPECT_EQ(proceduralValue("glass-cornell", {0.5, 0.6, 0.8}), 0.6);   // air
    EXPECT_EQ(proceduralValue("glass-cornell", {0.6, 0.25, 0.45}), 1.0); // sphere centre
    EXPECT_EQ(proceduralValue("glass-cornell", {0.02, 0.5, 0.5}), 0.1);  // left wall
    EXPECT_EQ(proceduralValue("glass-cornell", {0.98, 0.5, 0.5}), 0.25); // right wall
    EXPECT_EQ(proceduralValue("glass-cornell", {0.5, 0.98, 0.5}), 0.4);  // ceiling
    EXPECT_NEAR(proceduralValue("glass-cornell", {0.8, 0.25, 0.45}), 0.8, 1e-12);
    for (double x = 0.0; x <= 1.0; x += 0.01)
        for (double y = 0.0; y <= 1.0; y += 0.05) {
            double v = proceduralValue("glass-cornell", {x, y, 0.45});
            EXPECT_TRUE(v <= 0.4 || v >= 0.6) << x << " " << y << ": " << v;
        }
}

TEST(ProceduralShapes, UnknownShapeListsAllowed) {
    try {
        proceduralValue("teapot", glm::dvec3(0.5));
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("'teapot'"), std::string::npos) << m;
        EXPECT_NE(m.find("sphere, torus, marschner-lobb, cube-in-cube, cornell"), std::string::npos) << m;
    }
    EXPECT_THROW(generateVolume("teapot", {4, 4, 4}), std::invalid_argument);
    EXPECT_THROW(proceduralGradient("teapot", glm::dvec3(0.5)), std::invalid_argument);
}

TEST(ProceduralShapes, DimsValidated) {
    EXPECT_THROW(generateVolume("sphere", {0, 4, 4}), std::invalid_argument);
    EXPECT_THROW(generateVolume("sphere", {4, -2, 4}), std::invalid_argument);
    EXPECT_THROW(generateVolume("sphere", {4, 4, 4097}), std::invalid_argument);
    EXPECT_NO_THROW(generateVolume("sphere", {1, 1, 1}));
}

TEST(ProceduralValues, Sphere) {
    EXPECT_DOUBLE_EQ(proceduralValue("sphere", glm::dvec3(0.5)), 1.0);
    EXPECT_DOUBLE_EQ(proceduralValue("sphere", {0.55, 0.5, 0.5}), 1.0);  // inside r = 0.1
    EXPECT_NEAR(proceduralValue("sphere", {0.8, 0.5, 0.5}), 0.5, 1e-12);  // iso surface at r = 0.3
    EXPECT_NEAR(proceduralValue("sphere", {0.5, 0.5 - 0.3 / std::sqrt(2.0), 0.5 + 0.3 / std::sqrt(2.0)}), 0.5, 1e-12);
    EXPECT_DOUBLE_EQ(proceduralValue("sphere", {1.0, 0.5, 0.5}), 0.0);
    EXPECT_DOUBLE_EQ(proceduralValue("sphere", {0.0, 0.0, 0.0}), 0.0);
    // smootherstep at t = 0.25 (r = 0.2): 1 - (6/1024 - 15/256 + 10/64).
    EXPECT_NEAR(proceduralValue("sphere", {0.5, 0.7, 0.5}), 1.0 - 0.103515625, 1e-12);
}

TEST(ProceduralValues, Torus) {
    EXPECT_DOUBLE_EQ(proceduralValue("torus", {0.8, 0.5, 0.5}), 1.0);    // on the core circle
    EXPECT_DOUBLE_EQ(proceduralValue("torus", {0.5, 0.2, 0.5}), 1.0);
    EXPECT_NEAR(proceduralValue("torus", {0.92, 0.5, 0.5}), 0.5, 1e-12);  // minor radius 0.12
    EXPECT_NEAR(proceduralValue("torus", {0.8, 0.5, 0.62}), 0.5, 1e-12);
    EXPECT_DOUBLE_EQ(proceduralValue("torus", glm::dvec3(0.5)), 0.0);    // hole
}

TEST(ProceduralValues, MarschnerLobb) {
    // x = 2p - 1 = (0,0,-1): (1 + 1 + 0.25 * (1 + cos(12 pi))) / 2.5 = 1.
    EXPECT_NEAR(proceduralValue("marschner-lobb", {0.5, 0.5, 0.0}), 1.0, 1e-12);
    // (0,0,1): (1 - 1 + 0.5) / 2.5 = 0.2.
    EXPECT_NEAR(proceduralValue("marschner-lobb", {0.5, 0.5, 1.0}), 0.2, 1e-12);
    // (1,0,0): r = 1, rho_r = cos(0) = 1: (1 + 0.5) / 2.5 = 0.6.
    EXPECT_NEAR(proceduralValue("marschner-lobb", {1.0, 0.5, 0.5}), 0.6, 1e-12);
    // Direct formula at an arbitrary point.
    const double pi = std::numbers::pi;
    glm::dvec3 p(0.31, 0.77, 0.42), x = 2.0 * p - 1.0;
    double r = std::sqrt(x.x * x.x + x.y * x.y);
    double expect = (1 - std::sin(pi * x.z / 2) + 0.25 * (1 + std::cos(2 * pi * 6 * std::cos(pi * r / 2)))) / 2.5;
    EXPECT_NEAR(proceduralValue("marschner-lobb", p), expect, 1e-14);
}

void expectGradientMatchesDifferences(const std::string& shape, double tol) {
    std::mt19937 rng(1234);
    std::uniform_real_distribution<double> u(0.02, 0.98);
    const double h = 1e-6;
    for (int n = 0; n < 500; ++n) {
        glm::dvec3 p(u(rng), u(rng), u(rng));
        glm::dvec3 g = proceduralGradient(shape, p);
        for (int a = 0; a < 3; ++a) {
            glm::dvec3 d(0.0);
            d[a] = h;
            double fd = (proceduralValue(shape, p + d) - proceduralValue(shape, p - d)) / (2 * h);
            ASSERT_NEAR(g[a], fd, tol) << shape << " axis " << a << " at " << p.x << "," << p.y << "," << p.z;
        }
    }
}

TEST(ProceduralGradient, MarschnerLobbMatchesFiniteDifferences) {
    expectGradientMatchesDifferences("marschner-lobb", 1e-6);
    // On the z axis (r = 0) the radial part vanishes, leaving d/dz.
    glm::dvec3 g = proceduralGradient("marschner-lobb", {0.5, 0.5, 0.5});
    EXPECT_DOUBLE_EQ(g.x, 0.0);
    EXPECT_DOUBLE_EQ(g.y, 0.0);
    EXPECT_NEAR(g.z, -2.0 * (std::numbers::pi / 2.0) / 2.5, 1e-12);
}

TEST(ProceduralGradient, SphereAndTorusMatchFiniteDifferences) {
    expectGradientMatchesDifferences("sphere", 1e-6);
    expectGradientMatchesDifferences("torus", 1e-6);
    glm::dvec3 g = proceduralGradient("sphere", {0.8, 0.5, 0.5});
    EXPECT_LT(g.x, 0.0);  // points inward, towards higher values
    EXPECT_DOUBLE_EQ(g.y, 0.0);
}

TEST(ProceduralGradient, BinaryShapesHaveZeroGradient) {
    EXPECT_EQ(proceduralGradient("cube-in-cube", {0.2, 0.3, 0.4}), glm::dvec3(0.0));
    EXPECT_EQ(proceduralGradient("cornell", {0.02, 0.3, 0.4}), glm::dvec3(0.0));
}

TEST(ProceduralValues, CubeInCubeIsHollowAndBinary) {
    EXPECT_EQ(proceduralValue("cube-in-cube", glm::dvec3(0.5)), 0.0);
    EXPECT_EQ(proceduralValue("cube-in-cube", {0.5, 0.5, 0.22}), 1.0);  // |q| = 0.28
    EXPECT_EQ(proceduralValue("cube-in-cube", {0.5, 0.5, 0.1}), 0.0);   // outside 0.35
    EXPECT_EQ(proceduralValue("cube-in-cube", {0.5, 0.5, 0.4}), 0.0);   // hollow inside 0.2

    auto v = generateVolume("cube-in-cube", {20, 20, 20}, VoxelType::UInt8);
    std::set<int> values;
    for (std::size_t i = 0; i < v->voxelCount(); ++i) values.insert(v->as<std::uint8_t>()[i]);
    EXPECT_EQ(values, (std::set<int>{0, 255}));
    // Voxel centres at (i + 0.5)/20: i = 3 is at |q| = 0.325 (shell), i = 7 at 0.125 (hollow).
    EXPECT_EQ(v->voxel(3, 10, 10), 255.0);
    EXPECT_EQ(v->voxel(7, 10, 10), 0.0);
    EXPECT_EQ(v->voxel(0, 10, 10), 0.0);
}

TEST(ProceduralValues, CornellLevels) {
    EXPECT_EQ(proceduralValue("cornell", {0.02, 0.5, 0.5}), 0.25);  // left wall
    EXPECT_EQ(proceduralValue("cornell", {0.98, 0.5, 0.5}), 0.5);   // right wall
    EXPECT_EQ(proceduralValue("cornell", {0.5, 0.02, 0.9}), 0.75);  // floor
    EXPECT_EQ(proceduralValue("cornell", {0.5, 0.98, 0.9}), 0.75);  // ceiling
    EXPECT_EQ(proceduralValue("cornell", {0.3, 0.7, 0.02}), 0.75);  // back wall
    EXPECT_EQ(proceduralValue("cornell", {0.3, 0.7, 0.99}), 0.0);   // open front
    EXPECT_EQ(proceduralValue("cornell", {0.6, 0.25, 0.45}), 1.0);  // sphere
    EXPECT_EQ(proceduralValue("cornell", {0.3, 0.7, 0.5}), 0.0);    // air
}

TEST(ProceduralSampling, StoredValuesMatchFunctionPerType) {
    const glm::ivec3 dims(7, 5, 6);
    for (VoxelType t : {VoxelType::UInt8, VoxelType::UInt16, VoxelType::Int16, VoxelType::Float32}) {
        auto v = generateVolume("marschner-lobb", dims, t);
        ASSERT_EQ(v->type(), t);
        ASSERT_EQ(v->dims(), dims);
        double scale = t == VoxelType::UInt8 ? 255.0 : t == VoxelType::UInt16 ? 65535.0
                     : t == VoxelType::Int16 ? 32767.0 : 1.0;
        for (int k = 0; k < dims.z; ++k)
            for (int j = 0; j < dims.y; ++j)
                for (int i = 0; i < dims.x; ++i) {
                    glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) / glm::dvec3(dims);
                    double f = proceduralValue("marschner-lobb", p);
                    double expect = t == VoxelType::Float32 ? double(float(f)) : std::round(f * scale);
                    ASSERT_EQ(v->voxel(i, j, k), expect) << voxelTypeName(t) << " " << i << "," << j << "," << k;
                }
    }
}

TEST(ProceduralSampling, LargeVolumeUsesAllSlicesAndSource) {
    // Big enough to take the threaded path; every slice must be filled identically.
    auto v = generateVolume("sphere", {128, 128, 96}, VoxelType::UInt8);
    EXPECT_EQ(v->source(), "procedural sphere 128x128x96");
    EXPECT_EQ(v->spacing(), glm::vec3(1.0f));
    for (int k : {0, 31, 47, 48, 95}) {
        glm::dvec3 p = (glm::dvec3(64, 64, k) + 0.5) / glm::dvec3(128, 128, 96);
        EXPECT_EQ(v->voxel(64, 64, k), std::round(proceduralValue("sphere", p) * 255.0)) << k;
    }
    EXPECT_EQ(v->voxel(64, 64, 48), 255.0);
    EXPECT_EQ(v->voxel(0, 0, 0), 0.0);
}

}  // namespace
}  // namespace lucent
