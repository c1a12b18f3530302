// libFuzzer target: the `lucent run --set` parser (core/setspec.cpp, applySetting) and every
// property's fromString, on a network holding one processor of each built-in type and FuzzAll,
// with linked cameras. The input is one "processor.property=value" per line. Checks: a refusal
// is an lucent::Error; a value that was accepted survives toString -> fromString unchanged, and
// linked cameras stay equal.
#include <string>
#include <vector>

#include "core/network.h"
#include "core/property.h"
#include "core/setspec.h"
#include "core/strutil.h"
#include "tests/fuzz/fuzzprocessors.h"
#include "tests/fuzz/fuzzutil.h"

using namespace lucent;

namespace {

std::unique_ptr<Network> makeNetwork() {
    const ProcessorRegistry& reg = fuzz::registry();
    auto net = std::make_unique<Network>();
    const std::pair<const char*, const char*> procs[] = {
        {"VolumeSource", "source"},       {"TransferFunction", "tf"},
        {"EntryExitPoints", "eep"},       {"Raycaster", "raycaster"},
        {"ReferenceRaycaster", "reference"}, {"GradientPrecompute", "gradients"},
        {"ImageWriter", "writer"},        {"FuzzAll", "all"},
    };
    for (auto& [type, name] : procs)
        if (reg.has(type)) net->addProcessor(reg.create(type), name);
    net->link(net->findProperty("eep.camera"), net->findProperty("raycaster.camera"));
    net->link(net->findProperty("raycaster.camera"), net->findProperty("all.camera"));
    return net;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    auto net = makeNetwork();
    std::string all(reinterpret_cast<const char*>(data), size);
    for (const std::string& spec : split(all, '\n')) {
        Property* prop = nullptr;
        try {
            prop = &applySetting(*net, spec);
        } catch (const Error&) {
            continue;
        }
        const std::string text = prop->toString();
        try {
            prop->fromString(text);
        } catch (const std::exception& e) {
            fuzz::invariantFailed("'" + prop->path() + "' refuses its own text form '" + text +
                                  "': " + e.what());
        }
        if (prop->toString() != text)
            fuzz::invariantFailed("'" + prop->path() + "' text form changes on a round trip: '" + text +
                                  "' -> '" + prop->toString() + "'");
    }
    std::string a = net->findProperty("eep.camera").toString();
    if (net->findProperty("raycaster.camera").toString() != a || net->findProperty("all.camera").toString() != a)
        fuzz::invariantFailed("linked cameras differ");
    return 0;
}
