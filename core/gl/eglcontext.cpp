// EGL backend: a surfaceless 4.5 core context (Mesa's surfaceless platform, or the device
// platform, which is also the path on NVIDIA machines).
#include <GL/glew.h>
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <map>
#include <mutex>
#include <string>

#include "core/gl/glcontextbackends.h"

namespace lucent {
namespace {

std::string eglErrorName(EGLint e) {
    switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    default: return "EGL error 0x" + [&] {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%x", static_cast<unsigned>(e));
        return std::string(buf);
    }();
    }
}

[[noreturn]] void fail(const std::string& what) {
    throw GLError("EGL: " + what + " (" + eglErrorName(eglGetError()) + ")");
}

// eglTerminate destroys every context of a display, and displays are shared per platform
// and device: count our contexts and terminate with the last one.
std::mutex g_displayMutex;
std::map<EGLDisplay, int> g_displayUsers;

EGLDisplay openDisplay() {
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) fail("eglGetPlatformDisplayEXT is not available");

    std::string tried;
    EGLDisplay dpy = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, &major, &minor)) return dpy;
    tried += "surfaceless: " + eglErrorName(eglGetError());

    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (queryDevices) {
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (queryDevices(16, devices, &count)) {
            for (EGLint i = 0; i < count; ++i) {
                dpy = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, &major, &minor)) return dpy;
            }
            tried += ", devices: " + std::to_string(count) + " found, none initialized";
        }
    } else {
        tried += ", eglQueryDevicesEXT not available";
    }
    throw GLError("EGL: no usable display (" + tried + ")");
}

class EGLGLContext final : public GLContext {
public:
    EGLGLContext() {
        dpy_ = openDisplay();
        {
            std::lock_guard lock(g_displayMutex);
            ++g_displayUsers[dpy_];
        }
        try {
            init();
            makeCurrent();
        } catch (...) {
            release();
            throw;
        }
    }
    ~EGLGLContext() override { release(); }

    GLBackend backend() const override { return GLBackend::EGL; }

    void makeCurrent() override {
        if (!eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_))
            fail("eglMakeCurrent without a surface failed");
        const GLBackend b = GLBackend::EGL;
        detail::setCurrentBackend(&b);
        detail::ensureGlewFor(b);
        markCurrent();
    }

private:
    void init() {
        if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed");
        const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                        EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                        EGL_ALPHA_SIZE, 8, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        if (!eglChooseConfig(dpy_, configAttribs, &config, 1, &count) || count < 1) {
            // Some platforms have only surface-less configs; any GL-capable one will do.
            const EGLint anyGL[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0,
                                    EGL_NONE};
            if (!eglChooseConfig(dpy_, anyGL, &config, 1, &count) || count < 1)
                fail("no EGL config supports desktop OpenGL");
        }
        const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4,
                                         EGL_CONTEXT_MINOR_VERSION, 5,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
        ctx_ = eglCreateContext(dpy_, config, EGL_NO_CONTEXT, contextAttribs);
        if (ctx_ == EGL_NO_CONTEXT) fail("eglCreateContext for OpenGL 4.5 core failed");
    }

    void release() {
        if (dpy_ == EGL_NO_DISPLAY) return;
        if (ctx_ != EGL_NO_CONTEXT) {
            if (eglGetCurrentContext() == ctx_) {
                eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
                detail::setCurrentBackend(nullptr);
            }
            eglDestroyContext(dpy_, ctx_);
            ctx_ = EGL_NO_CONTEXT;
            detail::forgetGlew(GLBackend::EGL);
        }
        std::lock_guard lock(g_displayMutex);
        if (--g_displayUsers[dpy_] == 0) {
            g_displayUsers.erase(dpy_);
            eglTerminate(dpy_);
        }
        dpy_ = EGL_NO_DISPLAY;
    }

    EGLDisplay dpy_ = EGL_NO_DISPLAY;
    EGLContext ctx_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GLContext> detail::createEGLContext() {
    return std::make_unique<EGLGLContext>();
}

}  // namespace lucent
