#include "processors/entryexitpoints.h"

#include <array>
#include <cmath>

#include "core/error.h"
#include "core/gl/shadermanager.h"
#include "core/scene.h"

namespace lucent {

EntryExitPoints::EntryExitPoints()
    : camera("camera", "Camera", "View of the volume",
             Camera{{0.0f, 0.0f, 4.5f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}}) {
    addPort(volume);
    addPort(entry);
    addPort(exit);
    addProperty(camera);
}

void EntryExitPoints::initialize(ProcessContext&) {
    // Unit cube corners, index = x + 2y + 4z; each face as two triangles wound
    // counter-clockwise seen from outside.
    std::array<float, 24> corners{};
    for (int i = 0; i < 8; ++i) {
        corners[i * 3 + 0] = float(i & 1);
        corners[i * 3 + 1] = float((i >> 1) & 1);
        corners[i * 3 + 2] = float((i >> 2) & 1);
    }
    const std::array<unsigned, 36> tris{
        0, 4, 6, 0, 6, 2,  // x = 0
        1, 3, 7, 1, 7, 5,  // x = 1
        0, 1, 5, 0, 5, 4,  // y = 0
        2, 6, 7, 2, 7, 3,  // y = 1
        0, 2, 3, 0, 3, 1,  // z = 0
        4, 5, 7, 4, 7, 6,  // z = 1
    };
    vertices_ = std::make_unique<Buffer>(GL_ARRAY_BUFFER);
    vertices_->setData(sizeof corners, corners.data());
    indices_ = std::make_unique<Buffer>(GL_ELEMENT_ARRAY_BUFFER);
    indices_->setData(sizeof tris, tris.data());
    cube_ = std::make_unique<VertexArray>();
    cube_->attribute(0, *vertices_, 3);
    cube_->setIndexBuffer(*indices_);
}

void EntryExitPoints::process(ProcessContext& ctx) {
    auto vol = volume.data();
    glm::ivec2 size = ctx.imageSize;
    if (!entryTarget_) {
        // 16-bit unsigned normalized: the points lie in [0, 1]^3, and 2^-16 of the box is
        // far below a sample step (at 4096 voxels a sixteenth of a voxel), for half the
        // memory of RGBA32F. No depth texture: nothing reads one, and writing the entry's
        // window depth (gl_FragDepth) took 1 ms of the pass's 3 at 512^2 on llvmpipe.
        entryTarget_ = std::make_shared<RenderTarget>(size, kFormat, 1, RenderTarget::Depth::None);
        exitTarget_ = std::make_shared<RenderTarget>(size, kFormat, 1, RenderTarget::Depth::None);
    } else {
        entryTarget_->resize(size);
        exitTarget_->resize(size);
    }
    const ViewFrame frame = viewFrame(camera.get(), *vol, size);
    const glm::mat4 textureToClip = frame.textureToClip();
    auto program = ctx.shaders->program({"entryexit.vert", "entryexit.frag", "", {}});
    program->setUniform("textureToClip", textureToClip);
    {
        const Camera& cam = camera.get();
        program->setUniform("textureToWorld", frame.textureToWorld);
        program->setUniform("worldToTexture", glm::inverse(frame.textureToWorld));
        program->setUniform("eye", cam.eye);
        program->setUniform("forward", glm::normalize(cam.center - cam.eye));
        program->setUniform("nearPlane", frame.clip.x);
        program->setUniform("orthographic", cam.projection == Camera::Projection::Orthographic ? 1 : 0);
    }
    // One pass: the back faces write the exit points and the entry points (computed along
    // each pixel's ray, near-plane clipped) into both targets at once; the box is convex, so
    // each pixel sees at most one back face, and no depth test is needed. Three passes before
    // (exit, near plane, entry): 3.7 ms of a 512^2 frame on llvmpipe.
    entryTarget_->clear();
    exitTarget_->clear();
    if (!both_) both_ = std::make_unique<Framebuffer>();
    both_->attachColor(0, exitTarget_->color());
    both_->attachColor(1, entryTarget_->color());
    both_->setDrawBuffers(2);
    both_->bind(size);
    // A mirroring world transform turns the cube inside out: swap the culled faces.
    const bool mirrored = glm::determinant(glm::mat3(frame.textureToWorld)) < 0.0f;
    glEnable(GL_CULL_FACE);
    glCullFace(mirrored ? GL_BACK : GL_FRONT);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    program->use();
    cube_->bind();
    glDrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_INT, nullptr);
    glDisable(GL_CULL_FACE);
    VertexArray::unbind();
    Framebuffer::unbind();
    // A ray caster may leave out the pixels beyond the box's projection (boxPixelRect).
    entryTarget_->setBoxToClip(textureToClip);
    exitTarget_->setBoxToClip(textureToClip);
    entry.setData(entryTarget_);
    exit.setData(exitTarget_);
}

}  // namespace lucent
