#pragma once
// Shared plumbing of the `lucent` commands: argument parsing and the runtime (GL context,
// shaders, registry, plugins) every command that evaluates networks sets up.
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/gl/glcontext.h"
#include "core/gl/shadermanager.h"
#include "core/plugin.h"
#include "core/registry.h"

namespace lucent::cli {

/// A mistake in the command line: printed with the command's usage hint, exit code 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Walks argv; options are "--name value" or "--name=value".
class Args {
public:
    Args(std::string command, std::vector<std::string> args)
        : command_(std::move(command)), args_(std::move(args)) {}
    bool done() const { return pos_ >= args_.size(); }
    const std::string& peek() const { return args_[pos_]; }
    /// If the next argument is --name (or --name=...), consumes it.
    bool flag(const std::string& name);
    /// A switch without a value (--json, --timing, --help): "--name=x" is a UsageError.
    bool toggle(const std::string& name);
    /// After flag(): the option's value (from "=..." or the next argument).
    std::string value(const std::string& name);
    std::string positional();
    [[noreturn]] void unknown();
    const std::string& command() const { return command_; }

private:
    std::string command_;
    std::vector<std::string> args_;
    std::size_t pos_ = 0;
    std::optional<std::string> inlineValue_;
};

int parsePositiveInt(const std::string& s, const std::string& what, int max);
double parseNumber(const std::string& s, const std::string& what);
glm::ivec2 parseSize(const std::string& s);
/// The value of --gl: osmesa or egl (UsageError naming both otherwise).
GLBackend parseGLOption(const std::string& s);

/// Registry with built-ins and plugins, loaded from the default paths plus extra folders.
struct Runtime {
    ProcessorRegistry registry;
    std::unique_ptr<PluginManager> plugins;
    std::unique_ptr<GLContext> gl;
    std::unique_ptr<ShaderManager> shaders;
    std::vector<std::string> pluginErrors;

    void loadPlugins(const std::vector<std::filesystem::path>& extraDirs);
    /// Creates the GL context and the shader manager (with plugin shader paths).
    void startGL(GLBackend backend);
};

int runCommand(Args& args);
int validateCommand(Args& args);
int listCommand(Args& args);
int infoCommand(Args& args);
int compareCommand(Args& args);
int sweepCommand(Args& args);
int gradientsCommand(Args& args);
int benchCommand(Args& args);
int colorBleedingCommand(Args& args);  // apps/lucent/colorbleeding.cpp

}  // namespace lucent::cli
