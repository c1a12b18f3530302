#include "core/plugin.h"

#include <dlfcn.h>

#include <algorithm>

#include "core/error.h"
#include "core/paths.h"

#ifndef LUCENT_BUILD_PLUGIN_DIR
#define LUCENT_BUILD_PLUGIN_DIR ""
#endif
#ifndef LUCENT_INSTALL_PREFIX
#define LUCENT_INSTALL_PREFIX "/usr/local"
#endif

namespace lucent {

void PluginContext::addShaderPath(const std::filesystem::path& p) {
    shaderPaths_.push_back(p.is_absolute() ? p : pluginFile_.parent_path() / p);
}

std::vector<std::filesystem::path> PluginManager::defaultSearchPaths() {
    std::vector<std::filesystem::path> out;
    // The plugins that belong to this Lucent come first: the build tree's modules folder,
    // or PREFIX/lib/lucent/plugins of an installed (possibly moved) tree.
    std::filesystem::path prefix = installPrefix();
    if (prefix.empty()) {
        if (std::string(LUCENT_BUILD_PLUGIN_DIR).size()) out.emplace_back(LUCENT_BUILD_PLUGIN_DIR);
    } else {
        out.push_back(prefix / "lib/lucent/plugins");
    }
    for (auto& dir : environmentPathList("LUCENT_PLUGIN_PATH")) out.push_back(dir);
    return out;
}

PluginRecord PluginManager::load(const std::filesystem::path& file) {
    PluginRecord rec;
    rec.file = file;
    auto refuse = [&](const std::string& why) {
        rec.error = "plugin " + file.string() + ": " + why;
        plugins_.push_back(rec);
        return rec;
    };
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return refuse("file not found");
    for (auto& p : plugins_)
        if (p.loaded && std::filesystem::equivalent(p.file, file, ec))
            return refuse("already loaded");

    // RTLD_LOCAL keeps one plugin's symbols from resolving another's.
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* err = dlerror();
        return refuse(std::string("cannot be loaded: ") + (err ? err : "unknown dlopen error"));
    }
    using EntryFn = const LucentPluginDescriptor* (*)();
    auto entry = reinterpret_cast<EntryFn>(dlsym(handle, "lucent_plugin_descriptor"));
    if (!entry) {
        dlclose(handle);
        return refuse("no entry point 'lucent_plugin_descriptor' (not a Lucent plugin, or "
                      "built without LUCENT_PLUGIN(...))");
    }
    const LucentPluginDescriptor* d = entry();
    if (!d) {
        dlclose(handle);
        return refuse("entry point returned no descriptor");
    }
    // Copy what the messages need: after dlclose the descriptor is gone.
    const std::uint32_t abi = d->abiVersion;
    if (abi != LUCENT_PLUGIN_ABI_VERSION) {
        dlclose(handle);
        return refuse("built for plugin ABI version " + std::to_string(abi) +
                      ", but this Lucent has ABI version " +
                      std::to_string(LUCENT_PLUGIN_ABI_VERSION) + "; rebuild the plugin");
    }
    // Only a matching ABI version guarantees the rest of the layout.
    const std::string tag = d->abiTag ? d->abiTag : "";
    if (tag != LUCENT_ABI_TAG) {
        dlclose(handle);
        return refuse("built with ABI tag '" + tag + "', but this Lucent has '" +
                      std::string(LUCENT_ABI_TAG) + "'; rebuild the plugin with the same compiler");
    }
    rec.name = d->name ? d->name : file.stem().string();
    rec.version = d->version ? d->version : "";
    rec.description = d->description ? d->description : "";
    if (!d->registerPlugin) {
        dlclose(handle);
        return refuse("descriptor has no register function");
    }

    // Register into a scratch registry first, so a failing plugin leaves no half-registered
    // types behind.
    ProcessorRegistry scratch;
    scratch.setDefaultOrigin(file.string());
    PluginContext ctx(scratch, std::filesystem::absolute(file));
    try {
        d->registerPlugin(ctx);
        for (auto* f : scratch.entries())
            if (registry_.has(f->info.type))
                throw Error("processor type '" + f->info.type + "' is already registered by " +
                            registry_.find(f->info.type)->origin);
    } catch (const std::exception& e) {
        // The library stays loaded: code it ran may have left objects referring to it.
        return refuse(std::string("registration failed: ") + e.what());
    } catch (...) {
        return refuse("registration failed with an exception that is not a std::exception");
    }
    for (auto* f : scratch.entries()) {
        ProcessorFactory copy = *f;
        copy.origin = file.string();
        rec.processorTypes.push_back(copy.info.type);
        registry_.add(std::move(copy));
    }
    rec.shaderPaths = ctx.shaderPaths();
    rec.loaded = true;
    // The handle is never closed: processors created from it hold code in the library.
    plugins_.push_back(rec);
    return rec;
}

std::vector<PluginRecord> PluginManager::loadAll(const std::vector<std::filesystem::path>& dirs) {
    std::vector<PluginRecord> out;
    for (auto& dir : dirs) {
        std::error_code ec;
        if (!std::filesystem::is_directory(dir, ec)) continue;
        std::vector<std::filesystem::path> files;
        for (auto& e : std::filesystem::directory_iterator(dir, ec))
            if (e.is_regular_file() && e.path().extension() == ".so") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (auto& f : files) {
            bool seen = false;
            for (auto& p : plugins_)
                if (p.loaded && p.file.filename() == f.filename()) seen = true;
            if (!seen) out.push_back(load(f));
        }
    }
    return out;
}

std::vector<std::filesystem::path> PluginManager::shaderPaths() const {
    std::vector<std::filesystem::path> out;
    for (auto& p : plugins_)
        if (p.loaded) out.insert(out.end(), p.shaderPaths.begin(), p.shaderPaths.end());
    return out;
}

}  // namespace lucent
