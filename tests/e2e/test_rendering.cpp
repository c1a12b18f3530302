// In-process renders with the built-in processors: closed forms, camera inside the volume,
// and what a change re-runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/scene.h"
#include "core/shadinguniforms.h"
#include "tests/common/scopedenv.h"
#include "tests/e2e/testscene.h"

using namespace lucent;
using namespace lucent::test;


namespace {

/// A 24^3 sphere, and a transfer function that shows its shell: the rectangle-pass tests'
/// scene.
std::unique_ptr<VolumeSource> smallSphere() { return generatedVolume("sphere", 24); }
constexpr const char* kSphereShellTF = "0 0 0 0 0; 0.3 0 0 0 0; 0.5 1 0.6 0.2 0.5; 1 1 1 1 0.9";

}  // namespace

// Which rates take whole steps (FIXED_STEP, SHADOW_FIXED_STEP, DSM_FIXED_STEP): exactly 2^m
// with |m| <= 6, and with a volume, only where its diagonal stays under the shader's limit.
TEST(RaycasterTest, WholeStepsAtPowersOfTwoWithinTheSampleLimit) {
    EXPECT_EQ(fixedStepExponent(2.0f), 1);
    EXPECT_EQ(fixedStepExponent(1.0f), 0);
    EXPECT_EQ(fixedStepExponent(0.25f), -2);
    EXPECT_EQ(fixedStepExponent(64.0f), 6);
    for (float rate : {3.0f, 2.0000002f, 128.0f, 1.0f / 128.0f, 0.0f, -2.0f, NAN, INFINITY})
        EXPECT_FALSE(fixedStepExponent(rate).has_value()) << rate;
    const glm::vec3 head(181, 217, 181);  // diagonal 336 voxels
    EXPECT_EQ(fixedStepExponent(2.0f, head, 1024.0f), 1);
    EXPECT_FALSE(fixedStepExponent(4.0f, head, 1024.0f).has_value());  // 1345 steps
    EXPECT_FALSE(fixedStepExponent(3.0f, head, 1e9f).has_value());
}

// A constant medium of opacity a per voxel length: after L voxels A = 1 - (1 - a)^L
// (Beer-Lambert), whatever the sampling rate, thanks to opacity correction: head on (16
// voxels) and along a face's diagonal (16 sqrt 2 voxels). A rate of 2^m takes whole steps of
// 2^-m voxels and one partial step at the ray's end (FIXED_STEP): along the diagonal no rate
// ends on a whole step, and without the partial step A would miss (1 - a)^(remainder), up
// to 1e-2 here. Other rates (3, 7, 2.0000002) divide the ray evenly, into as many samples.
TEST(RaycasterTest, ConstantMediumFollowsBeerLambert) {
    Scene s(constantVolume(16, 128));
    s.net->setImageSize({33, 33});
    s.tf->keys.fromString("0 1 1 1 0.1; 1 1 1 1 0.1");
    s.rc->ertThreshold.set(1.0f);
    const std::pair<const char*, double> views[] = {
        {"eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=2.5", 16.0},
        {"eye=5 5 0;center=0 0 0;up=0 0 1;projection=orthographic;orthoHeight=2.5", 16.0 * std::sqrt(2.0)}};
    for (auto [camera, length] : views) {
        s.eep->camera.fromString(camera);
        const double expected = 1.0 - std::pow(0.9, length);
        for (float rate : {0.25f, 0.5f, 1.0f, 2.0f, 4.0f, 8.0f, 3.0f, 7.0f, 2.0000002f}) {
            s.rc->samplingRate.set(rate);
            auto rep = s.run();
            const bool fixed = rate == 0.25f || rate == 0.5f || rate == 1.0f || rate == 2.0f ||
                               rate == 4.0f || rate == 8.0f;
            EXPECT_EQ(rep.find("raycaster")->stats.at("fixedStep"), fixed ? 1.0 : 0.0) << rate;
            EXPECT_NEAR(s.grab->image.at(16, 16, 0), expected, 2e-5) << length << " rate " << rate;
            EXPECT_EQ(s.grab->image.at(16, 16, 3), 1.0f);
        }
    }
    // Whole steps and the partial one are as many samples as the even division takes.
    s.rc->countSamples.set(true);
    s.rc->samplingRate.set(2.0f);
    const double fixedSamples = s.run().find("raycaster")->stats.at("samples");
    s.rc->samplingRate.set(2.0000002f);
    const double evenSamples = s.run().find("raycaster")->stats.at("samples");
    EXPECT_EQ(fixedSamples, evenSamples);
    EXPECT_GT(fixedSamples, 0.0);
}

// The entry and exit points of the centre pixel's ray, from one pass over the back faces:
// head on (orthographic and perspective) the faces z = 1 and z = 0; a perspective camera at
// the volume's centre, the near plane (a hair in front of the eye) and the face ahead; a pixel
// beside the box has no ray.
TEST(EntryExitPointsTest, CentreRayEntersAndLeavesWhereTheBoxAndTheNearPlaneSay) {
    Scene s(constantVolume(16, 128));
    s.net->setImageSize({33, 33});
    s.tf->keys.fromString("0 1 1 1 0.1; 1 1 1 1 0.1");
    struct View {
        const char* camera;
        glm::vec3 entry, exit;
    };
    for (const View& v : {View{"eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=2.5",
                               {0.5f, 0.5f, 1.0f}, {0.5f, 0.5f, 0.0f}},
                          View{"eye=0 0 5;center=0 0 0;up=0 1 0;fovy=30;projection=perspective", {0.5f, 0.5f, 1.0f}, {0.5f, 0.5f, 0.0f}},
                          View{"eye=0 0 0;center=0 0 -1;up=0 1 0;fovy=40;projection=perspective", {0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.0f}},
                          // An orthographic camera's near plane lies behind its eye here: its
                          // rays start at the face behind the eye.
                          View{"eye=0 0 0;center=0 0 -1;up=0 1 0;projection=orthographic;orthoHeight=2.5",
                               {0.5f, 0.5f, 1.0f}, {0.5f, 0.5f, 0.0f}}}) {
        s.eep->camera.fromString(v.camera);
        s.run();
        const Image entry = s.eep->entry.data()->readImage();
        const Image exit = s.eep->exit.data()->readImage();
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(entry.at(16, 16, c), v.entry[c], 2e-3) << v.camera << " entry " << c;
            EXPECT_NEAR(exit.at(16, 16, c), v.exit[c], 1e-4) << v.camera << " exit " << c;
        }
        EXPECT_EQ(entry.at(16, 16, 3), 1.0f) << v.camera;
        EXPECT_EQ(exit.at(16, 16, 3), 1.0f) << v.camera;
    }
    s.eep->camera.fromString("eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=8");
    s.run();
    EXPECT_EQ(s.eep->entry.data()->readImage().at(1, 1, 3), 0.0f) << "beside the box";
    EXPECT_EQ(s.eep->exit.data()->readImage().at(1, 1, 3), 0.0f) << "beside the box";
}

// The image's depth is the window depth of the first sample that contributes. Seen head-on,
// the centre ray's samples lie at z = 1 - (i + 0.5) / 64 (32 voxels at rate 2); the voxels
// below k = 24 hold 200 and the TF is transparent under 0.5, so sample 15 (z = 0.758,
// interpolated value 50) adds nothing and sample 16 (z = 0.742, value 150) is the first.
// A transparent TF leaves the far plane.
TEST(RaycasterTest, DepthIsTheFirstContributingSamples) {
    auto feed = std::make_unique<VolumeFeed>();
    feed->volume = std::make_shared<Volume>(glm::ivec3(32), VoxelType::UInt8);
    for (int k = 0; k < 32; ++k)
        for (int j = 0; j < 32; ++j)
            for (int i = 0; i < 32; ++i) feed->volume->setVoxel(i, j, k, k < 24 ? 200.0 : 0.0);
    const std::shared_ptr<Volume> volume = feed->volume;
    Scene s(std::move(feed));
    s.net->setImageSize({17, 17});
    s.eep->camera.fromString("eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=2.5");
    s.tf->keys.fromString("0 1 1 1 0; 0.5 1 1 1 0; 0.6 1 1 1 0.5; 1 1 1 1 0.5");
    s.run();
    const auto centreDepth = [&] { return s.rc->image.data()->depth().readFloats(1)[8 * 17 + 8]; };
    const glm::vec4 clip = viewFrame(s.eep->camera.get(), *volume, {17, 17}).textureToClip() *
                           glm::vec4(0.5f, 0.5f, 1.0f - 16.5f / 64.0f, 1.0f);
    const float expected = clip.z / clip.w * 0.5f + 0.5f;
    EXPECT_NEAR(centreDepth(), expected, 1e-5);
    EXPECT_GT(expected, 0.0f);
    EXPECT_LT(expected, 1.0f);
    s.tf->keys.fromString("0 1 1 1 0; 1 1 1 1 0");
    s.run();
    EXPECT_EQ(centreDepth(), 1.0f);
}

// The Raycaster runs only over the rectangle around the box's projection (boxPixelRect) and
// keeps the background beyond it, clearing only what the last frame wrote there: after the
// camera moves the box into a corner, and after the background changes, the image and its
// depth are those of a fresh render of the same view, to the bit.
TEST(RaycasterTest, PixelsBeyondTheBoxKeepTheBackgroundAcrossFrames) {
    const char* wide = "eye=0.5 0.3 3.5;center=0 0 0;up=0 1 0;fovy=40";
    const char* corner = "eye=0 0 12;center=2.5 2 0;up=0 1 0;fovy=30";
    const auto render = [](Scene& s, const char* camera, const char* background) {
        s.eep->camera.fromString(camera);
        s.rc->background.fromString(background);
        s.run();
        return std::make_pair(s.grab->image, s.rc->image.data()->depth().readFloats(1));
    };
    const auto setUp = [](Scene& s) {
        s.net->setImageSize({64, 48});
        s.tf->keys.fromString(kSphereShellTF);
    };
    using Frame = std::pair<Image, std::vector<float>>;
    Frame moved, recolored, back;
    {
        Scene moving(smallSphere());  // one context at a time
        setUp(moving);
        render(moving, wide, "0.1 0.2 0.3 1");
        moved = render(moving, corner, "0.1 0.2 0.3 1");
        // The corner view leaves most of the image out of the rectangle: the clear is tested.
        const auto small = boxPixelRect(*moving.eep->entry.data()->boxToClip(), {64, 48});
        ASSERT_TRUE(small.has_value());
        EXPECT_GT((*small)[2], (*small)[0]);
        EXPECT_LT(((*small)[2] - (*small)[0]) * ((*small)[3] - (*small)[1]), 64 * 48 / 4);
        recolored = render(moving, corner, "0.5 0.4 0.3 0.8");
        back = render(moving, wide, "0.5 0.4 0.3 0.8");
    }
    for (const auto& [camera, background, got] :
         {std::tuple{corner, "0.1 0.2 0.3 1", &moved}, std::tuple{corner, "0.5 0.4 0.3 0.8", &recolored},
          std::tuple{wide, "0.5 0.4 0.3 0.8", &back}}) {
        Scene fresh(smallSphere());
        setUp(fresh);
        const Frame want = render(fresh, camera, background);
        EXPECT_EQ(got->first.pixels, want.first.pixels) << camera << ", background " << background;
        EXPECT_EQ(got->second, want.second) << camera << ", background " << background;
    }
}

// A frame that fails after the Raycaster resized its target and before its pass (here its
// shader does not compile) leaves new textures whose contents nobody wrote: the next frame
// must clear them whole, not only the bands between the old and the new rectangle. Its
// image and depth equal a fresh render's to the bit. The shaders come from a copy of the
// tree, first on LUCENT_SHADER_PATH, whose raycaster.frag is broken for the one frame.
TEST(RaycasterTest, AFrameThatFailsAfterAResizeLeavesNothingUncleared) {
    namespace fs = std::filesystem;
    const fs::path tree = fs::temp_directory_path() /
                          ("lucent-resize-" + std::to_string(::getpid()));
    fs::remove_all(tree);
    struct RemoveTree {  // also where the test throws
        fs::path path;
        ~RemoveTree() {
            std::error_code ignored;
            fs::remove_all(path, ignored);
        }
    } removeTree{tree};
    fs::copy(fs::path(LUCENT_SOURCE_DIR) / "shaders", tree, fs::copy_options::recursive);
    const fs::path frag = tree / "raycaster.frag";
    std::string good;
    {
        std::ifstream in(frag);
        good.assign(std::istreambuf_iterator<char>(in), {});
    }
    const auto writeFrag = [&](const std::string& text) { std::ofstream(frag) << text; };
    const char* corner = "eye=0 0 12;center=2.5 2 0;up=0 1 0;fovy=30";
    const auto setUp = [&](Scene& s) {
        s.tf->keys.fromString(kSphereShellTF);
        s.eep->camera.fromString(corner);
        s.rc->background.fromString("0.1 0.2 0.3 1");
    };
    Image image;
    std::vector<float> depth;
    {
        std::unique_ptr<Scene> made;
        {
            ScopedEnv path("LUCENT_SHADER_PATH", tree.c_str());
            made = std::make_unique<Scene>(smallSphere());
        }
        Scene& s = *made;
        setUp(s);
        s.net->setImageSize({64, 48});
        s.run();
        writeFrag(good + "\nthis does not compile\n");
        s.shaders.clear();
        s.net->setImageSize({80, 60});
        EvaluationReport failed = s.ev->evaluate();
        EXPECT_FALSE(failed.ok()) << "the broken shader compiled";
        writeFrag(good);
        s.shaders.clear();
        s.rc->invalidate(InvalidationLevel::InvalidResult);
        s.run();
        image = s.grab->image;
        depth = s.rc->image.data()->depth().readFloats(1);
    }
    Scene fresh(smallSphere());
    setUp(fresh);
    fresh.net->setImageSize({80, 60});
    fresh.run();
    EXPECT_EQ(image.pixels, fresh.grab->image.pixels);
    EXPECT_EQ(depth, fresh.rc->image.data()->depth().readFloats(1));
}

// From the centre of the volume, a ray straight ahead crosses half of it.
TEST(RaycasterTest, CameraInsideTheVolumeStartsRaysAtTheEye) {
    Scene s(constantVolume(16, 128));
    s.net->setImageSize({33, 33});
    s.tf->keys.fromString("0 1 1 1 0.1; 1 1 1 1 0.1");
    s.rc->ertThreshold.set(1.0f);
    s.eep->camera.fromString("eye=0 0 0;center=0 0 -1;up=0 1 0;fovy=40");
    s.run();
    EXPECT_NEAR(s.grab->image.at(16, 16, 0), 1.0 - std::pow(0.9, 8.0), 1e-3);
    for (float v : s.grab->image.pixels) ASSERT_TRUE(std::isfinite(v));
}

TEST(RaycasterTest, ChangingOnlyTheCameraRerunsOnlyWhatDependsOnIt) {
    Scene s(generatedVolume("sphere", 16));
    s.net->setImageSize({32, 32});
    s.run();
    Camera c = s.eep->camera.get();
    c.orbit(30.0f);
    s.eep->camera.set(c);
    auto rep = s.run();
    EXPECT_EQ(rep.ranNames(), (std::vector<std::string>{"eep", "raycaster", "grab"}));
    EXPECT_EQ(rep.find("source")->note, "valid");

    s.tf->keys.fromString("0 0 0 0 0; 1 1 0 0 1");
    rep = s.run();
    EXPECT_EQ(rep.ranNames(), (std::vector<std::string>{"tf", "raycaster", "grab"}));

    s.rc->samplingRate.set(3.0f);
    rep = s.run();
    EXPECT_EQ(rep.ranNames(), (std::vector<std::string>{"raycaster", "grab"}));
}

TEST(RaycasterTest, EmptyTransferFunctionGivesTheBackground) {
    Scene s(constantVolume(8, 200));
    s.net->setImageSize({16, 16});
    s.tf->keys.fromString("0 1 1 1 0; 1 1 1 1 0");
    s.rc->background.fromString("0.25 0.5 0.75 1");
    s.run();
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            ASSERT_EQ(s.grab->image.at(x, y, 0), 0.25f);
            ASSERT_EQ(s.grab->image.at(x, y, 2), 0.75f);
        }
}

TEST(RaycasterTest, CountsTheSamplesItTakes) {
    Scene s(constantVolume(16, 128));
    s.net->setImageSize({8, 8});
    s.tf->keys.fromString("0 1 1 1 0.1; 1 1 1 1 0.1");
    s.eep->camera.fromString("eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=2");
    s.rc->countSamples.set(true);
    s.rc->ertThreshold.set(1.0f);
    auto rep = s.run();
    // Every ray crosses 16 voxels at 2 samples per voxel.
    EXPECT_EQ(rep.find("raycaster")->stats.at("samples"), 64.0 * 32.0);
    // With early termination a ray stops at the sample that reaches the threshold:
    // 1 - 0.9^(k/2) >= 0.5 first at k = 14 samples.
    s.rc->ertThreshold.set(0.5f);
    rep = s.run();
    EXPECT_EQ(rep.find("raycaster")->stats.at("samples"), 64.0 * 14.0);
    EXPECT_NE(s.rc->shaderDefines().count("COUNT_SAMPLES"), 0u);
}
