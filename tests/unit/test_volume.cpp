// Volume: storage layout, voxel access, cached statistics, data ranges, texture mapping.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>

#include "core/volume.h"

namespace lucent {
namespace {

TEST(VolumeBasics, TypeNamesAndSizes) {
    EXPECT_STREQ(voxelTypeName(VoxelType::UInt8), "uint8");
    EXPECT_STREQ(voxelTypeName(VoxelType::UInt16), "uint16");
    EXPECT_STREQ(voxelTypeName(VoxelType::Int16), "int16");
    EXPECT_STREQ(voxelTypeName(VoxelType::Float32), "float32");
    EXPECT_EQ(voxelTypeSize(VoxelType::UInt8), 1u);
    EXPECT_EQ(voxelTypeSize(VoxelType::UInt16), 2u);
    EXPECT_EQ(voxelTypeSize(VoxelType::Int16), 2u);
    EXPECT_EQ(voxelTypeSize(VoxelType::Float32), 4u);
}

TEST(VolumeBasics, SizesAndZeroInitialised) {
    Volume v({5, 3, 2}, VoxelType::UInt16, {0.5f, 1.0f, 2.0f});
    EXPECT_EQ(v.dims(), glm::ivec3(5, 3, 2));
    EXPECT_EQ(v.voxelCount(), 30u);
    EXPECT_EQ(v.byteSize(), 60u);
    EXPECT_EQ(v.extent(), glm::vec3(2.5f, 3.0f, 4.0f));
    for (std::size_t i = 0; i < v.voxelCount(); ++i) EXPECT_EQ(v.as<std::uint16_t>()[i], 0);
    EXPECT_FALSE(v.hasTexture());
}

TEST(VolumeBasics, RejectsNonPositiveDims) {
    EXPECT_THROW(Volume({0, 4, 4}, VoxelType::UInt8), std::invalid_argument);
    EXPECT_THROW(Volume({4, -1, 4}, VoxelType::UInt8), std::invalid_argument);
}

TEST(VolumeIndexing, XFastestLayout) {
    Volume v({4, 3, 2}, VoxelType::Float32);
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 4; ++i) v.setVoxel(i, j, k, i + 10 * j + 100 * k);
    const float* f = v.as<float>();
    EXPECT_EQ(f[0], 0.0f);
    EXPECT_EQ(f[1], 1.0f);
    EXPECT_EQ(f[4], 10.0f);           // (0,1,0)
    EXPECT_EQ(f[12], 100.0f);         // (0,0,1)
    EXPECT_EQ(f[3 + 4 * (2 + 3 * 1)], 123.0f);
    EXPECT_EQ(v.voxel(2, 1, 1), 112.0);
}

TEST(VolumeIndexing, IntegerSetVoxelRoundsAndSaturates) {
    Volume u8({4, 1, 1}, VoxelType::UInt8);
    u8.setVoxel(0, 0, 0, 300.0);
    u8.setVoxel(1, 0, 0, -5.0);
    u8.setVoxel(2, 0, 0, 2.5);
    u8.setVoxel(3, 0, 0, 7.4);
    EXPECT_EQ(u8.voxel(0, 0, 0), 255.0);
    EXPECT_EQ(u8.voxel(1, 0, 0), 0.0);
    EXPECT_EQ(u8.voxel(2, 0, 0), 3.0);
    EXPECT_EQ(u8.voxel(3, 0, 0), 7.0);

    Volume s16({2, 1, 1}, VoxelType::Int16);
    s16.setVoxel(0, 0, 0, -40000.0);
    s16.setVoxel(1, 0, 0, -12.6);
    EXPECT_EQ(s16.voxel(0, 0, 0), -32768.0);
    EXPECT_EQ(s16.voxel(1, 0, 0), -13.0);
}

TEST(VolumeStatistics, RangeIgnoresNonFinite) {
    Volume v({3, 2, 1}, VoxelType::Float32);
    float* f = v.as<float>();
    f[0] = 2.0f;
    f[1] = std::numeric_limits<float>::quiet_NaN();
    f[2] = -3.5f;
    f[3] = std::numeric_limits<float>::infinity();
    f[4] = 7.25f;
    f[5] = -std::numeric_limits<float>::infinity();
    EXPECT_EQ(v.valueRange(), glm::dvec2(-3.5, 7.25));
    EXPECT_EQ(v.nonFiniteCount(), 3u);
    EXPECT_EQ(v.dataRange(), glm::dvec2(-3.5, 7.25));
}

TEST(VolumeStatistics, AllNaNGivesEmptyRange) {
    Volume v({2, 2, 1}, VoxelType::Float32);
    for (int i = 0; i < 4; ++i) v.as<float>()[i] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(v.valueRange(), glm::dvec2(0.0));
    EXPECT_EQ(v.nonFiniteCount(), 4u);
}

TEST(VolumeStatistics, IntegerRangeAndConcurrentFirstUse) {
    Volume v({16, 16, 16}, VoxelType::Int16);
    for (std::size_t i = 0; i < v.voxelCount(); ++i) v.as<std::int16_t>()[i] = static_cast<std::int16_t>(int(i % 700) - 300);
    std::vector<glm::dvec2> seen(8);
    std::vector<std::thread> pool;
    for (int t = 0; t < 8; ++t) pool.emplace_back([&, t] { seen[t] = v.valueRange(); });
    for (auto& th : pool) th.join();
    for (const auto& r : seen) EXPECT_EQ(r, glm::dvec2(-300.0, 399.0));
    EXPECT_EQ(v.nonFiniteCount(), 0u);
}

TEST(VolumeStatistics, DataRangeDefaultsAndOverride) {
    EXPECT_EQ(Volume({1, 1, 1}, VoxelType::UInt8).dataRange(), glm::dvec2(0.0, 255.0));
    EXPECT_EQ(Volume({1, 1, 1}, VoxelType::UInt16).dataRange(), glm::dvec2(0.0, 65535.0));
    EXPECT_EQ(Volume({1, 1, 1}, VoxelType::Int16).dataRange(), glm::dvec2(-32768.0, 32767.0));
    Volume v({1, 1, 1}, VoxelType::UInt16);
    v.setDataRange({100.0, 4095.0});
    EXPECT_EQ(v.dataRange(), glm::dvec2(100.0, 4095.0));
    EXPECT_EQ(v.textureValueScale(), 65535.0);
    EXPECT_EQ(v.textureDataRange(), glm::dvec2(100.0 / 65535.0, 4095.0 / 65535.0));
    EXPECT_EQ(Volume({1, 1, 1}, VoxelType::Int16).textureValueScale(), 32767.0);
    EXPECT_EQ(Volume({1, 1, 1}, VoxelType::UInt8).textureValueScale(), 255.0);
    EXPECT_EQ(Volume({1, 1, 1}, VoxelType::Float32).textureValueScale(), 1.0);
}

TEST(VolumeGeometry, TextureToWorldHitsVoxelCentres) {
    Volume v({4, 2, 8}, VoxelType::UInt8, {2.0f, 1.0f, 0.5f});
    glm::mat4 m = v.textureToWorld();
    auto centre = [&](int i, int j, int k) {
        glm::vec4 t((i + 0.5f) / 4.0f, (j + 0.5f) / 2.0f, (k + 0.5f) / 8.0f, 1.0f);
        return glm::vec3(m * t);
    };
    glm::vec3 c0 = centre(0, 0, 0);
    glm::vec3 c1 = centre(3, 1, 7);
    EXPECT_NEAR(c0.x, 0.0f, 1e-6f);
    EXPECT_NEAR(c0.y, 0.0f, 1e-6f);
    EXPECT_NEAR(c0.z, 0.0f, 1e-6f);
    EXPECT_NEAR(c1.x, 6.0f, 1e-5f);
    EXPECT_NEAR(c1.y, 1.0f, 1e-5f);
    EXPECT_NEAR(c1.z, 3.5f, 1e-5f);

    v.setWorldTransform(glm::mat4(1.0f) * glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0),
                                                    glm::vec4(0, 0, 1, 0), glm::vec4(10, 20, 30, 1)));
    glm::vec3 moved = glm::vec3(v.textureToWorld() * glm::vec4(0.125f, 0.25f, 0.0625f, 1.0f));
    EXPECT_NEAR(moved.x, 10.0f, 1e-5f);
    EXPECT_NEAR(moved.y, 20.0f, 1e-5f);
    EXPECT_NEAR(moved.z, 30.0f, 1e-5f);
}

}  // namespace
}  // namespace lucent
