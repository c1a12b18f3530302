#include <gtest/gtest.h>

#include <cstdlib>

#include "core/datatypes.h"
#include "core/error.h"
#include "core/image/image.h"
#include "core/evaluator.h"
#include "core/gl/glcontext.h"
#include "core/gl/shadermanager.h"
#include "core/network.h"
#include "core/plugin.h"
#include "tests/unit/testprocessors.h"

using namespace lucent;

namespace {

std::filesystem::path testPlugin(const std::string& name) {
    return std::filesystem::path(LUCENT_TEST_PLUGIN_DIR) / ("lucent-test_" + name + ".so");
}

std::string refusal(const std::string& name) {
    ProcessorRegistry reg;
    test::registerTestProcessors(reg);
    PluginManager pm(reg);
    PluginRecord rec = pm.load(testPlugin(name));
    EXPECT_FALSE(rec.loaded);
    EXPECT_EQ(reg.entries().size(), 4u) << "a refused plugin must leave no types behind";
    return rec.error;
}

/// Fills its output with a fixed premultiplied color.
class ColorImage : public Processor {
    LUCENT_PROCESSOR(ColorImage, "ColorImage", "Test", "constant image")
public:
    ColorImage() { addPort(out); }
    void process(ProcessContext& ctx) override {
        if (!target_) target_ = std::make_shared<RenderTarget>(ctx.imageSize);
        target_->clear({0.2f, 0.1f, 0.0f, 0.5f});
        out.setData(target_);
    }
    Outport<RenderTarget> out{"out"};
    std::shared_ptr<RenderTarget> target_;
};

/// Keeps the last image it received on the CPU.
class ImageGrab : public Processor {
    LUCENT_PROCESSOR(ImageGrab, "ImageGrab", "Test", "reads its input back")
public:
    ImageGrab() { addPort(in); }
    bool isSink() const override { return true; }
    void process(ProcessContext&) override { image = in.data()->readImage(); }
    Inport<RenderTarget> in{"in"};
    Image image;
};

}  // namespace

TEST(PluginTest, RefusesOtherAbiVersionsNamingBoth) {
    std::string e = refusal("badabi");
    EXPECT_NE(e.find("lucent-test_badabi.so"), std::string::npos) << e;
    EXPECT_NE(e.find("ABI version " + std::to_string(LUCENT_PLUGIN_ABI_VERSION + 41)),
              std::string::npos) << e;
    EXPECT_NE(e.find("ABI version " + std::to_string(LUCENT_PLUGIN_ABI_VERSION) + ";"),
              std::string::npos) << e;
}

TEST(PluginTest, RefusesOtherAbiTags) {
    std::string e = refusal("badtag");
    EXPECT_NE(e.find("'msvc-crt'"), std::string::npos) << e;
    EXPECT_NE(e.find(LUCENT_ABI_TAG), std::string::npos) << e;
}

TEST(PluginTest, RefusesLibrariesWithoutEntryPoint) {
    std::string e = refusal("nosymbol");
    EXPECT_NE(e.find("no entry point 'lucent_plugin_descriptor'"), std::string::npos) << e;
}

TEST(PluginTest, FailedRegistrationLeavesNothingBehind) {
    std::string e = refusal("throwing");
    EXPECT_NE(e.find("the plugin's data files are missing"), std::string::npos) << e;
}

TEST(PluginTest, RefusesTypeNameClashes) {
    std::string e = refusal("duplicate");
    EXPECT_NE(e.find("'NumberSource' is already registered by builtin"), std::string::npos) << e;
}

TEST(PluginTest, MissingFileAndNonLibraries) {
    ProcessorRegistry reg;
    PluginManager pm(reg);
    EXPECT_NE(pm.load("/nonexistent/lucent-x.so").error.find("file not found"), std::string::npos);
    EXPECT_NE(pm.load(LUCENT_SOURCE_DIR "/CMakeLists.txt").error.find("cannot be loaded"),
              std::string::npos);
}

TEST(PluginTest, SearchPathsIncludeBuildTreeAndEnvironment) {
    ::setenv("LUCENT_PLUGIN_PATH", "/a/b:/c/d", 1);
    auto paths = PluginManager::defaultSearchPaths();
    ::unsetenv("LUCENT_PLUGIN_PATH");
    ASSERT_EQ(paths.size(), 3u);
    EXPECT_EQ(paths[0], std::filesystem::path(LUCENT_PLUGIN_DIR));
    EXPECT_EQ(paths[1], std::filesystem::path("/a/b"));
    EXPECT_EQ(paths[2], std::filesystem::path("/c/d"));
}

TEST(PluginTest, ImageInvertLoadsAndRunsInANetwork) {
    ProcessorRegistry reg;
    PluginManager pm(reg);
    auto recs = pm.loadAll({LUCENT_PLUGIN_DIR});
    ASSERT_FALSE(recs.empty());
    bool found = false;
    for (auto& r : recs)
        if (r.name == "imageinvert") {
            ASSERT_TRUE(r.loaded) << r.error;
            found = true;
        }
    ASSERT_TRUE(found);
    ASSERT_TRUE(reg.has("ImageInvert"));
    EXPECT_NE(reg.find("ImageInvert")->origin.find("lucent-imageinvert.so"), std::string::npos);

    auto gl = GLContext::create(GLBackend::OSMesa);
    ShaderManager shaders;
    for (auto& p : pm.shaderPaths()) shaders.addSearchPath(p);
    {
        Network net;
        net.setImageSize({8, 4});
        auto& src = static_cast<ColorImage&>(net.addProcessor(std::make_unique<ColorImage>(), "src"));
        Processor& inv = net.addProcessor(reg.create("ImageInvert"), "invert");
        auto& grab = static_cast<ImageGrab&>(net.addProcessor(std::make_unique<ImageGrab>(), "grab"));
        net.connect(src.out, *inv.inport("input"));
        net.connect(*inv.outport("output"), grab.in);
        Evaluator ev(net, gl.get(), &shaders);
        auto rep = ev.evaluate();
        ASSERT_TRUE(rep.ok()) << rep.errors.front();
        ASSERT_EQ(grab.image.width, 8);
        // Premultiplied (0.2, 0.1, 0, 0.5) is straight (0.4, 0.2, 0); inverted (0.6, 0.8, 1),
        // premultiplied again (0.3, 0.4, 0.5).
        EXPECT_NEAR(grab.image.at(3, 2, 0), 0.3f, 1e-6);
        EXPECT_NEAR(grab.image.at(3, 2, 1), 0.4f, 1e-6);
        EXPECT_NEAR(grab.image.at(3, 2, 2), 0.5f, 1e-6);
        EXPECT_NEAR(grab.image.at(3, 2, 3), 0.5f, 1e-6);

        inv.property("amount")->fromString("0");
        rep = ev.evaluate();
        EXPECT_EQ(rep.ranNames(), (std::vector<std::string>{"invert", "grab"}));
        EXPECT_NEAR(grab.image.at(0, 0, 0), 0.2f, 1e-6);
    }
    shaders.clear();
}

TEST(PluginTest, PluginsAddPortDataTypes) {
    ProcessorRegistry reg;
    test::registerTestProcessors(reg);
    PluginManager pm(reg);
    PluginRecord rec = pm.load(testPlugin("datatype"));
    ASSERT_TRUE(rec.loaded) << rec.error;
    EXPECT_EQ(rec.processorTypes, (std::vector<std::string>{"HistogramSource", "HistogramSum"}));
    Network net;
    Processor& src = net.addProcessor(reg.create("HistogramSource"), "src");
    Processor& sum = net.addProcessor(reg.create("HistogramSum"), "sum");
    Processor& number = net.addProcessor(reg.create("NumberSource"), "number");
    EXPECT_EQ(std::string(src.outport("out")->dataTypeName()), "Histogram");
    try {
        net.connect(*number.outport("out"), *sum.inport("in"));
        FAIL() << "a Number must not connect to a Histogram inport";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("(Histogram)"), std::string::npos) << e.what();
    }
    net.connect(*src.outport("out"), *sum.inport("in"));
    src.property("bins")->fromString("5");
    Evaluator ev(net, nullptr, nullptr);
    auto rep = ev.evaluate();
    ASSERT_TRUE(rep.ok()) << rep.errors.front();
    EXPECT_EQ(sum.property("total")->toString(), "15");
}
