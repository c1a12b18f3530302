// In-process renders with the built-in processors: closed forms, camera inside the volume,
// and what a change re-runs.
#include <gtest/gtest.h>

#include <cmath>

#include "core/evaluator.h"
#include "core/gl/glcontext.h"
#include "core/gl/shadermanager.h"
#include "core/image/image.h"
#include "core/network.h"
#include "processors/entryexitpoints.h"
#include "processors/raycaster.h"
#include "processors/transferfunctionsource.h"
#include "processors/volumesource.h"

using namespace lucent;

namespace {

/// Feeds a volume made in the test.
class VolumeFeed : public Processor {
    LUCENT_PROCESSOR(VolumeFeed, "VolumeFeed", "Test", "a given volume")
public:
    VolumeFeed() { addPort(out); }
    void process(ProcessContext&) override { out.setData(volume); }
    Outport<Volume> out{"volume"};
    std::shared_ptr<Volume> volume;
};

class ImageGrab : public Processor {
    LUCENT_PROCESSOR(ImageGrab, "ImageGrab", "Test", "reads its input back")
public:
    ImageGrab() { addPort(in); }
    bool isSink() const override { return true; }
    void process(ProcessContext&) override { image = in.data()->readImage(); }
    Inport<RenderTarget> in{"in"};
    Image image;
};

template <class T> T& add(Network& n, const std::string& name) {
    return static_cast<T&>(n.addProcessor(std::make_unique<T>(), name));
}

struct Scene {
    std::unique_ptr<GLContext> gl = GLContext::create(GLBackend::OSMesa);
    ShaderManager shaders;
    std::unique_ptr<Network> net = std::make_unique<Network>();
    Processor* source = nullptr;
    TransferFunctionSource* tf;
    EntryExitPoints* eep;
    Raycaster* rc;
    ImageGrab* grab;
    std::unique_ptr<Evaluator> ev;

    explicit Scene(std::unique_ptr<Processor> src) {
        source = &net->addProcessor(std::move(src), "source");
        tf = &add<TransferFunctionSource>(*net, "tf");
        eep = &add<EntryExitPoints>(*net, "eep");
        rc = &add<Raycaster>(*net, "raycaster");
        grab = &add<ImageGrab>(*net, "grab");
        net->connect(*source->outport("volume"), eep->volume);
        net->connect(*source->outport("volume"), rc->volume);
        net->connect(tf->tf, rc->tf);
        net->connect(eep->entry, rc->entry);
        net->connect(eep->exit, rc->exit);
        net->connect(rc->image, grab->in);
        net->link(eep->camera, rc->camera);
        ev = std::make_unique<Evaluator>(*net, gl.get(), &shaders);
    }
    ~Scene() {
        ev.reset();
        net.reset();
        shaders.clear();
    }
    EvaluationReport run() {
        auto rep = ev->evaluate();
        EXPECT_TRUE(rep.ok()) << (rep.errors.empty() ? "" : rep.errors.front());
        return rep;
    }
};

std::unique_ptr<VolumeFeed> constantVolume(int n, std::uint8_t value) {
    auto feed = std::make_unique<VolumeFeed>();
    feed->volume = std::make_shared<Volume>(glm::ivec3(n), VoxelType::UInt8);
    std::fill_n(feed->volume->as<std::uint8_t>(), feed->volume->voxelCount(), value);
    return feed;
}

}  // namespace

// A constant medium of opacity a per voxel length: after L voxels A = 1 - (1 - a)^L
// (Beer-Lambert), whatever the sampling rate, thanks to opacity correction.
TEST(RaycasterTest, ConstantMediumFollowsBeerLambert) {
    Scene s(constantVolume(16, 128));
    s.net->setImageSize({33, 33});
    s.tf->keys.fromString("0 1 1 1 0.1; 1 1 1 1 0.1");
    s.rc->ertThreshold.set(1.0f);
    s.eep->camera.fromString("eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=2.5");
    const double expected = 1.0 - std::pow(0.9, 16.0);
    for (float rate : {0.5f, 1.0f, 2.0f, 7.0f}) {
        s.rc->samplingRate.set(rate);
        s.run();
        EXPECT_NEAR(s.grab->image.at(16, 16, 0), expected, 2e-5) << "rate " << rate;
        EXPECT_EQ(s.grab->image.at(16, 16, 3), 1.0f);
    }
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
    auto src = std::make_unique<VolumeSource>();
    src->generator.set("sphere");
    src->size.set(16);
    Scene s(std::move(src));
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
