// The plugin SDK as a researcher uses it: install Lucent into a fresh prefix, build a plugin
// out of tree with find_package(Lucent), and run a network that uses it with the installed tool.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "core/image/imageio.h"
#include "tests/e2e/cli.h"

using namespace lucent;
using namespace lucent::test;

namespace {
int sh(const std::string& cmd, const std::filesystem::path& log) {
    int rc = std::system((cmd + " > '" + log.string() + "' 2>&1").c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
}  // namespace

TEST(SdkTest, OutOfTreePluginAgainstAnInstalledLucent) {
    auto dir = freshDir("sdk");
    auto prefix = dir / "prefix";
    auto build = dir / "plugin-build";
    auto log = dir / "log.txt";
    const std::string cmake = LUCENT_CMAKE_COMMAND;
    ASSERT_EQ(sh(cmake + " --install '" LUCENT_BINARY_DIR "' --prefix " + quoted(prefix), log), 0)
        << slurp(log);
    ASSERT_TRUE(std::filesystem::exists(prefix / "lib/cmake/Lucent/LucentConfig.cmake"));
    ASSERT_TRUE(std::filesystem::exists(prefix / "share/lucent/shaders/raycaster.frag"));
    ASSERT_TRUE(std::filesystem::exists(prefix / "lib/lucent/plugins/lucent-imageinvert.so"));

    ASSERT_EQ(sh(cmake + " -S '" LUCENT_SOURCE_DIR "/tests/sdk/gammaplugin' -B " + quoted(build) +
                     " -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=" + quoted(prefix),
                 log),
              0)
        << slurp(log);
    ASSERT_EQ(sh(cmake + " --build " + quoted(build), log), 0) << slurp(log);
    ASSERT_TRUE(std::filesystem::exists(build / "lucent-gamma.so"));
    ASSERT_TRUE(std::filesystem::exists(build / "shaders/gamma/gamma.frag"));

    // The installed tool, with the installed plugins and the new one.
    const std::string tool = (prefix / "bin/lucent").string();
    ASSERT_EQ(sh(tool + " list --plugin-dir " + quoted(build), log), 0) << slurp(log);
    std::string list = slurp(log);
    EXPECT_NE(list.find("Gamma  [Image Processing]"), std::string::npos) << list;
    EXPECT_NE(list.find("(plugin: " + (build / "lucent-gamma.so").string() + ")"), std::string::npos);
    EXPECT_NE(list.find("(plugin: " + (prefix / "lib/lucent/plugins/lucent-imageinvert.so").string()),
              std::string::npos) << "the installed tree finds its own plugins";

    ASSERT_EQ(sh(tool + " run '" LUCENT_SOURCE_DIR "/tests/sdk/gamma.xml' --plugin-dir " +
                     quoted(build) + " --output " + quoted(dir / "out"),
                 log),
              0)
        << slurp(log);
    Image img = readImage(dir / "out/gamma.exr");
    ASSERT_EQ(img.width, 16);
    EXPECT_NEAR(img.at(8, 8, 0), 0.5f, 1e-3f);  // straight 0.25, gamma 2
    EXPECT_NEAR(img.at(8, 8, 3), 1.0 - std::pow(0.9, 16.0), 1e-4);
    std::filesystem::remove_all(dir);
}
