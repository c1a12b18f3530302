#pragma once
// An image on the GPU: float color (RGBA32F by default) plus a depth texture, in one FBO;
// or color only, where nothing depth-tests against it.
#include <memory>
#include <optional>
#include <vector>

#include <GL/glew.h>
#include <glm/glm.hpp>

#include "core/gl/glframebuffer.h"
#include "core/gl/gltexture.h"

namespace lucent {

class Program;
class VertexArray;

struct Image;

class RenderTarget {
public:
    explicit RenderTarget(glm::ivec2 size, GLenum colorFormat = GL_RGBA32F, int colorCount = 1);
    enum class Depth { Texture, None };
    /// Depth::None: color attachments only (no depth texture; depth() throws).
    RenderTarget(glm::ivec2 size, GLenum colorFormat, int colorCount, Depth depth);

    glm::ivec2 size() const { return size_; }
    int colorCount() const { return static_cast<int>(colors_.size()); }
    GLenum colorFormat() const { return colorFormat_; }
    const Texture2D& color(int i = 0) const { return *colors_.at(i); }
    bool hasDepth() const { return withDepth_; }
    const Texture2D& depth() const;
    const Framebuffer& framebuffer() const { return fbo_; }

    /// Reallocates when the size differs; returns true if it did.
    bool resize(glm::ivec2 size);
    /// Binds the FBO and sets the viewport.
    void activate() const;
    static void deactivate();
    /// Clears color attachments to `c` and depth to 1.
    void clear(const glm::vec4& c = glm::vec4(0.0f)) const;

    /// Color attachment i as an image with the top row first.
    Image readImage(int i = 0) const;

    /// Set by a producer that drew the unit box [0,1]^3 into this target with this transform
    /// to clip space (EntryExitPoints): nothing it wrote lies outside the box's projection
    /// (boxPixelRect).
    const std::optional<glm::mat4>& boxToClip() const { return boxToClip_; }
    void setBoxToClip(const std::optional<glm::mat4>& m) { boxToClip_ = m; }

private:
    void allocate();
    glm::ivec2 size_;
    GLenum colorFormat_;
    bool withDepth_ = true;
    std::vector<std::unique_ptr<Texture2D>> colors_;
    std::unique_ptr<Texture2D> depth_;
    Framebuffer fbo_;
    std::optional<glm::mat4> boxToClip_;
};

/// The pixels (x0, y0, x1, y1: the half-open rectangle [x0, x1) x [y0, y1), GL's rows) of an
/// image of `size` that hold every pixel the unit box covers when drawn with `boxToClip`: the
/// bounds of its projected corners, a pixel wider on each side. Nothing where a corner lies at
/// or behind the eye's plane (the projection is then not their hull): every pixel may be.
std::optional<glm::ivec4> boxPixelRect(const glm::mat4& boxToClip, glm::ivec2 size);

/// Clears the pixels of the rectangle `dirty` that lie outside the rectangle `keep` (x0, y0,
/// x1, y1 as boxPixelRect gives them) to `c`, and their depth to 1.
void clearOutside(const RenderTarget& target, const glm::vec4& c, const glm::ivec4& dirty,
                  const glm::ivec4& keep);

/// A ray caster's pass: `program` (fullscreen.vert and a fragment shader that writes
/// gl_FragDepth) over every pixel of `target`, or with `scissor` (boxPixelRect's rectangle)
/// over the pixels in it only, the others keeping what they hold; `empty` bound as the
/// attribute-less vertex array. No blending or culling; depth is written as the shader says
/// (the test always passes). Leaves the default state behind: depth and scissor tests off,
/// GL_LESS, no target bound.
void drawDepthWritingPass(const RenderTarget& target, Program& program, const VertexArray& empty,
                          const std::optional<glm::ivec4>& scissor = std::nullopt);
/// The same pass over the pixels of each of the rectangles `scissors` (disjoint, as
/// ScreenCover::rects gives them): one draw each, nothing where there are none.
void drawDepthWritingPass(const RenderTarget& target, Program& program, const VertexArray& empty,
                          const std::vector<glm::ivec4>& scissors);

}  // namespace lucent
