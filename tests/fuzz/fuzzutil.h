#pragma once
// Shared plumbing of the fuzz targets: a private scratch folder (on tmpfs when there is one)
// for readers that take paths, and the split of one input into a header and a data file.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace lucent::fuzz {

/// Budget handed to the volume readers: far below libFuzzer's 2 GB RSS limit, so a header
/// that claims a large volume must be refused, not allocated.
constexpr std::size_t kVolumeBudget = std::size_t(64) << 20;

/// A header and a data file travel in one input, separated by this line.
constexpr std::string_view kDataMarker = "@@DATA@@\n";

inline const std::filesystem::path& scratchDir() {
    static const std::filesystem::path dir = [] {
        std::error_code ec;
        std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec)
                                         ? std::filesystem::path("/dev/shm")
                                         : std::filesystem::temp_directory_path();
        auto d = base / ("lucent-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        std::atexit([] {
            std::error_code e;
            std::filesystem::remove_all(scratchDir(), e);
        });
        return d;
    }();
    return dir;
}

/// Writes bytes to scratchDir()/name (replacing it) and returns the path.
inline std::filesystem::path writeScratch(const std::string& name, std::string_view bytes) {
    auto p = scratchDir() / name;
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) {
        std::fprintf(stderr, "fuzz: cannot write %s\n", p.c_str());
        std::abort();
    }
    return p;
}

/// Removes scratchDir()/name, so that no file of an earlier input changes this one's result.
inline void removeScratch(const std::string& name) {
    std::error_code ec;
    std::filesystem::remove(scratchDir() / name, ec);
}

struct SplitInput {
    std::string_view header;
    std::string_view data;
    bool hasData = false;
};

/// Before the first kDataMarker: the header file; after it: the data file (if any).
inline SplitInput splitInput(const std::uint8_t* bytes, std::size_t size) {
    std::string_view all(reinterpret_cast<const char*>(bytes), size);
    auto pos = all.find(kDataMarker);
    if (pos == std::string_view::npos) return {all, {}, false};
    return {all.substr(0, pos), all.substr(pos + kDataMarker.size()), true};
}

/// Fails the run with a message (libFuzzer saves the input as a crash).
[[noreturn]] inline void invariantFailed(const std::string& what) {
    std::fprintf(stderr, "fuzz invariant failed: %s\n", what.c_str());
    std::abort();
}

}  // namespace lucent::fuzz
