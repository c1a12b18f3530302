#include "core/rendertarget.h"

#include "core/screencover.h"

#include <algorithm>

#include "core/error.h"
#include "core/gl/glbuffer.h"
#include "core/gl/glprogram.h"
#include "core/image/image.h"

namespace lucent {

RenderTarget::RenderTarget(glm::ivec2 size, GLenum colorFormat, int colorCount)
    : RenderTarget(size, colorFormat, colorCount, Depth::Texture) {}

RenderTarget::RenderTarget(glm::ivec2 size, GLenum colorFormat, int colorCount, Depth depth)
    : size_(size),
      colorFormat_(colorFormat),
      withDepth_(depth == Depth::Texture),
      colors_(static_cast<std::size_t>(colorCount)) {
    if (colorCount < 1 || colorCount > 8) throw Error("a render target has 1 to 8 color attachments");
    allocate();
}

const Texture2D& RenderTarget::depth() const {
    if (!depth_) throw Error(withDepth_ ? "this render target's depth texture could not be allocated"
                                        : "this render target has no depth texture");
    return *depth_;
}

void RenderTarget::allocate() {
    if (size_.x < 1 || size_.y < 1) throw Error("render target size must be positive");
    for (std::size_t i = 0; i < colors_.size(); ++i) {
        colors_[i] = std::make_unique<Texture2D>(size_, colorFormat_);
        fbo_.attachColor(static_cast<int>(i), *colors_[i]);
    }
    depth_.reset();
    if (withDepth_) {
        depth_ = std::make_unique<Texture2D>(size_, GL_DEPTH_COMPONENT32F);
        fbo_.attachDepth(*depth_);
    }
    fbo_.setDrawBuffers(static_cast<int>(colors_.size()));
    fbo_.checkComplete();
}

bool RenderTarget::resize(glm::ivec2 size) {
    if (size == size_) return false;
    size_ = size;
    allocate();
    return true;
}

void RenderTarget::activate() const { fbo_.bind(size_); }

void RenderTarget::deactivate() { Framebuffer::unbind(); }

void RenderTarget::clear(const glm::vec4& c) const {
    for (std::size_t i = 0; i < colors_.size(); ++i)
        glClearNamedFramebufferfv(fbo_.id(), GL_COLOR, static_cast<GLint>(i), &c[0]);
    float one = 1.0f;
    if (depth_) glClearNamedFramebufferfv(fbo_.id(), GL_DEPTH, 0, &one);
}

Image RenderTarget::readImage(int i) const {
    std::vector<float> raw = color(i).readFloats(4);
    Image img(size_.x, size_.y, 4);
    // GL stores the bottom row first.
    for (int y = 0; y < size_.y; ++y) {
        const float* src = raw.data() + std::size_t(size_.y - 1 - y) * size_.x * 4;
        std::copy(src, src + std::size_t(size_.x) * 4,
                  img.pixels.begin() + std::ptrdiff_t(std::size_t(y) * size_.x * 4));
    }
    return img;
}

std::optional<glm::ivec4> boxPixelRect(const glm::mat4& boxToClip, glm::ivec2 size) {
    return projectedPixelBounds(boxToClip, {glm::vec3(0.0f), glm::vec3(1.0f)}, size);
}

void clearOutside(const RenderTarget& target, const glm::vec4& c, const glm::ivec4& dirty,
                  const glm::ivec4& keep) {
    // dirty minus keep as up to four bands: below and above keep, then left and right of it.
    const int y0 = std::clamp(keep[1], dirty[1], dirty[3]), y1 = std::clamp(keep[3], y0, dirty[3]);
    const glm::ivec4 bands[4] = {{dirty[0], dirty[1], dirty[2], y0},
                                 {dirty[0], y1, dirty[2], dirty[3]},
                                 {dirty[0], y0, std::clamp(keep[0], dirty[0], dirty[2]), y1},
                                 {std::clamp(keep[2], dirty[0], dirty[2]), y0, dirty[2], y1}};
    glEnable(GL_SCISSOR_TEST);
    for (const glm::ivec4& b : bands) {
        if (b[2] <= b[0] || b[3] <= b[1]) continue;
        glScissor(b[0], b[1], b[2] - b[0], b[3] - b[1]);
        target.clear(c);
    }
    glDisable(GL_SCISSOR_TEST);
}

namespace {
void depthWritingDraws(const RenderTarget& target, Program& program, const VertexArray& empty,
                       const std::vector<glm::ivec4>* scissors) {
    target.activate();
    if (scissors) glEnable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    // Depth is written by the shader (first hit); the test must not discard fragments.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    program.use();
    empty.bind();
    if (scissors) {
        for (const glm::ivec4& r : *scissors) {
            if (r[2] <= r[0] || r[3] <= r[1]) continue;
            glScissor(r[0], r[1], r[2] - r[0], r[3] - r[1]);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
    } else {
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    VertexArray::unbind();
    RenderTarget::deactivate();
}
}  // namespace

void drawDepthWritingPass(const RenderTarget& target, Program& program, const VertexArray& empty,
                          const std::optional<glm::ivec4>& scissor) {
    if (scissor) {
        const std::vector<glm::ivec4> one{*scissor};
        depthWritingDraws(target, program, empty, &one);
    } else {
        depthWritingDraws(target, program, empty, nullptr);
    }
}

void drawDepthWritingPass(const RenderTarget& target, Program& program, const VertexArray& empty,
                          const std::vector<glm::ivec4>& scissors) {
    depthWritingDraws(target, program, empty, &scissors);
}

}  // namespace lucent
