// OSMesa backend, and the glXGetProcAddressARB shim that makes Debian's GLX-only GLEW work
// with it (see shared/STACK.md).
#include <GL/glew.h>
// glew.h undefines GLAPI, which osmesa.h needs.
#ifndef GLAPI
#define GLAPI extern
#endif
#include <GL/osmesa.h>

#include <dlfcn.h>

#include <cstring>
#include <vector>

#include "core/gl/glcontextbackends.h"

namespace {

// 0: none of ours, 1: OSMesa, 2: EGL. Per thread, as GL currency is.
thread_local int t_currentBackend = 0;

using GetProcFn = void (*(*)(const unsigned char*))();

}  // namespace

namespace lucent::detail {

void setCurrentBackend(const GLBackend* b) {
    t_currentBackend = !b ? 0 : (*b == GLBackend::OSMesa ? 1 : 2);
}

}  // namespace lucent::detail

// GLEW resolves every function, even glGetString, through glXGetProcAddressARB; glvnd's
// stubs do nothing under OSMesa. This definition, exported from lucent_core, comes first in
// the global lookup order and answers through OSMesa while one of our OSMesa contexts is
// current. glX* names get null so GLEW's GLX part gives up cleanly.
extern "C" __attribute__((visibility("default"))) void (*glXGetProcAddressARB(
    const unsigned char* name))() {
    if (t_currentBackend == 1 && OSMesaGetCurrentContext()) {
        const char* n = reinterpret_cast<const char*>(name);
        if (std::strncmp(n, "glX", 3) == 0) return nullptr;
        return reinterpret_cast<void (*)()>(OSMesaGetProcAddress(n));
    }
    static GetProcFn next =
        reinterpret_cast<GetProcFn>(dlsym(RTLD_NEXT, "glXGetProcAddressARB"));
    return next ? next(name) : nullptr;
}

namespace lucent {
namespace {

class OSMesaGLContext final : public GLContext {
public:
    OSMesaGLContext() {
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                               OSMESA_DEPTH_BITS, 0,
                               OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION, 4,
                               OSMESA_CONTEXT_MINOR_VERSION, 5,
                               0};
        ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!ctx_) throw GLError("OSMesaCreateContextAttribs failed to create a 4.5 core context");
        // Everything renders into FBOs; the default framebuffer only has to exist.
        buffer_.resize(kSize * kSize * 4);
        try {
            makeCurrent();
        } catch (...) {
            release();
            throw;
        }
    }
    ~OSMesaGLContext() override { release(); }

    GLBackend backend() const override { return GLBackend::OSMesa; }

    void makeCurrent() override {
        if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize))
            throw GLError("OSMesaMakeCurrent failed");
        const GLBackend b = GLBackend::OSMesa;
        detail::setCurrentBackend(&b);
        detail::ensureGlewFor(b);
        markCurrent();
    }

private:
    static constexpr int kSize = 16;

    void release() {
        if (!ctx_) return;
        if (OSMesaGetCurrentContext() == ctx_) {
            OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
            detail::setCurrentBackend(nullptr);
        }
        OSMesaDestroyContext(ctx_);
        ctx_ = nullptr;
        // A later OSMesa context must resolve its own pointers.
        detail::forgetGlew(GLBackend::OSMesa);
    }

    OSMesaContext ctx_ = nullptr;
    std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GLContext> detail::createOSMesaContext() {
    return std::make_unique<OSMesaGLContext>();
}

}  // namespace lucent
