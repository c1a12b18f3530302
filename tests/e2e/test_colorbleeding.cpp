// Color bleeding and local occlusion (docs/colorbleeding.md; issue: ColorBleeding): the
// clustered GPU preprocessing against the exact CPU reference, the split into an expensive
// and a cheap step, the disk cache, the rendering and its errors.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "core/image/imageio.h"
#include "core/io/volumeio.h"
#include "core/reference/referencecolorbleeding.h"
#include "processors/colorbleeding.h"
#include "processors/localhistograms.h"
#include "tests/e2e/cli.h"
#include "tests/e2e/testscene.h"

using namespace lucent;
using namespace lucent::test;

namespace {

const char* kCornellTF =
    "0 0 0 0 0; 0.15 0 0 0 0; 0.2 1 0.1 0.08 0.9; 0.3 1 0.1 0.08 0.9; 0.4 0.1 0.9 0.15 0.9; "
    "0.6 0.1 0.9 0.15 0.9; 0.7 0.9 0.9 0.9 0.9; 0.85 0.9 0.9 0.9 0.9; 0.95 1 1 1 0.35; 1 1 1 1 0.35";

/// Scene + LocalHistograms + ColorBleeding feeding the raycaster (shading colorBleeding).
struct BleedingScene {
    std::unique_ptr<Scene> scene;
    LocalHistograms* lh;
    ColorBleeding* cb;
    explicit BleedingScene(std::shared_ptr<Volume> volume) {
        auto feed = std::make_unique<VolumeFeed>();
        feed->volume = std::move(volume);
        scene = std::make_unique<Scene>(std::move(feed));
        Network& net = *scene->net;
        lh = &add<LocalHistograms>(net, "histograms");
        cb = &add<ColorBleeding>(net, "colorbleeding");
        net.connect(*scene->source->outport("volume"), lh->volume);
        net.connect(lh->histograms, cb->histograms);
        net.connect(scene->tf->tf, cb->tf);
        net.connect(cb->colorBleeding, scene->rc->colorBleeding);
        net.setImageSize({64, 64});
        scene->rc->shading.set("colorBleeding");
        scene->rc->light.fromString("type=point;position=-0.2 0.7 0.4;ambient=0.35 0.35 0.35");
        scene->eep->camera.fromString("eye=0.3 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38");
        scene->tf->keys.fromString(kCornellTF);
    }
};

class ColorBleedingTest : public ::testing::Test {
protected:
    // A private cache folder per test; the binary's own LUCENT_CACHE_DIR (the reference
    // cache environment) comes back afterwards.
    void SetUp() override {
        if (const char* old = std::getenv("LUCENT_CACHE_DIR")) previous_ = old;
        dir_ = std::filesystem::temp_directory_path() /
               ("lucent-colorbleeding-" + std::to_string(::getpid()));
        std::filesystem::remove_all(dir_);
        ::setenv("LUCENT_CACHE_DIR", dir_.c_str(), 1);
    }
    void TearDown() override {
        std::filesystem::remove_all(dir_);
        if (previous_) ::setenv("LUCENT_CACHE_DIR", previous_->c_str(), 1);
        else ::unsetenv("LUCENT_CACHE_DIR");
    }
    std::filesystem::path dir_;
    std::optional<std::string> previous_;
};

std::shared_ptr<Volume> cornell(int n) { return generateVolume("cornell", glm::ivec3(n), VoxelType::UInt8); }

bool finiteImage(const Image& img) {
    for (float v : img.pixels)
        if (!std::isfinite(v)) return false;
    return true;
}

// The clustered environment per cell against the exact per-cell reference. Bounds: about
// three times the RMSE measured on llvmpipe (printed), and with more clusters than distinct
// histograms only the 16-bit quantization is left.
TEST_F(ColorBleedingTest, ClusteredEnvironmentMatchesExactReference) {
    BleedingScene s(cornell(32));
    s.lh->radius.set(4.0f);
    s.lh->cache.set(false);
    struct Case { int clusters; double bound; };
    for (Case c : {Case{16, 0.1}, Case{128, 0.015}, Case{4096, 1e-4}}) {
        s.lh->clusters.set(c.clusters);
        s.scene->run();
        auto data = s.lh->histograms.data();
        ASSERT_TRUE(data);
        const Volume& volume = *static_cast<VolumeFeed*>(s.scene->source)->volume;
        ReferenceLocalHistograms exact = referenceLocalHistograms(volume, s.lh->params());
        auto env = referenceEnvironment(exact, *s.scene->tf->tf.data());
        ColorBleedingError e = compareColorBleeding(*data, env, *s.scene->tf->tf.data());
        std::printf("n_c %d (%d used, %zu distinct): RMSE E %.5f O %.5f, max E %.4f O %.4f\n",
                    c.clusters, data->clusters, data->uniqueHistograms, e.rmseColor, e.rmseOcclusion,
                    e.maxColor, e.maxOcclusion);
        EXPECT_LT(e.rmseColor, c.bound) << c.clusters;
        EXPECT_LT(e.rmseOcclusion, c.bound) << c.clusters;
        EXPECT_LE(data->clusters, c.clusters);
        EXPECT_TRUE(finiteImage(s.scene->grab->image));
    }
}

// The compute shaders (device gpu) and the CPU threads (device cpu, what auto takes on
// llvmpipe) compute the same model: with every distinct histogram its own cluster both are
// exact up to the 16-bit quantization; clustered, both stay under the same bound. Unclustered,
// every cell's histogram is the same on both paths (cluster ids aside): measured 3.2e-6 apart,
// bound one 16-bit step.
TEST_F(ColorBleedingTest, GpuAndCpuPathsAgree) {
    BleedingScene s(cornell(24));
    s.lh->radius.set(3.0f);
    s.lh->cache.set(false);
    const Volume& volume = *static_cast<VolumeFeed*>(s.scene->source)->volume;
    s.scene->run();  // the transfer function's data
    for (int clusters : {4096, 64}) {
        s.lh->clusters.set(clusters);
        auto exact = referenceLocalHistograms(volume, s.lh->params());
        auto env = referenceEnvironment(exact, *s.scene->tf->tf.data());
        std::vector<float> gpuCells;  // per cell its representative histogram, device gpu
        for (const char* device : {"gpu", "cpu"}) {
            s.lh->device.set(device);
            auto rep = s.scene->run();
            const LocalHistogramData& d = *s.lh->histograms.data();
            std::vector<float> cells;
            for (std::uint16_t id : d.cellClusters)
                cells.insert(cells.end(), d.representatives.begin() + std::ptrdiff_t(id) * d.bins,
                             d.representatives.begin() + std::ptrdiff_t(id + 1) * d.bins);
            if (gpuCells.empty()) {
                gpuCells = cells;
            } else if (clusters == 4096) {
                ASSERT_EQ(cells.size(), gpuCells.size());
                double worst = 0.0;
                for (std::size_t i = 0; i < cells.size(); ++i)
                    worst = std::max(worst, double(std::abs(cells[i] - gpuCells[i])));
                std::printf("  per-cell histograms, cpu against gpu: max %.2e\n", worst);
                EXPECT_LE(worst, 1.0 / 65535.0);
            }
            EXPECT_EQ(rep.find("histograms")->stats.at("gpu"), std::string(device) == "gpu" ? 1.0 : 0.0);
            ColorBleedingError e = compareColorBleeding(*s.lh->histograms.data(), env, *s.scene->tf->tf.data());
            std::printf("%s n_c %d: RMSE E %.2e O %.2e\n", device, clusters, e.rmseColor, e.rmseOcclusion);
            double bound = clusters == 4096 ? 1e-4 : 0.02;
            EXPECT_LT(e.rmseColor, bound) << device;
            EXPECT_LT(e.rmseOcclusion, bound) << device;
        }
    }
}

TEST_F(ColorBleedingTest, TransferFunctionChangeRerunsOnlyColorBleeding) {
    BleedingScene s(cornell(24));
    s.lh->radius.set(3.0f);
    s.lh->clusters.set(64);
    auto first = s.scene->run();
    ASSERT_TRUE(first.find("histograms")->ran);
    ASSERT_TRUE(first.find("colorbleeding")->ran);
    auto before = s.cb->colorBleeding.data()->perCluster;
    s.scene->tf->keys.fromString("0 0 0 0 0; 0.15 0 0 0 0; 0.2 0 0 1 0.9; 1 1 1 1 0.5");
    auto second = s.scene->run();
    EXPECT_FALSE(second.find("histograms")->ran);
    EXPECT_EQ(second.find("histograms")->note, "valid");
    EXPECT_TRUE(second.find("colorbleeding")->ran);
    EXPECT_TRUE(second.find("raycaster")->ran);
    EXPECT_NE(s.cb->colorBleeding.data()->perCluster, before);
    // A camera change re-runs neither.
    s.scene->eep->camera.fromString("eye=0.5 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38");
    auto third = s.scene->run();
    EXPECT_FALSE(third.find("histograms")->ran);
    EXPECT_FALSE(third.find("colorbleeding")->ran);
}

TEST_F(ColorBleedingTest, SecondRunLoadsTheDiskCache) {
    auto volume = cornell(24);
    std::vector<std::uint16_t> ids;
    for (int run = 0; run < 2; ++run) {
        BleedingScene s(volume);
        s.lh->radius.set(3.0f);
        s.lh->clusters.set(64);
        auto rep = s.scene->run();
        const ProcessorRun* r = rep.find("histograms");
        ASSERT_TRUE(r && r->ran);
        EXPECT_EQ(r->stats.at("cacheHit"), run == 0 ? 0.0 : 1.0);
        if (run == 0) ids = s.lh->histograms.data()->cellClusters;
        else EXPECT_EQ(s.lh->histograms.data()->cellClusters, ids);
    }
    EXPECT_FALSE(std::filesystem::is_empty(dir_ / "colorbleeding"));
}

TEST_F(ColorBleedingTest, WallsBleedOntoTheFloor) {
    // The white floor takes the walls' hue next to them: redder beside the red (left) wall
    // and greener beside the green (right) wall than in the middle, where both are far.
    BleedingScene s(cornell(48));  // as networks/colorbleeding-cornell.xml
    s.lh->radius.set(10.0f);
    s.lh->resolution.set(24);
    s.lh->clusters.set(512);
    s.lh->cache.set(false);
    s.cb->strength.set(4.0f);
    s.cb->filter.set("trilinear");
    s.scene->run();
    const Image& img = s.scene->grab->image;
    ASSERT_TRUE(finiteImage(img));
    // Mean (red - green) over floor pixels of the 64x64 image (rows from the top).
    auto redness = [&](int x0, int x1) {
        double sum = 0;
        int n = 0;
        for (int y = 59; y < 63; ++y)
            for (int x = x0; x < x1; ++x, ++n) sum += img.at(x, y, 0) - img.at(x, y, 1);
        return sum / n;
    };
    double left = redness(4, 12), middle = redness(22, 30), right = redness(52, 60);
    std::printf("floor red - green: left %.3f, middle %.3f, right %.3f\n", left, middle, right);
    EXPECT_GT(left, middle + 0.05);
    EXPECT_LT(right, middle - 0.05);
}

TEST_F(ColorBleedingTest, MissingInputsAreNamed) {
    BleedingScene s(cornell(16));
    s.scene->net->disconnect(s.cb->colorBleeding, s.scene->rc->colorBleeding);
    auto rep = s.scene->ev->evaluate();
    ASSERT_FALSE(rep.ok());
    EXPECT_NE(rep.errors.front().find("connect a ColorBleeding"), std::string::npos) << rep.errors.front();
    // Without a transfer function, ColorBleeding waits: its required inport has no data.
    BleedingScene t(cornell(16));
    t.scene->net->disconnect(t.scene->tf->tf, t.cb->tf);
    auto rep2 = t.scene->ev->evaluate();
    EXPECT_EQ(rep2.find("colorbleeding")->note, "inputs not ready");
}

TEST_F(ColorBleedingTest, CliSecondRunWithAnotherTfLoadsThePreprocessing) {
    auto out = freshDir("colorbleeding-cli");
    std::string env = "LUCENT_CACHE_DIR=" + quoted(dir_) + " ";
    std::string args = "run " + network("colorbleeding-cornell.xml") + " --output " + quoted(out) +
                       " --size 64x64 --json";
    auto first = runLucent(args, env);
    ASSERT_EQ(first.exitCode, 0) << first.out;
    EXPECT_TRUE(contains(first.out, "\"cacheHit\":0")) << first.out;
    EXPECT_TRUE(contains(first.out, "\"preprocessMs\":")) << first.out;
    // Another transfer function: the preprocessing (TF independent) comes from the cache,
    // only ColorBleeding and the Raycaster compute.
    auto second = runLucent(args + " --set 'tf.keys=0 0 0 0 0; 0.15 0 0 0 0; 0.2 0 0.3 1 0.8; 1 1 1 0 0.8'", env);
    ASSERT_EQ(second.exitCode, 0) << second.out;
    EXPECT_TRUE(contains(second.out, "\"cacheHit\":1")) << second.out;
    EXPECT_FALSE(contains(second.out, "\"histogramMs\"")) << second.out;
    // No progress bar when stderr is not a terminal.
    EXPECT_FALSE(contains(second.out, "\rhistograms [")) << second.out;
    Image img = readImage(out / "colorbleeding-cornell.png");
    ASSERT_EQ(img.width, 64);
    EXPECT_TRUE(finiteImage(img));
    std::filesystem::remove_all(out);
}

// The acceptance in one `lucent run --json`: a transfer function changed before the
// second frame re-runs ColorBleeding and the Raycaster, not the preprocessing.
TEST_F(ColorBleedingTest, CliTfChangeInOneRunRerunsOnlyTheCheapStep) {
    auto out = freshDir("colorbleeding-thenset");
    std::string env = "LUCENT_CACHE_DIR=" + quoted(dir_) + " ";
    auto r = runLucent("run " + network("colorbleeding-cornell.xml") + " --output " + quoted(out) +
                           " --size 48x48 --json --frames 2 --then-set 'tf.keys=0 0 0 0 0; 0.15 0 "
                           "0 0 0; 0.2 0 0.3 1 0.8; 1 1 1 0 0.8'",
                       env);
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "\"name\":\"histograms\",\"type\":\"LocalHistograms\",\"runs\":1"))
        << r.out;
    EXPECT_TRUE(contains(r.out, "\"name\":\"colorbleeding\",\"type\":\"ColorBleeding\",\"runs\":2"))
        << r.out;
    EXPECT_TRUE(contains(r.out, "\"type\":\"Raycaster\",\"runs\":2")) << r.out;
    // A mistake in the later value stops the run before the first frame, naming the flag.
    std::filesystem::remove(out / "colorbleeding-cornell.png");
    auto bad = runLucent("run " + network("colorbleeding-cornell.xml") + " --output " + quoted(out) +
                             " --frames 2 --then-set tf.keys=x",
                         env);
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_TRUE(contains(bad.out, "--then-set: property 'tf.keys'")) << bad.out;
    EXPECT_FALSE(std::filesystem::exists(out / "colorbleeding-cornell.png"));
    auto once = runLucent("run " + network("colorbleeding-cornell.xml") + " --then-set tf.keys=x", env);
    EXPECT_EQ(once.exitCode, 2);
    EXPECT_TRUE(contains(once.out, "needs --frames 2 or more")) << once.out;
    std::filesystem::remove_all(out);
}

TEST_F(ColorBleedingTest, MriNetworkRenders) {
    auto out = freshDir("colorbleeding-mri");
    auto r = runLucent("run " + network("colorbleeding-mri.xml") + " --output " + quoted(out) +
                           " --size 64x64 --json",
                       "LUCENT_CACHE_DIR=" + quoted(dir_) + " ");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "\"type\":\"LocalHistograms\",\"runs\":1")) << r.out;
    Image img = readImage(out / "colorbleeding-mri.png");
    ASSERT_EQ(img.width, 64);
    EXPECT_TRUE(finiteImage(img));
    // The head covers the centre with skin color (red above blue), the corners are background.
    EXPECT_GT(img.at(32, 32, 0), img.at(32, 32, 2) + 0.05f);
    EXPECT_NEAR(img.at(0, 0, 0), 0.08f, 0.5f / 255);
    std::filesystem::remove_all(out);
}

}  // namespace
