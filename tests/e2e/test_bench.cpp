// `lucent bench`: what it times, what it re-runs, its JSON, and its refusals.
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>
#include <string>

#include "tests/e2e/cli.h"

using namespace lucent::test;

namespace {

/// The number of times `"name":"<name>"` is followed by `"runs":<n>` in a bench JSON object,
/// per configuration in order.
std::vector<int> runsOf(const std::string& json, const std::string& name) {
    std::regex re("\"name\":\"" + name + "\",\"type\":\"[^\"]+\",\"runs\":([0-9]+)");
    std::vector<int> out;
    for (auto it = std::sregex_iterator(json.begin(), json.end(), re); it != std::sregex_iterator(); ++it)
        out.push_back(std::stoi((*it)[1].str()));
    return out;
}

}  // namespace

TEST(BenchTest, TimesFramesAndReportsEveryProcessor) {
    auto r = runLucent("bench " + network("procedural-cube.xml") +
                       " --size 32x32 --frames 3 --warmup 1 --json --count-samples");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    for (const char* key : {"\"frames\":3", "\"warmup\":1", "\"size\":[32,32]", "\"frame_ms_median\":",
                            "\"frame_ms_p10\":", "\"frame_ms_p90\":", "\"gpu_bytes\":",
                            "\"samples_per_s\":", "\"renderer\":"})
        EXPECT_TRUE(contains(r.out, key)) << key << "\n" << r.out;
    // Each timed frame re-runs what a camera move re-runs; the writer never runs.
    EXPECT_EQ(runsOf(r.out, "raycaster"), std::vector<int>{3}) << r.out;
    EXPECT_EQ(runsOf(r.out, "writer"), std::vector<int>{0}) << r.out;
    EXPECT_FALSE(contains(r.out, "\"samples\":null")) << "countSamples was switched on";
}

TEST(BenchTest, VariesAndPrintsATable) {
    auto r = runLucent("bench " + network("procedural-cube.xml") +
                       " --size 16x16 --frames 2 --warmup 0 --vary raycaster.samplingRate=0.5,1,2");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    for (const char* v : {"[raycaster.samplingRate=0.5]", "[raycaster.samplingRate=1]",
                          "[raycaster.samplingRate=2]", "frame ", "ms median (p10 "})
        EXPECT_TRUE(contains(r.out, v)) << v << "\n" << r.out;
}

// With the light moving every frame the shadow cache is rebuilt each frame; with the camera
// orbiting it is not.
TEST(BenchTest, LightOrbitRebuildsShadowCachesAndCameraOrbitDoesNot) {
    const std::string base = "bench " + network("cornell-shadows.xml") +
                             " --size 16x16 --frames 3 --warmup 1 --json"
                             " --set raycaster.shadows=shadowVolume --set shadowvolume.resolution=16";
    auto cam = runLucent(base + " --orbit 10");
    ASSERT_EQ(cam.exitCode, 0) << cam.out;
    EXPECT_EQ(runsOf(cam.out, "shadowvolume"), std::vector<int>{0}) << cam.out;
    EXPECT_EQ(runsOf(cam.out, "raycaster"), std::vector<int>{3}) << cam.out;
    // Unused techniques are not evaluated at all.
    EXPECT_EQ(runsOf(cam.out, "shadowmapper"), std::vector<int>{0}) << cam.out;
    auto light = runLucent(base + " --light-orbit 10");
    ASSERT_EQ(light.exitCode, 0) << light.out;
    EXPECT_EQ(runsOf(light.out, "shadowvolume"), std::vector<int>{3}) << light.out;
}

// Issue #10's memory goal: the full-feature network (Phong, shadow volume, empty-space
// skipping, 512^2) holds at most 3x the volume's bytes on the GPU, the MRI included (it is
// small next to its render targets: 3.6x while the entry and exit points were RGBA32F).
TEST(BenchTest, FullFeatureNetworkHoldsAtMostThreeTimesTheVolume) {
    auto r = runLucent("bench " + network("shadows-volume.xml") + " --frames 1 --warmup 0 --json");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex("\"gpu_bytes\":([0-9]+),\"volume_bytes\":([0-9]+)")))
        << r.out;
    const double gpu = std::stod(m[1].str()), volume = std::stod(m[2].str());
    EXPECT_EQ(volume, 181.0 * 217 * 181) << "the MRI's 8-bit voxels, counted once";
    std::printf("  GPU memory %.0f bytes, %.2fx the volume\n", gpu, gpu / volume);
    EXPECT_LE(gpu, 3.0 * volume);
    EXPECT_GE(gpu, volume) << "the volume texture itself is held";
}

TEST(BenchTest, WritesItsJsonToAFile) {
    auto dir = freshDir("bench-out");
    auto r = runLucent("bench " + network("procedural-cube.xml") +
                       " --size 8x8 --frames 1 --warmup 0 --out " + quoted(dir / "b.json"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(slurp(dir / "b.json"), "\"configs\":[")) << slurp(dir / "b.json");
    std::filesystem::remove_all(dir);
}

TEST(BenchTest, RefusesBadInput) {
    struct Bad {
        std::string args, message;
    };
    for (const Bad& b : {Bad{"", "missing NETWORK"},
                         Bad{network("procedural-cube.xml") + " --frames 0", "--frames"},
                         Bad{network("procedural-cube.xml") + " --warmup -1", "--warmup"},
                         Bad{network("procedural-cube.xml") + " --orbit x", "--orbit"},
                         Bad{network("procedural-cube.xml") + " --vary raycaster.nothing=1,2",
                             "nothing"},
                         Bad{network("procedural-cube.xml") + " --vary raycaster.samplingRate=1,1000",
                             "1000"},
                         Bad{network("procedural-cube.xml") + " --set nobody.x=1", "nobody"},
                         Bad{network("procedural-cube.xml") + " --bogus", "--bogus"}}) {
        auto r = runLucent("bench " + b.args);
        EXPECT_EQ(r.exitCode, 2) << b.args << "\n" << r.out;
        EXPECT_TRUE(contains(r.out, b.message)) << b.args << "\n" << r.out;
    }
    auto missing = runLucent("bench /nonexistent/net.xml");
    EXPECT_EQ(missing.exitCode, 1) << missing.out;
    EXPECT_TRUE(contains(missing.out, "/nonexistent/net.xml")) << missing.out;
    auto help = runLucent("bench --help");
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(contains(help.out, "--light-orbit")) << help.out;
}
