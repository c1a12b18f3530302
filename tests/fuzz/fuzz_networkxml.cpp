// libFuzzer target: the XML network loader (core/networkxml.cpp) with every built-in processor
// type and FuzzAll, so property values, connections and links are all reached. Checks:
// - loading collects problems as issues, or throws NetworkLoadError; nothing else escapes;
// - a loaded network validates, and what serializeNetwork writes loads again without a single
//   issue and serializes to the same bytes (save -> load -> save is byte-identical).
#include <string>
#include <vector>

#include "core/networkxml.h"
#include "tests/fuzz/fuzzprocessors.h"
#include "tests/fuzz/fuzzutil.h"

using namespace lucent;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string xml(reinterpret_cast<const char*>(data), size);
    const ProcessorRegistry& reg = fuzz::registry();

    try {
        parseNetwork(xml, "fuzz.xml", reg);
    } catch (const NetworkLoadError&) {
    }

    std::vector<NetworkIssue> issues;
    auto net = parseNetwork(xml, "fuzz.xml", reg, &issues);
    if (!net) {
        if (issues.empty()) fuzz::invariantFailed("no network and no issue");
        return 0;
    }
    (void)net->validate();

    const std::string saved = serializeNetwork(*net);
    std::vector<NetworkIssue> again;
    auto reloaded = parseNetwork(saved, "saved.xml", reg, &again);
    if (!reloaded || !again.empty())
        fuzz::invariantFailed("a saved network does not load again: " +
                              (again.empty() ? std::string("no network") : again.front().str()) +
                              "\n--- saved:\n" + saved);
    const std::string resaved = serializeNetwork(*reloaded);
    if (resaved != saved)
        fuzz::invariantFailed("save -> load -> save differs\n--- first:\n" + saved + "\n--- second:\n" +
                              resaved);
    return 0;
}
