#pragma once
// Private to core/gl: the two backends and what they share.
#include <memory>

#include "core/gl/glcontext.h"

namespace lucent::detail {

std::unique_ptr<GLContext> createOSMesaContext();
std::unique_ptr<GLContext> createEGLContext();

/// Which backend's context is current on this thread, so the glXGetProcAddressARB shim
/// knows whether to answer through OSMesa. Null when none of ours is.
void setCurrentBackend(const GLBackend* b);

/// GLEW's function pointers are process-wide: they must be re-resolved whenever the thread
/// switches to a context of the other backend. Throws GLError when 4.5 is missing.
void ensureGlewFor(GLBackend b);
/// Forgets the GLEW state of a backend whose last context is gone.
void forgetGlew(GLBackend b);

/// KHR_debug: enables synchronous debug output and routes messages to ctx.
void installDebugCallback(GLContext& ctx);

}  // namespace lucent::detail
