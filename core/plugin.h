#pragma once
// Plugins are shared libraries exporting one C entry point, lucent_plugin_descriptor(), that
// returns a descriptor whose first field is the ABI version. The loader reads and checks the
// version and ABI tag before calling anything else in the library.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/registry.h"

/// Bumped whenever a change to the installed headers (core, processors) breaks binary
/// compatibility with plugins: 3 when the Raycaster gained its `lighting` property; 4 when
/// GradientPrecompute kept its last result and ReferenceScene gathered its Blinn-Phong
/// fields into `phong`.
#define LUCENT_PLUGIN_ABI_VERSION 4u

#define LUCENT_STRINGIFY2(x) #x
#define LUCENT_STRINGIFY(x) LUCENT_STRINGIFY2(x)
#if defined(__clang__)
#define LUCENT_COMPILER_TAG "clang" LUCENT_STRINGIFY(__clang_major__)
#elif defined(__GNUC__)
#define LUCENT_COMPILER_TAG "gcc" LUCENT_STRINGIFY(__GNUC__)
#else
#define LUCENT_COMPILER_TAG "cc"
#endif
/// Compiler family and C++ standard library: plugins must match the core build.
#define LUCENT_ABI_TAG LUCENT_COMPILER_TAG "-libstdc++-cxx20"

namespace lucent {

/// What a plugin may extend while it registers.
class PluginContext {
public:
    PluginContext(ProcessorRegistry& registry, std::filesystem::path pluginFile)
        : registry_(registry), pluginFile_(std::move(pluginFile)) {}
    ProcessorRegistry& processors() { return registry_; }
    /// Adds a folder searched for the plugin's GLSL files (relative paths resolve against the
    /// folder holding the plugin library).
    void addShaderPath(const std::filesystem::path& p);
    const std::vector<std::filesystem::path>& shaderPaths() const { return shaderPaths_; }
    const std::filesystem::path& pluginFile() const { return pluginFile_; }

private:
    ProcessorRegistry& registry_;
    std::filesystem::path pluginFile_;
    std::vector<std::filesystem::path> shaderPaths_;
};

}  // namespace lucent

extern "C" {
struct LucentPluginDescriptor {
    std::uint32_t abiVersion;  // must stay the first field
    const char* abiTag;
    const char* name;
    const char* version;
    const char* description;
    void (*registerPlugin)(lucent::PluginContext& context);
};
}

/// Defines the entry point of a plugin:
///   LUCENT_PLUGIN("imageinvert", "1.0", "Inverts images", [](lucent::PluginContext& c) {
///       c.processors().add<ImageInvert>(); })
#define LUCENT_PLUGIN(Name, Version, Description, RegisterFn)                                  \
    extern "C" __attribute__((visibility("default"))) const LucentPluginDescriptor*            \
    lucent_plugin_descriptor() {                                                               \
        static const LucentPluginDescriptor descriptor{LUCENT_PLUGIN_ABI_VERSION,              \
                                                       LUCENT_ABI_TAG, Name, Version,          \
                                                       Description, RegisterFn};               \
        return &descriptor;                                                                    \
    }

namespace lucent {

struct PluginRecord {
    std::filesystem::path file;
    std::string name;
    std::string version;
    std::string description;
    std::vector<std::string> processorTypes;
    std::vector<std::filesystem::path> shaderPaths;
    bool loaded = false;
    std::string error;  // why it was refused, naming the file
};

class PluginManager {
public:
    explicit PluginManager(ProcessorRegistry& registry) : registry_(registry) {}
    /// This Lucent's own plugin folder (the build tree's modules/, or PREFIX/lib/lucent/plugins
    /// when installed), then $LUCENT_PLUGIN_PATH (colon-separated), in that order.
    static std::vector<std::filesystem::path> defaultSearchPaths();
    /// Loads one plugin library. Never throws: a refused plugin is returned with `error` set
    /// (missing file, dlopen failure, no entry point, ABI version or tag mismatch, a
    /// processor type that clashes, an exception while registering).
    PluginRecord load(const std::filesystem::path& file);
    /// Loads every *.so in the folders (missing folders are skipped); a library already
    /// loaded from an earlier folder is not loaded twice.
    std::vector<PluginRecord> loadAll(const std::vector<std::filesystem::path>& dirs);
    const std::vector<PluginRecord>& plugins() const { return plugins_; }
    /// Shader folders contributed by all loaded plugins.
    std::vector<std::filesystem::path> shaderPaths() const;

private:
    ProcessorRegistry& registry_;
    std::vector<PluginRecord> plugins_;
};

}  // namespace lucent
