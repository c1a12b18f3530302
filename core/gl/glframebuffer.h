#pragma once
// Move-only framebuffer object (DSA). Attached textures are not owned.
#include <GL/glew.h>

#include <glm/glm.hpp>

namespace lucent {

class Texture2D;

class Framebuffer {
public:
    Framebuffer();
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;
    Framebuffer(Framebuffer&& o) noexcept;
    Framebuffer& operator=(Framebuffer&& o) noexcept;

    GLuint id() const { return id_; }

    /// Attaches level 0 of tex as GL_COLOR_ATTACHMENT0 + index.
    void attachColor(int index, const Texture2D& tex);
    void attachDepth(const Texture2D& tex);
    /// Draws into color attachments 0..count-1.
    void setDrawBuffers(int count);
    /// Throws GLError naming the status (e.g. GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT).
    void checkComplete() const;

    void bind() const { glBindFramebuffer(GL_FRAMEBUFFER, id_); }
    /// Binds the framebuffer and sets the viewport to size.
    void bind(glm::ivec2 size) const;
    static void unbind() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }

private:
    GLuint id_ = 0;
};

}  // namespace lucent
