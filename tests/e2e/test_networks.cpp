// `lucent run` on every network in networks/, with expectations that can fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/image/imageio.h"
#include "tests/e2e/cli.h"

using namespace lucent;
using namespace lucent::test;

namespace {

/// Largest difference of any channel between any two pixels: 0 for a uniform image.
float spread(const Image& img) {
    float lo = 1e30f, hi = -1e30f;
    for (int c = 0; c < std::min(img.channels, 3); ++c)
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                lo = std::min(lo, img.at(x, y, c));
                hi = std::max(hi, img.at(x, y, c));
            }
    return hi - lo;
}

bool hasNonFinite(const Image& img) {
    return std::any_of(img.pixels.begin(), img.pixels.end(), [](float v) { return !std::isfinite(v); });
}

Image render(const std::string& net, const std::string& file, const std::string& extra = "") {
    auto dir = freshDir(net);
    auto r = runLucent("run " + network(net) + " --output " + quoted(dir) + " --json " + extra);
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("\"outputs\":[\"" + (dir / file).string() + "\""), std::string::npos) << r.out;
    Image img = readImage(dir / file);
    std::filesystem::remove_all(dir);
    return img;
}

}  // namespace

TEST(NetworksTest, ShowcaseRendersTheMriHead) {
    Image img = render("showcase.xml", "showcase.png");
    ASSERT_EQ(img.width, 512);
    EXPECT_GT(spread(img), 0.5f);
    // The background color is set in the network: corners show it exactly (8-bit).
    EXPECT_NEAR(img.at(0, 0, 0), 0.08f, 0.5f / 255);
    EXPECT_NEAR(img.at(0, 0, 2), 0.12f, 0.5f / 255);
    // The head covers the centre with skin color (red above blue).
    EXPECT_GT(img.at(256, 256, 0), img.at(256, 256, 2) + 0.05f);
}

TEST(NetworksTest, ShowcaseRendersWithEglToo) {
    Image img = render("showcase.xml", "showcase.png", "--gl egl --size 128x128");
    ASSERT_EQ(img.width, 128);
    EXPECT_GT(spread(img), 0.5f);
}

TEST(NetworksTest, ProceduralCubeHasKnownPixels) {
    Image img = render("procedural-cube.xml", "procedural-cube.png");
    ASSERT_EQ(img.width, 128);
    // Outside the box: the blue background, exactly.
    EXPECT_EQ(img.at(2, 2, 0), 0.0f);
    EXPECT_EQ(img.at(2, 2, 2), 1.0f);
    // The centre ray hits the opaque shell: pure red, exactly.
    EXPECT_EQ(img.at(64, 64, 0), 1.0f);
    EXPECT_EQ(img.at(64, 64, 1), 0.0f);
    EXPECT_EQ(img.at(64, 64, 2), 0.0f);
    EXPECT_EQ(img.at(64, 64, 3), 1.0f);
    // Inside the box but outside the shell (texture x ~ 0.93): empty space, background.
    // The box spans 2 of the 2.5 units of view height: texture x = 0.93 is at pixel
    // 64 + (0.93 - 0.5) * 2 / 2.5 * 128.
    int x = int(64 + 0.43 * 2 / 2.5 * 128);
    EXPECT_EQ(img.at(x, 64, 0), 0.0f);
    EXPECT_EQ(img.at(x, 64, 2), 1.0f);
}

TEST(NetworksTest, EntryExitPointsAreTextureCoordinates) {
    auto dir = freshDir("eep");
    auto r = runLucent("run " + network("entryexitpoints.xml") + " --output " + quoted(dir));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    Image entry = readImage(dir / "entry.exr");
    Image exit = readImage(dir / "exit.exr");
    // Orthographic view along -z through the centre: entry on z = 1, exit on z = 0.
    EXPECT_NEAR(entry.at(32, 32, 0), 0.5f, 0.02f);
    EXPECT_NEAR(entry.at(32, 32, 1), 0.5f, 0.02f);
    EXPECT_NEAR(entry.at(32, 32, 2), 1.0f, 1e-5f);
    EXPECT_NEAR(exit.at(32, 32, 2), 0.0f, 1e-5f);
    EXPECT_EQ(entry.at(32, 32, 3), 1.0f);
    EXPECT_EQ(entry.at(0, 0, 3), 0.0f) << "no ray outside the box";
    // Image rows run from the top: y grows downwards, texture y upwards.
    EXPECT_GT(entry.at(32, 10, 1), entry.at(32, 54, 1));
    std::filesystem::remove_all(dir);
}

TEST(NetworksTest, MarschnerLobbAndTfiAndCameraInside) {
    for (auto [net, file] : {std::pair{"marschner-lobb.xml", "marschner-lobb.png"},
                             std::pair{"transferfunction-tfi.xml", "transferfunction-tfi.png"},
                             std::pair{"camera-inside.xml", "camera-inside.png"}}) {
        Image img = render(net, file);
        EXPECT_GT(spread(img), 0.2f) << net;
        EXPECT_FALSE(hasNonFinite(img)) << net;
    }
}

TEST(NetworksTest, PluginNetworkInvertsTheImage) {
    Image inv = render("imageinvert.xml", "imageinvert.png");
    auto dir = freshDir("inv0");
    auto r = runLucent("run " + network("imageinvert.xml") + " --output " + quoted(dir) +
                       " --set invert.amount=0");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    Image orig = readImage(dir / "imageinvert.png");
    std::filesystem::remove_all(dir);
    // The background is opaque black: inverted it is white.
    EXPECT_EQ(orig.at(1, 1, 0), 0.0f);
    EXPECT_EQ(inv.at(1, 1, 0), 1.0f);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(inv.at(64, 64, c), 1.0f - orig.at(64, 64, c), 1.5f / 255) << c;
}

TEST(NetworksTest, EveryShippedNetworkValidates) {
    for (auto& e : std::filesystem::directory_iterator(std::string(LUCENT_SOURCE_DIR) + "/networks")) {
        if (e.path().extension() != ".xml") continue;
        auto r = runLucent("validate " + quoted(e.path()));
        EXPECT_EQ(r.exitCode, 0) << e.path() << "\n" << r.out;
    }
}

// Every shadow network renders at a small size, finite, and its shadows change the image
// (compared with the same network at shadows = none).
TEST(NetworksTest, ShadowNetworksRenderWithVisibleShadows) {
    struct Net {
        const char* file;
        const char* image;
        const char* sets;
    };
    for (const Net& n : {Net{"shadows-alpharays.xml", "shadows-alpharays.png", ""},
                         Net{"shadows-opaquerays.xml", "shadows-opaquerays.png", ""},
                         Net{"shadows-shadowmap.xml", "shadows-shadowmap.png",
                             "--set shadowmapper.resolution=256"},
                         Net{"shadows-deepshadowmap.xml", "shadows-deepshadowmap.png",
                             "--set deepshadowmapper.resolution=128"},
                         Net{"shadows-volume.xml", "shadows-volume.png",
                             "--set shadowvolume.resolution=64"},
                         Net{"cornell-shadows.xml", "cornell-shadows.png", ""}}) {
        std::string extra = std::string("--size 64x64 ") + n.sets;
        Image shadowed = render(n.file, n.image, extra);
        Image plain = render(n.file, n.image, extra + " --set raycaster.shadows=none");
        ASSERT_EQ(shadowed.width, 64) << n.file;
        EXPECT_FALSE(hasNonFinite(shadowed)) << n.file;
        EXPECT_GT(spread(shadowed), 0.2f) << n.file;
        double sq = 0.0;
        for (std::size_t i = 0; i < plain.pixels.size(); ++i)
            sq += std::pow(double(plain.pixels[i]) - double(shadowed.pixels[i]), 2.0);
        double rmse = std::sqrt(sq / double(plain.pixels.size()));
        std::printf("  %s: shadows change the image by rmse %.4f\n", n.file, rmse);
        EXPECT_GT(rmse, 0.01) << n.file;
    }
}
