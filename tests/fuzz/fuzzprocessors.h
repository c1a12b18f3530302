#pragma once
// The registry of the network and --set fuzz targets: every built-in processor, plus FuzzAll,
// which holds one property of each core type (vec3 and string have no built-in user) and a
// pair of Volume ports for connections.
#include "core/datatypes.h"
#include "core/processor.h"
#include "core/properties.h"
#include "core/registry.h"
#include "processors/builtin.h"

namespace lucent::fuzz {

class FuzzAll : public Processor {
    LUCENT_PROCESSOR(FuzzAll, "FuzzAll", "Fuzz", "One property of each type")
public:
    FuzzAll() {
        addPort(in);
        addPort(out);
        addProperty(flag);
        addProperty(count);
        addProperty(amount);
        addProperty(position);
        addProperty(color);
        addProperty(mode);
        addProperty(text);
        addProperty(input);
        addProperty(output);
        addProperty(tf);
        addProperty(camera);
        addProperty(light);
    }
    void process(ProcessContext&) override {}

    Inport<Volume> in{"in", "a volume", true};
    Outport<Volume> out{"out", "a volume"};
    BoolProperty flag{"flag", "Flag", "a bool", false};
    IntProperty count{"count", "Count", "an int", 3, -1000, 1000};
    FloatProperty amount{"amount", "Amount", "a float", 0.5f, -1e30f, 1e30f};
    Vec3Property position{"position", "Position", "a vec3", glm::vec3(0.0f), glm::vec3(-1e6f),
                          glm::vec3(1e6f)};
    ColorProperty color{"color", "Color", "a color", glm::vec4(1.0f)};
    OptionProperty mode{"mode", "Mode", "an option", {{"a", "A"}, {"b", "B"}, {"c", "C"}}, "a"};
    StringProperty text{"text", "Text", "a string", "hello"};
    FileProperty input{"input", "Input", "a file to read", "", FileProperty::Mode::Open, "*"};
    FileProperty output{"output", "Output", "a file to write", "out.png", FileProperty::Mode::Save, "*"};
    TransferFunctionProperty tf{"tf", "TF", "a transfer function", TransferFunction{}};
    CameraProperty camera{"camera", "Camera", "a camera", Camera{}};
    LightProperty light{"light", "Light", "a light", Light{}};
};

inline const ProcessorRegistry& registry() {
    static const ProcessorRegistry reg = [] {
        ProcessorRegistry r;
        registerBuiltinProcessors(r);
        r.add<FuzzAll>();
        return r;
    }();
    return reg;
}

}  // namespace lucent::fuzz
