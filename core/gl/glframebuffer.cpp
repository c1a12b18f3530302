#include "core/gl/glframebuffer.h"

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "core/gl/glcontext.h"
#include "core/gl/gltexture.h"

namespace lucent {

namespace {
std::string statusName(GLenum s) {
    switch (s) {
    case GL_FRAMEBUFFER_COMPLETE: return "GL_FRAMEBUFFER_COMPLETE";
    case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
        return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER: return "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER";
    case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER: return "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    case GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS:
        return "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS";
    default: {
        char buf[32];
        std::snprintf(buf, sizeof buf, "status 0x%04X", s);
        return buf;
    }
    }
}
}  // namespace

Framebuffer::Framebuffer() {
    glCreateFramebuffers(1, &id_);
    if (!id_) throw GLError("glCreateFramebuffers failed (is a GL context current?)");
}

Framebuffer::~Framebuffer() {
    if (id_) glDeleteFramebuffers(1, &id_);
}

Framebuffer::Framebuffer(Framebuffer&& o) noexcept : id_(std::exchange(o.id_, 0)) {}

Framebuffer& Framebuffer::operator=(Framebuffer&& o) noexcept {
    if (this != &o) {
        if (id_) glDeleteFramebuffers(1, &id_);
        id_ = std::exchange(o.id_, 0);
    }
    return *this;
}

void Framebuffer::attachColor(int index, const Texture2D& tex) {
    glNamedFramebufferTexture(id_, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(index), tex.id(), 0);
}

void Framebuffer::attachDepth(const Texture2D& tex) {
    glNamedFramebufferTexture(id_, GL_DEPTH_ATTACHMENT, tex.id(), 0);
}

void Framebuffer::setDrawBuffers(int count) {
    std::vector<GLenum> bufs;
    for (int i = 0; i < count; ++i) bufs.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
    if (bufs.empty()) {
        glNamedFramebufferDrawBuffer(id_, GL_NONE);
    } else {
        glNamedFramebufferDrawBuffers(id_, static_cast<GLsizei>(bufs.size()), bufs.data());
    }
}

void Framebuffer::checkComplete() const {
    GLenum s = glCheckNamedFramebufferStatus(id_, GL_FRAMEBUFFER);
    if (s != GL_FRAMEBUFFER_COMPLETE)
        throw GLError("framebuffer " + std::to_string(id_) + " is incomplete: " + statusName(s));
}

void Framebuffer::bind(glm::ivec2 size) const {
    bind();
    glViewport(0, 0, size.x, size.y);
}

}  // namespace lucent
