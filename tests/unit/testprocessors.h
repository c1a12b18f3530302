#pragma once
// CPU-only processors for framework tests: numbers flow from sources through adders to sinks.
#include <stdexcept>
#include <string>
#include <vector>

#include "core/processor.h"
#include "core/properties.h"
#include "core/registry.h"

namespace lucent::test {

struct Number {
    double value = 0.0;
};
struct Text {
    std::string value;
};

}  // namespace lucent::test

namespace lucent {
template <> struct PortTraits<test::Number> {
    static constexpr const char* name = "Number";
    static constexpr const char* color = "#ffffff";
};
template <> struct PortTraits<test::Text> {
    static constexpr const char* name = "Text";
    static constexpr const char* color = "#000000";
};
}  // namespace lucent

namespace lucent::test {

/// Counts every run in a shared log, so tests can assert what ran in which order.
inline std::vector<std::string>& runLog() {
    static std::vector<std::string> log;
    return log;
}

class NumberSource : public Processor {
    LUCENT_PROCESSOR(NumberSource, "NumberSource", "Test", "Emits its value")
public:
    NumberSource() {
        addPort(out);
        addProperty(value);
        addProperty(camera);
        addProperty(mode);
    }
    bool usesImageSize() const override { return false; }
    void process(ProcessContext&) override {
        runLog().push_back(name());
        if (value.get() < 0.0f) throw std::runtime_error("negative values are refused");
        out.setData(std::make_shared<Number>(Number{value.get()}));
    }
    Outport<Number> out{"out", "the value"};
    FloatProperty value{"value", "Value", "emitted value", 1.0f, -100.0f, 100.0f};
    CameraProperty camera{"camera", "Camera", "a camera to link", Camera{}};
    OptionProperty mode{"mode", "Mode", "an option", {{"a", "A"}, {"b", "B"}}, "a",
                        InvalidationLevel::InvalidProgram};
};

class Adder : public Processor {
    LUCENT_PROCESSOR(Adder, "Adder", "Test", "Adds its inputs")
public:
    Adder() {
        addPort(a);
        addPort(b);
        addPort(sum);
        addProperty(offset);
        addProperty(camera);
    }
    void process(ProcessContext& ctx) override {
        runLog().push_back(name());
        lastLevel = ctx.level;
        lastSize = ctx.imageSize;
        double s = offset.get() + a.data()->value;
        if (b.hasData()) s += b.data()->value;
        sum.setData(std::make_shared<Number>(Number{s}));
    }
    Inport<Number> a{"a", "first"};
    Inport<Number> b{"b", "second (optional)", true};
    Outport<Number> sum{"sum", "a + b + offset"};
    FloatProperty offset{"offset", "Offset", "added", 0.0f, -100.0f, 100.0f,
                         InvalidationLevel::InvalidParameters};
    CameraProperty camera{"camera", "Camera", "a camera to link", Camera{}};
    InvalidationLevel lastLevel = InvalidationLevel::Valid;
    glm::ivec2 lastSize{0};
};

class NumberSink : public Processor {
    LUCENT_PROCESSOR(NumberSink, "NumberSink", "Test", "Records its input")
public:
    NumberSink() { addPort(in); }
    bool isSink() const override { return true; }
    void process(ProcessContext&) override {
        runLog().push_back(name());
        received = in.data()->value;
    }
    Inport<Number> in{"in", "value"};
    double received = -1.0;
};

class TextSource : public Processor {
    LUCENT_PROCESSOR(TextSource, "TextSource", "Test", "Emits text")
public:
    TextSource() { addPort(out); }
    void process(ProcessContext&) override { out.setData(std::make_shared<Text>(Text{"x"})); }
    Outport<Text> out{"out", "text"};
};

inline void registerTestProcessors(ProcessorRegistry& r) {
    r.add<NumberSource>();
    r.add<Adder>();
    r.add<NumberSink>();
    r.add<TextSource>();
}

}  // namespace lucent::test
