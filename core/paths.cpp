#include "core/paths.h"

#include <dlfcn.h>

#include <system_error>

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

}  // namespace lucent
