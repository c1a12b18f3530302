#pragma once
// Loads GLSL programs from files on search paths: resolves #include, injects feature
// #defines, maps driver errors back to file:line, and caches built programs.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/gl/glprogram.h"

namespace lucent {

/// $LUCENT_SHADER_PATH entries (colon-separated), then the source tree's shaders/, then the
/// installed share/lucent/shaders.
std::vector<std::filesystem::path> defaultShaderPaths();

struct ProgramSpec {
    // File names relative to the search paths; empty means the stage is absent.
    std::string vertex;
    std::string fragment;
    std::string compute;
    /// Emitted as "#define NAME VALUE" (VALUE may be empty) after #version, sorted by name.
    std::map<std::string, std::string> defines;

    /// "vertex 'a.vert', fragment 'b.frag', defines {A=1, B}" for messages.
    std::string describe() const;
};

class ShaderManager {
public:
    explicit ShaderManager(std::vector<std::filesystem::path> searchPaths = defaultShaderPaths());

    /// Search paths are set up before use; the mutex guards only the cache.
    void addSearchPath(std::filesystem::path p);
    const std::vector<std::filesystem::path>& searchPaths() const { return searchPaths_; }

    /// The built program of spec; the same object while files and defines are unchanged (a
    /// changed file builds a new one). Needs a current GL context. Throws ShaderError naming
    /// the program's files and defines, with errors mapped to "path:line: error: ...".
    std::shared_ptr<Program> program(const ProgramSpec& spec);

    /// The source handed to the driver for one file (exposed for tests and debugging).
    std::string preprocess(const std::string& file,
                           const std::map<std::string, std::string>& defines = {}) const;

    /// Full path of a stage file on the search paths; throws ShaderError when absent.
    std::filesystem::path resolve(const std::string& file) const;

    /// Drops the cache. Call while the context that built the programs is still current.
    void clear();
    std::size_t cacheSize() const;

    /// Preprocessed source plus the file behind each GLSL source-string number.
    struct Source {
        std::string text;
        std::vector<std::filesystem::path> files;
    };
    Source preprocessSource(const std::filesystem::path& file,
                            const std::map<std::string, std::string>& defines) const;
    /// Rewrites Mesa-style "S:L(C): msg" lines of a driver log to "file:L: msg".
    static std::string mapLog(const std::string& log, const std::vector<std::filesystem::path>& files);

private:
    struct Entry {
        std::uint64_t contentHash = 0;
        std::shared_ptr<Program> program;
    };

    std::vector<std::filesystem::path> searchPaths_;
    mutable std::mutex mutex_;
    std::map<std::string, Entry> cache_;
};

}  // namespace lucent
