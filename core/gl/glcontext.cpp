#include "core/gl/glcontext.h"
#include "core/memorybudget.h"

#include <atomic>

#include <GL/glew.h>

#include <optional>
#include <sstream>

#include "core/gl/glcontextbackends.h"

namespace lucent {

namespace {

const char* errorName(GLenum e) {
    switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    default: return "unknown GL error";
    }
}

const char* debugTypeName(GLenum t) {
    switch (t) {
    case GL_DEBUG_TYPE_ERROR: return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR: return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR: return "undefined behavior";
    case GL_DEBUG_TYPE_PORTABILITY: return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE: return "performance";
    default: return "other";
    }
}

void GLAPIENTRY debugCallback(GLenum /*source*/, GLenum type, GLuint id, GLenum severity,
                              GLsizei length, const GLchar* message, const void* user) {
    if (severity != GL_DEBUG_SEVERITY_HIGH && severity != GL_DEBUG_SEVERITY_MEDIUM) return;
    auto* ctx = static_cast<GLContext*>(const_cast<void*>(user));
    std::ostringstream s;
    s << (ctx->activeLabel().empty() ? std::string("GL") : ctx->activeLabel()) << ": GL "
      << debugTypeName(type) << " (" << (severity == GL_DEBUG_SEVERITY_HIGH ? "high" : "medium")
      << ", id " << id << "): "
      << (length >= 0 ? std::string(message, static_cast<std::size_t>(length))
                      : std::string(message));
    ctx->appendDebugMessage(s.str());
}

// Which backend GLEW's pointers currently belong to (process-wide, like GLEW itself).
std::optional<GLBackend> g_glewBackend;

}  // namespace

const char* glBackendName(GLBackend b) {
    switch (b) {
    case GLBackend::OSMesa: return "osmesa";
    case GLBackend::EGL: return "egl";
    }
    return "?";
}

GLBackend parseGLBackend(const std::string& s) {
    if (s == "osmesa") return GLBackend::OSMesa;
    if (s == "egl") return GLBackend::EGL;
    throw std::invalid_argument("unknown GL backend '" + s + "' (allowed: osmesa, egl)");
}

namespace {
std::atomic<std::uint64_t> nextSerial{1};
thread_local std::uint64_t currentContextSerial = 0;
}  // namespace

GLContext::GLContext() : serial_(nextSerial++) {}

GLContext::~GLContext() {
    if (currentContextSerial == serial_) currentContextSerial = 0;
}

std::uint64_t GLContext::currentSerial() { return currentContextSerial; }

void GLContext::markCurrent() { currentContextSerial = serial_; }

std::unique_ptr<GLContext> GLContext::create(GLBackend backend) {
    std::unique_ptr<GLContext> ctx = backend == GLBackend::OSMesa ? detail::createOSMesaContext()
                                                                  : detail::createEGLContext();
    detail::installDebugCallback(*ctx);
    // Drivers that report their dedicated memory set the default GPU budget (llvmpipe does not:
    // its textures live in host memory, and the default stays a share of physical memory).
    if (GLEW_NVX_gpu_memory_info) {
        GLint kib = 0;
        glGetIntegerv(GL_GPU_MEMORY_INFO_DEDICATED_VIDMEM_NVX, &kib);
        if (kib > 0) setGpuMemoryReported(std::uint64_t(kib) * 1024);
    } else if (GLEW_ATI_meminfo) {
        GLint info[4] = {0, 0, 0, 0};  // free texture memory in KiB first
        glGetIntegerv(GL_TEXTURE_FREE_MEMORY_ATI, info);
        if (info[0] > 0) setGpuMemoryReported(std::uint64_t(info[0]) * 1024);
    }
    glGetError();
    return ctx;
}

std::string GLContext::version() const {
    const GLubyte* s = glGetString(GL_VERSION);
    return s ? reinterpret_cast<const char*>(s) : "";
}

std::string GLContext::renderer() const {
    const GLubyte* s = glGetString(GL_RENDERER);
    return s ? reinterpret_cast<const char*>(s) : "";
}

bool GLContext::isLlvmpipe() const { return renderer().find("llvmpipe") != std::string::npos; }

bool GLContext::isSoftware() const {
    return isLlvmpipe() || renderer().find("softpipe") != std::string::npos;
}

std::optional<int> GLContext::loopIterationLimit() const {
    if (isLlvmpipe()) return kLlvmpipeLoopLimit;
    return std::nullopt;
}

std::string GLContext::checkErrors() {
    std::string errors;
    // Bounded: a lost context may report errors forever.
    for (int i = 0; i < 32; ++i) {
        GLenum e = glGetError();
        if (e == GL_NO_ERROR) break;
        if (!errors.empty()) errors += ", ";
        errors += errorName(e);
    }
    if (errors.empty()) return "";
    return (label_.empty() ? std::string("GL") : label_) + ": " + errors;
}

std::string GLContext::takeDebugMessages() {
    std::string m;
    m.swap(debugMessages_);
    return m;
}

void GLContext::appendDebugMessage(const std::string& m) {
    if (!debugMessages_.empty()) debugMessages_ += '\n';
    debugMessages_ += m;
}

namespace detail {

void ensureGlewFor(GLBackend b) {
    if (g_glewBackend == b) return;
    glewExperimental = GL_TRUE;
    GLenum rc = glewInit();
    // 3 (no GLX 1.2) under OSMesa and 4 (no GLX display) under EGL only mean GLEW's GLX part
    // failed; the GL part is what counts.
    if (rc != GLEW_OK && rc != GLEW_ERROR_GLX_VERSION_11_ONLY && rc != GLEW_ERROR_NO_GLX_DISPLAY) {
        g_glewBackend.reset();
        throw GLError(std::string("glewInit failed for the ") + glBackendName(b) +
                      " backend: " + reinterpret_cast<const char*>(glewGetErrorString(rc)));
    }
    if (!GLEW_VERSION_4_5) {
        g_glewBackend.reset();
        const GLubyte* v = glGetString(GL_VERSION);
        throw GLError(std::string("the ") + glBackendName(b) +
                      " backend gives no OpenGL 4.5 (GL_VERSION: " +
                      (v ? reinterpret_cast<const char*>(v) : "none") + ")");
    }
    g_glewBackend = b;
}

void forgetGlew(GLBackend b) {
    if (g_glewBackend == b) g_glewBackend.reset();
}

void installDebugCallback(GLContext& ctx) {
    if (!GLEW_KHR_debug && !GLEW_VERSION_4_3) return;
    glEnable(GL_DEBUG_OUTPUT);
    // Synchronous, so the label active at the failing call is the one reported.
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(debugCallback, &ctx);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}

}  // namespace detail
}  // namespace lucent
