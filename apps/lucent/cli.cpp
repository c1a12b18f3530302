#include "apps/lucent/cli.h"

#include <iostream>

#include "core/error.h"
#include "core/strutil.h"
#include "processors/builtin.h"

namespace lucent::cli {

bool Args::flag(const std::string& name) {
    if (done()) return false;
    const std::string& a = args_[pos_];
    if (a == name) {
        ++pos_;
        inlineValue_.reset();
        return true;
    }
    if (a.rfind(name + "=", 0) == 0) {
        inlineValue_ = a.substr(name.size() + 1);
        ++pos_;
        return true;
    }
    return false;
}

bool Args::toggle(const std::string& name) {
    if (done()) return false;
    const std::string& a = args_[pos_];
    if (a.rfind(name + "=", 0) == 0) throw UsageError(name + " takes no value (got '" + a + "')");
    if (a != name) return false;
    ++pos_;
    return true;
}

std::string Args::value(const std::string& name) {
    if (inlineValue_) {
        std::string v = *inlineValue_;
        inlineValue_.reset();
        return v;
    }
    if (done()) throw UsageError(name + " needs a value");
    return args_[pos_++];
}

std::string Args::positional() {
    if (done()) throw UsageError("missing argument");
    return args_[pos_++];
}

void Args::unknown() {
    const std::string& a = args_[pos_];
    if (a.rfind("--", 0) == 0) throw UsageError("unknown option '" + a + "'");
    throw UsageError("unexpected argument '" + a + "'");
}

int parsePositiveInt(const std::string& s, const std::string& what, int max) {
    long long v;
    try {
        v = parseInt(s, what);
    } catch (const ValueError&) {
        throw UsageError(what + ": '" + s + "' is not an integer");
    }
    if (v < 1 || v > max)
        throw UsageError(what + ": " + s + " is out of range 1.." + std::to_string(max));
    return static_cast<int>(v);
}

double parseNumber(const std::string& s, const std::string& what) {
    try {
        return parseDouble(s, what);
    } catch (const ValueError& e) {
        throw UsageError(e.what());
    }
}

glm::ivec2 parseSize(const std::string& s) {
    auto x = s.find('x');
    if (x == std::string::npos) throw UsageError("--size: '" + s + "' is not WxH (e.g. 512x512)");
    int w = parsePositiveInt(s.substr(0, x), "--size width", 16384);
    int h = parsePositiveInt(s.substr(x + 1), "--size height", 16384);
    return {w, h};
}

GLBackend parseGLOption(const std::string& s) {
    try {
        return parseGLBackend(s);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--gl: ") + e.what());
    }
}

void Runtime::loadPlugins(const std::vector<std::filesystem::path>& extraDirs) {
    registerBuiltinProcessors(registry);
    plugins = std::make_unique<PluginManager>(registry);
    auto dirs = PluginManager::defaultSearchPaths();
    for (auto& d : extraDirs) {
        std::error_code ec;
        if (!std::filesystem::is_directory(d, ec))
            throw UsageError("--plugin-dir: '" + d.string() + "' is not a folder");
        dirs.push_back(d);
    }
    for (auto& rec : plugins->loadAll(dirs))
        if (!rec.loaded) pluginErrors.push_back(rec.error);
    for (auto& e : pluginErrors) std::cerr << "lucent: warning: " << e << "\n";
}

void Runtime::startGL(GLBackend backend) {
    gl = GLContext::create(backend);
    shaders = std::make_unique<ShaderManager>();
    for (auto& p : plugins->shaderPaths()) shaders->addSearchPath(p);
}

}  // namespace lucent::cli
