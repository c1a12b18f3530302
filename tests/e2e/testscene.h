#pragma once
// In-process scenes for GL tests: a network of the built-in processors ending in a sink that
// reads the image back, and a source for volumes made in the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "core/evaluator.h"
#include "core/gl/glcontext.h"
#include "core/gl/shadermanager.h"
#include "core/image/image.h"
#include "core/network.h"
#include "processors/entryexitpoints.h"
#include "processors/raycaster.h"
#include "processors/raytracer.h"
#include "processors/referenceraycaster.h"
#include "processors/transferfunctionsource.h"
#include "processors/volumesource.h"

namespace lucent::test {

/// A VolumeSource of one of its generators (`sphere`, `torus`, `cornell`, ...) at size^3.
inline std::unique_ptr<VolumeSource> generatedVolume(const char* name, int size) {
    auto src = std::make_unique<VolumeSource>();
    src->generator.set(name);
    src->size.set(size);
    return src;
}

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
    /// Replaces the Raycaster by a RayTracer of the same name and connections (rc then
    /// points to it).
    RayTracer& useRayTracer() {
        net->removeProcessor(*rc);
        auto& rt = add<RayTracer>(*net, "raycaster");
        net->connect(*source->outport("volume"), rt.volume);
        net->connect(tf->tf, rt.tf);
        net->connect(eep->entry, rt.entry);
        net->connect(eep->exit, rt.exit);
        net->connect(rt.image, grab->in);
        net->link(eep->camera, rt.camera);
        rc = &rt;
        return rt;
    }
};

/// source -> eep -> raycaster -> gpu, and source -> reference -> cpu, cameras linked. With
/// rayTracer the GPU side is a RayTracer (rayTracer() gives it).
struct SideBySide {
    std::unique_ptr<GLContext> gl = GLContext::create(GLBackend::OSMesa);
    ShaderManager shaders;
    std::unique_ptr<Network> net = std::make_unique<Network>();
    TransferFunctionSource* tf;
    EntryExitPoints* eep;
    Raycaster* rc;
    ReferenceRaycaster* ref;
    ImageGrab* gpu;
    ImageGrab* cpu;
    std::unique_ptr<Evaluator> ev;

    /// `raycaster`: the GPU side, a Raycaster or a subclass of it (a RayTracer, a test's probe).
    explicit SideBySide(std::unique_ptr<Processor> src,
                        std::unique_ptr<Raycaster> raycaster = std::make_unique<Raycaster>()) {
        Processor& source = net->addProcessor(std::move(src), "source");
        tf = &add<TransferFunctionSource>(*net, "tf");
        eep = &add<EntryExitPoints>(*net, "eep");
        rc = static_cast<Raycaster*>(&net->addProcessor(std::move(raycaster), "raycaster"));
        ref = &add<ReferenceRaycaster>(*net, "reference");
        gpu = &add<ImageGrab>(*net, "gpu");
        cpu = &add<ImageGrab>(*net, "cpu");
        net->connect(*source.outport("volume"), eep->volume);
        net->connect(*source.outport("volume"), rc->volume);
        net->connect(*source.outport("volume"), ref->volume);
        net->connect(tf->tf, rc->tf);
        net->connect(tf->tf, ref->tf);
        net->connect(eep->entry, rc->entry);
        net->connect(eep->exit, rc->exit);
        net->connect(rc->image, gpu->in);
        net->connect(ref->image, cpu->in);
        net->link(eep->camera, rc->camera);
        net->link(eep->camera, ref->camera);
        ev = std::make_unique<Evaluator>(*net, gl.get(), &shaders);
    }
    RayTracer& rayTracer() { return dynamic_cast<RayTracer&>(*rc); }
    ~SideBySide() {
        ev.reset();
        net.reset();
        shaders.clear();
    }
    void run() {
        auto rep = ev->evaluate();
        ASSERT_TRUE(rep.ok()) << (rep.errors.empty() ? "" : rep.errors.front());
    }
    /// The GPU at samplingRate 8 without early termination, every shared property copied
    /// by id onto the reference (what `lucent sweep --reference cpu` does).
    void configureGpu() {
        rc->property("samplingRate")->fromString("8");
        rc->property("ertThreshold")->fromString("1");
        for (Property* p : rc->properties())
            if (Property* q = ref->property(p->id())) q->fromString(p->toString());
    }
};

inline std::unique_ptr<VolumeFeed> constantVolume(int n, std::uint8_t value) {
    auto feed = std::make_unique<VolumeFeed>();
    feed->volume = std::make_shared<Volume>(glm::ivec3(n), VoxelType::UInt8);
    std::fill_n(feed->volume->as<std::uint8_t>(), feed->volume->voxelCount(), value);
    return feed;
}


}  // namespace lucent::test
