#include "core/paths.h"

#include <dlfcn.h>

#include <cstdlib>
#include <system_error>

#include "core/strutil.h"

#ifndef LUCENT_BUILD_LIB_DIR
#define LUCENT_BUILD_LIB_DIR ""
#endif

namespace lucent {

std::filesystem::path coreLibraryDirectory() {
    Dl_info info{};
    // Any symbol of this library tells the dynamic linker which file it came from.
    if (dladdr(reinterpret_cast<void*>(&coreLibraryDirectory), &info) && info.dli_fname) {
        std::error_code ec;
        auto p = std::filesystem::weakly_canonical(info.dli_fname, ec);
        if (!ec) return p.parent_path();
        return std::filesystem::path(info.dli_fname).parent_path();
    }
    return {};
}

bool runningFromBuildTree() {
    std::error_code ec;
    std::filesystem::path build(LUCENT_BUILD_LIB_DIR);
    if (build.empty()) return false;
    return std::filesystem::equivalent(coreLibraryDirectory(), build, ec);
}

std::filesystem::path installPrefix() {
    if (runningFromBuildTree()) return {};
    return coreLibraryDirectory().parent_path();
}

std::string environmentValue(const char* name) {
    const char* v = std::getenv(name);
    return v ? std::string(v) : std::string();
}

std::vector<std::filesystem::path> environmentPathList(const char* name) {
    std::vector<std::filesystem::path> out;
    for (auto& part : split(environmentValue(name), ':'))
        if (!part.empty()) out.emplace_back(part);
    return out;
}

}  // namespace lucent
