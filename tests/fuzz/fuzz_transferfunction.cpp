// libFuzzer target: the transfer function readers (core/transferfunction.cpp): the input as a
// Lucent .tf text file, as a Voreen .tfi XML file, and as the inline property string. Checks:
// refusals are lucent::Error; an accepted function has sorted keys in [0,1] and survives
// transferFunctionToString -> transferFunctionFromString exactly.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/transferfunction.h"
#include "tests/fuzz/fuzzutil.h"

using namespace lucent;

namespace {

void check(const TransferFunction& tf) {
    const auto& keys = tf.keys();
    if (keys.empty()) fuzz::invariantFailed("a transfer function without keys");
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (!(keys[i].x >= 0.0f && keys[i].x <= 1.0f)) fuzz::invariantFailed("key outside [0,1]");
        if (i && keys[i].x < keys[i - 1].x) fuzz::invariantFailed("keys not sorted");
        for (int c = 0; c < 4; ++c)
            if (!(keys[i].rgba[c] >= 0.0f && keys[i].rgba[c] <= 1.0f))
                fuzz::invariantFailed("channel outside [0,1]");
    }
    for (double x : {-1.0, 0.0, 0.25, 0.5, 0.999, 1.0, 2.0}) {
        glm::dvec4 s = tf.sample(x);
        for (int c = 0; c < 4; ++c)
            if (!std::isfinite(s[c])) fuzz::invariantFailed("non-finite sample");
    }
    std::string text = transferFunctionToString(tf);
    TransferFunction back;
    try {
        back = transferFunctionFromString(text);
    } catch (const std::exception& e) {
        fuzz::invariantFailed("'" + text + "' does not read back: " + e.what());
    }
    if (!(back == tf)) fuzz::invariantFailed("'" + text + "' reads back as a different function");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view bytes(reinterpret_cast<const char*>(data), size);
    for (const char* name : {"f.tf", "f.tfi"}) {
        auto path = fuzz::writeScratch(name, bytes);
        try {
            check(readTransferFunction(path.string()));
        } catch (const Error&) {
        }
    }
    try {
        check(transferFunctionFromString(std::string(bytes)));
    } catch (const Error&) {
    }
    return 0;
}
