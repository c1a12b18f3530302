#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/properties.h"
#include "core/evaluator.h"
#include "core/network.h"
#include "tests/unit/testprocessors.h"

using namespace lucent;
using namespace lucent::test;

namespace {

template <class T> T& add(Network& n, const std::string& name) {
    return static_cast<T&>(n.addProcessor(std::make_unique<T>(), name));
}

struct Chain {
    Network net;
    NumberSource* src;
    Adder* add1;
    NumberSink* sink;
    Chain() {
        src = &add<NumberSource>(net, "src");
        add1 = &add<Adder>(net, "add");
        sink = &add<NumberSink>(net, "sink");
        net.connect(src->out, add1->a);
        net.connect(add1->sum, sink->in);
    }
};

}  // namespace

TEST(NetworkTest, ConnectRefusesMismatchedTypesNamingBoth) {
    Network net;
    auto& text = add<TextSource>(net, "text");
    auto& adder = add<Adder>(net, "adder");
    try {
        net.connect(text.out, adder.a);
        FAIL() << "expected a type error";
    } catch (const Error& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("text.out"), std::string::npos) << m;
        EXPECT_NE(m.find("(Text)"), std::string::npos) << m;
        EXPECT_NE(m.find("adder.a"), std::string::npos) << m;
        EXPECT_NE(m.find("(Number)"), std::string::npos) << m;
    }
    EXPECT_TRUE(net.connections().empty());
}

TEST(NetworkTest, ConnectRefusesCyclesAndOccupiedInports) {
    Chain c;
    auto& second = add<Adder>(c.net, "second");
    c.net.connect(c.add1->sum, second.a);
    EXPECT_THROW(c.net.connect(second.sum, c.add1->b), Error);  // would close a cycle
    EXPECT_THROW(c.net.connect(c.src->out, c.add1->a), Error);  // already connected
    try {
        c.net.connect(second.sum, c.add1->b);
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos);
    }
}

TEST(NetworkTest, DuplicateAndInvalidNamesAreRefused) {
    Network net;
    add<NumberSource>(net, "a");
    EXPECT_THROW(add<NumberSource>(net, "a"), Error);
    EXPECT_THROW(add<NumberSource>(net, "has.dot"), Error);
    EXPECT_THROW(add<NumberSource>(net, ""), Error);
    EXPECT_EQ(net.uniqueName("a"), "a2");
}

TEST(NetworkTest, ValidateReportsUnconnectedRequiredInports) {
    Network net;
    auto& adder = add<Adder>(net, "adder");
    auto problems = net.validate();
    ASSERT_EQ(problems.size(), 1u);  // 'b' is optional
    EXPECT_EQ(problems[0].processor, &adder);
    EXPECT_NE(problems[0].message.find("adder.a"), std::string::npos);
}

TEST(NetworkTest, RemovingAProcessorRemovesItsConnectionsAndLinks) {
    Chain c;
    c.net.link(c.src->camera, c.add1->camera);
    c.net.removeProcessor(*c.add1);
    EXPECT_TRUE(c.net.connections().empty());
    EXPECT_TRUE(c.net.links().empty());
    EXPECT_TRUE(c.src->out.connections().empty());
    EXPECT_FALSE(c.sink->in.isConnected());
}

TEST(NetworkTest, LinksPropagateBothWaysAndCheckTypes) {
    Chain c;
    c.net.link(c.src->camera, c.add1->camera);
    Camera cam;
    cam.eye = {1, 2, 3};
    c.src->camera.set(cam);
    EXPECT_EQ(c.add1->camera.get().eye, glm::vec3(1, 2, 3));
    cam.eye = {4, 5, 6};
    c.add1->camera.set(cam);
    EXPECT_EQ(c.src->camera.get().eye, glm::vec3(4, 5, 6));
    EXPECT_THROW(c.net.link(c.src->value, c.add1->camera), Error);
}

TEST(NetworkTest, ObserversSeeChanges) {
    struct Obs : NetworkObserver {
        int added = 0, removing = 0, connected = 0, disconnected = 0, changed = 0;
        void processorAdded(Processor&) override { ++added; }
        void processorRemoving(Processor&) override { ++removing; }
        void connectionAdded(const Connection&) override { ++connected; }
        void connectionRemoved(const Connection&) override { ++disconnected; }
        void propertyChanged(Property&) override { ++changed; }
    } obs;
    Network net;
    net.addObserver(&obs);
    auto& s = add<NumberSource>(net, "s");
    auto& k = add<NumberSink>(net, "k");
    net.connect(s.out, k.in);
    s.value.set(5.0f);
    net.disconnect(s.out, k.in);
    net.removeProcessor(k);
    EXPECT_EQ(obs.added, 2);
    EXPECT_EQ(obs.connected, 1);
    EXPECT_EQ(obs.disconnected, 1);
    EXPECT_EQ(obs.changed, 1);
    EXPECT_EQ(obs.removing, 1);
    net.removeObserver(&obs);
}

TEST(EvaluatorTest, RunsInTopologicalOrderAndPrunesWhatReachesNoSink) {
    Chain c;
    auto& dangling = add<Adder>(c.net, "dangling");  // feeds no sink
    c.net.connect(c.src->out, dangling.a);
    runLog().clear();
    Evaluator ev(c.net, nullptr, nullptr);
    auto rep = ev.evaluate();
    ASSERT_TRUE(rep.ok()) << rep.errors[0];
    EXPECT_EQ(runLog(), (std::vector<std::string>{"src", "add", "sink"}));
    EXPECT_EQ(c.sink->received, 1.0);
    const ProcessorRun* d = rep.find("dangling");
    ASSERT_NE(d, nullptr);
    EXPECT_FALSE(d->scheduled);
    EXPECT_FALSE(d->ran);
    EXPECT_EQ(d->note, "pruned");
    EXPECT_FALSE(dangling.isInitialized());
}

TEST(EvaluatorTest, RerunsOnlyWhatAChangeInvalidates) {
    Chain c;
    Evaluator ev(c.net, nullptr, nullptr);
    ev.evaluate();
    runLog().clear();
    auto rep = ev.evaluate();
    EXPECT_TRUE(runLog().empty()) << "a valid network must not re-run";
    EXPECT_EQ(rep.find("src")->note, "valid");

    c.add1->offset.set(2.0f);  // only the adder and what follows
    rep = ev.evaluate();
    EXPECT_EQ(runLog(), (std::vector<std::string>{"add", "sink"}));
    EXPECT_EQ(c.sink->received, 3.0);
    EXPECT_EQ(c.add1->lastLevel, InvalidationLevel::InvalidParameters);

    runLog().clear();
    c.src->value.set(5.0f);
    ev.evaluate();
    EXPECT_EQ(runLog(), (std::vector<std::string>{"src", "add", "sink"}));
    EXPECT_EQ(c.sink->received, 7.0);
}

// The editor's interactive quality: frames at a fraction of the image size, the network
// untouched; only what uses the image size runs again (the source keeps its result).
TEST(EvaluatorTest, ImageScaleRerunsOnlyWhatUsesTheImageSize) {
    Chain c;
    c.net.setImageSize({512, 256});
    Evaluator ev(c.net, nullptr, nullptr);
    ev.evaluate();
    EXPECT_EQ(c.add1->lastSize, glm::ivec2(512, 256));
    runLog().clear();
    ev.setImageScale(0.5);
    EXPECT_EQ(ev.imageSize(), glm::ivec2(256, 128));
    ev.evaluate();
    EXPECT_EQ(runLog(), (std::vector<std::string>{"add", "sink"}));
    EXPECT_EQ(c.add1->lastSize, glm::ivec2(256, 128));
    EXPECT_EQ(c.net.imageSize(), glm::ivec2(512, 256)) << "nothing to save changed";
    runLog().clear();
    ev.setImageScale(0.5);
    ev.evaluate();
    EXPECT_TRUE(runLog().empty()) << "the same scale changes nothing";
    ev.setImageScale(1.0 / 1024.0);
    EXPECT_EQ(ev.imageSize(), glm::ivec2(1, 1)) << "never below one pixel";
    for (double bad : {0.0, -0.5, 1.5, std::nan("")})
        EXPECT_THROW(ev.setImageScale(bad), ValueError) << bad;
    ev.setImageScale(1.0);
    ev.evaluate();
    EXPECT_EQ(c.add1->lastSize, glm::ivec2(512, 256));
    // The network's own size change, likewise.
    runLog().clear();
    c.net.setImageSize({64, 64});
    ev.evaluate();
    EXPECT_EQ(runLog(), (std::vector<std::string>{"add", "sink"}));
}

TEST(EvaluatorTest, LinkedPropertyChangeRerunsBothEnds) {
    Chain c;
    c.net.link(c.src->camera, c.add1->camera);
    Evaluator ev(c.net, nullptr, nullptr);
    ev.evaluate();
    runLog().clear();
    Camera cam;
    cam.eye = {0, 1, 5};
    c.add1->camera.set(cam);
    ev.evaluate();
    EXPECT_EQ(runLog(), (std::vector<std::string>{"src", "add", "sink"}));
}

TEST(EvaluatorTest, InvalidationLevelsOnlyRise) {
    Chain c;
    Evaluator ev(c.net, nullptr, nullptr);
    ev.evaluate();
    c.src->mode.set("b");  // program level
    c.src->value.set(3.0f);  // result level: must not lower it
    EXPECT_EQ(c.src->invalidationLevel(), InvalidationLevel::InvalidProgram);
    ev.evaluate();
    EXPECT_TRUE(c.src->isValid());
}

TEST(EvaluatorTest, ProcessorExceptionsAreReportedAndTheNetworkRecovers) {
    Chain c;
    c.src->value.set(-1.0f);
    Evaluator ev(c.net, nullptr, nullptr);
    auto rep = ev.evaluate();
    ASSERT_EQ(rep.errors.size(), 1u);
    EXPECT_NE(rep.errors[0].find("'src' (NumberSource)"), std::string::npos) << rep.errors[0];
    EXPECT_NE(rep.errors[0].find("process"), std::string::npos);
    EXPECT_NE(rep.errors[0].find("negative values are refused"), std::string::npos);
    EXPECT_TRUE(rep.find("src")->failed);
    EXPECT_FALSE(rep.find("sink")->ran);
    EXPECT_NE(rep.find("sink")->note.find("upstream failed"), std::string::npos);

    c.src->value.set(2.0f);
    rep = ev.evaluate();
    EXPECT_TRUE(rep.ok());
    EXPECT_EQ(c.sink->received, 2.0);
}

TEST(EvaluatorTest, ExplicitTargetsLimitTheSchedule) {
    Chain c;
    Evaluator ev(c.net, nullptr, nullptr);
    runLog().clear();
    ev.evaluate({c.add1});
    EXPECT_EQ(runLog(), (std::vector<std::string>{"src", "add"}));
}

TEST(EvaluatorTest, UnchangedOutputsDoNotRerunDownstream) {
    struct Stable : NumberSource {
        void process(ProcessContext& ctx) override {
            runLog().push_back(name());
            if (out.hasData()) {
                ctx.outputsChanged = false;
                return;
            }
            out.setData(std::make_shared<Number>(Number{1.0}));
        }
    };
    Network net;
    auto& s = static_cast<Stable&>(net.addProcessor(std::make_unique<Stable>(), "s"));
    auto& k = add<NumberSink>(net, "k");
    net.connect(s.out, k.in);
    Evaluator ev(net, nullptr, nullptr);
    ev.evaluate();
    runLog().clear();
    s.invalidate(InvalidationLevel::InvalidResult);
    k.invalidate(InvalidationLevel::InvalidResult);
    ev.evaluate();
    EXPECT_EQ(runLog(), (std::vector<std::string>{"s", "k"}));  // k is itself invalid
    runLog().clear();
    s.invalidate(InvalidationLevel::InvalidResult);
    ev.evaluate();
    EXPECT_EQ(runLog(), (std::vector<std::string>{"s"}));
}

// A linked value the other side refuses must leave the link mechanism working.
TEST(NetworkTest, RefusedLinkedValuesDoNotBreakPropagation) {
    struct Narrow : Processor {
        LUCENT_PROCESSOR(Narrow, "Narrow", "Test", "a float with a narrow range")
    public:
        Narrow() { addProperty(v); }
        void process(ProcessContext&) override {}
        FloatProperty v{"v", "V", "", 0.0f, -1.0f, 1.0f};
    };
    Chain c;
    auto& n = static_cast<Narrow&>(c.net.addProcessor(std::make_unique<Narrow>(), "n"));
    c.net.link(c.src->value, n.v);  // src.value was 1: fine for both
    EXPECT_THROW(c.src->value.set(5.0f), ValueError);  // n.v refuses 5
    c.src->value.set(0.5f);
    EXPECT_EQ(n.v.get(), 0.5f) << "propagation must still work after a refusal";
    n.v.set(-0.25f);
    EXPECT_EQ(c.src->value.get(), -0.25f);
}

// When a processor loses its input, what it fed must notice instead of keeping a stale result.
TEST(EvaluatorTest, ClearedOutputsReachDownstream) {
    Chain c;
    Evaluator ev(c.net, nullptr, nullptr);
    ev.evaluate();
    c.net.disconnect(c.src->out, c.add1->a);
    auto rep = ev.evaluate();
    EXPECT_EQ(rep.find("add")->note, "inputs not ready");
    EXPECT_EQ(rep.find("sink")->note, "inputs not ready") << "not 'valid' with a stale value";
    EXPECT_FALSE(c.sink->in.hasData());
}

// A frame's GL time (lucent bench and sweep): processors that ran and have a time, no others.
TEST(EvaluatorTest, ReportGpuTimeSumsTheTimedRunsOnly) {
    EvaluationReport rep;
    EXPECT_FALSE(rep.gpuMs().has_value());
    ProcessorRun ran, notRun, nonsense;
    ran.ran = true;
    ran.gpuMs = 2.5;
    notRun.gpuMs = 100.0;  // a processor that was valid: no time of this frame
    nonsense.ran = true;
    nonsense.gpuMs = std::nan("");
    rep.runs = {ran, notRun, nonsense};
    EXPECT_FALSE(!rep.gpuMs());
    EXPECT_DOUBLE_EQ(*rep.gpuMs(), 2.5);
    rep.runs = {notRun, nonsense};
    EXPECT_FALSE(rep.gpuMs().has_value());
}

// Processors that keep a result while their input "has not changed" (GradientPrecompute,
// ShadowMapper, DeepShadowMapper) must see a reconnection to another source as a change,
// even where both sources have produced equally often (equal generation counters).
TEST(EvaluatorTest, ReconnectingToAnotherSourceCountsAsAChange) {
    Chain c;
    auto& other = add<NumberSource>(c.net, "other");
    other.value.set(5.0f);
    other.out.bumpGeneration();  // as often as src will have produced
    Evaluator ev(c.net, nullptr, nullptr);
    ev.evaluate();
    ASSERT_EQ(other.out.generation(), c.src->out.generation());
    EXPECT_FALSE(c.add1->a.hasChanged());
    c.net.disconnect(c.src->out, c.add1->a);
    EXPECT_FALSE(c.add1->a.hasChanged());  // nothing connected
    c.net.connect(other.out, c.add1->a);
    EXPECT_TRUE(c.add1->a.hasChanged()) << "the same generation number, but another outport";
}
