#pragma once
// One headless OpenGL 4.5 core context behind a small interface, with two backends:
// OSMesa (default) and EGL surfaceless. After create() the context is current and GLEW is
// initialized, so any GL call works.
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace lucent {

class GLError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class GLBackend { OSMesa, EGL };

/// Mesa's llvmpipe ends every loop of a shader invocation once its loops together have run
/// this many iterations, counted per SIMD group of invocations (docs/performance.md,
/// "llvmpipe's loop limit").
inline constexpr int kLlvmpipeLoopLimit = 65535;

/// "osmesa" / "egl"; parse throws std::invalid_argument naming the allowed values.
const char* glBackendName(GLBackend b);
GLBackend parseGLBackend(const std::string& s);

class GLContext {
public:
    GLContext();
    virtual ~GLContext();
    /// Creates a 4.5 core context, makes it current, initializes GLEW, installs the
    /// KHR_debug callback. Throws GLError with the reason when any step fails.
    static std::unique_ptr<GLContext> create(GLBackend backend = GLBackend::OSMesa);

    virtual GLBackend backend() const = 0;
    virtual void makeCurrent() = 0;
    std::string version() const;   // GL_VERSION
    std::string renderer() const;  // GL_RENDERER
    /// Mesa's llvmpipe, which runs the shaders on the CPU: loops and branches are masks, and
    /// its loop limit holds (loopIterationLimit).
    bool isLlvmpipe() const;
    /// A rasterizer in software (llvmpipe, softpipe): CPU code may beat its compute shaders.
    bool isSoftware() const;
    /// The iterations after which the driver ends a shader's loop, where it has such a limit
    /// (llvmpipe: kLlvmpipeLoopLimit); nothing elsewhere.
    std::optional<int> loopIterationLimit() const;

    /// Label used for KHR_debug messages and glGetError reports, normally the processor
    /// being run ("'rc' (Raycaster)"). The evaluator sets it around each processor.
    void setActiveLabel(std::string label) { label_ = std::move(label); }
    const std::string& activeLabel() const { return label_; }

    /// Drains glGetError and returns "" or a message naming the label and the errors.
    std::string checkErrors();
    /// KHR_debug messages of severity medium/high received since the last call, each
    /// prefixed with the active label at the time; clears the list.
    std::string takeDebugMessages();
    void appendDebugMessage(const std::string& m);

    /// A number unique to this context for the life of the process.
    std::uint64_t serial() const { return serial_; }
    /// The serial of the context current on this thread (0: none). Objects that cache GL
    /// resources across evaluations (volume and transfer-function textures) compare it with
    /// the serial they were created under, so a new context never sees stale names.
    static std::uint64_t currentSerial();

protected:
    /// Backends call this whenever they make their context current.
    void markCurrent();

private:
    std::uint64_t serial_;
    std::string label_;
    std::string debugMessages_;
};

}  // namespace lucent
