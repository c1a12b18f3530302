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
    empty_ = std::make_unique<VertexArray>();
}

void EntryExitPoints::process(ProcessContext& ctx) {
    auto vol = volume.data();
    glm::ivec2 size = ctx.imageSize;
    if (!entryTarget_) {
        // 16-bit unsigned normalized: the points lie in [0, 1]^3, and 2^-16 of the box is
        // far below a sample step (at 4096 voxels a sixteenth of a voxel), for half the
        // memory of RGBA32F. Only the entry points depth-test (the front faces).
        entryTarget_ = std::make_shared<RenderTarget>(size, kFormat, 1, RenderTarget::Depth::Texture);
        exitTarget_ = std::make_shared<RenderTarget>(size, kFormat, 1, RenderTarget::Depth::None);
    } else {
        entryTarget_->resize(size);
        exitTarget_->resize(size);
    }
    ViewFrame frame = viewFrame(camera.get(), *vol, size);
    glm::mat4 textureToClip = frame.textureToClip();

    auto boxProgram = ctx.shaders->program({"entryexit.vert", "entryexit.frag", "", {}});
    auto nearProgram = ctx.shaders->program({"fullscreen.vert", "nearplane.frag", "", {}});
    boxProgram->setUniform("textureToClip", textureToClip);
    {
        const Camera& cam = camera.get();
        glm::vec3 fwd = glm::normalize(cam.center - cam.eye);
        glm::vec3 right = glm::normalize(glm::cross(fwd, cam.up));
        glm::vec3 up = glm::cross(right, fwd);
        float aspect = float(size.x) / float(size.y);
        bool ortho = cam.projection == Camera::Projection::Orthographic;
        float h = ortho ? 0.5f * cam.orthoHeight : std::tan(glm::radians(cam.fovy) * 0.5f);
        nearProgram->setUniform("worldToTexture", glm::inverse(frame.textureToWorld));
        nearProgram->setUniform("eye", cam.eye);
        nearProgram->setUniform("right", right);
        nearProgram->setUniform("up", up);
        nearProgram->setUniform("forward", fwd);
        nearProgram->setUniform("halfExtent", glm::vec2(h * aspect, h));
        nearProgram->setUniform("nearPlane", frame.clip.x);
        nearProgram->setUniform("orthographic", ortho ? 1 : 0);
    }

    // A mirroring world transform turns the cube inside out: swap the culled faces.
    bool mirrored = glm::determinant(glm::mat3(frame.textureToWorld)) < 0.0f;
    GLenum backFaces = mirrored ? GL_FRONT : GL_BACK;
    GLenum frontFaces = mirrored ? GL_BACK : GL_FRONT;
    glEnable(GL_CULL_FACE);
    glDisable(GL_BLEND);

    // Exit points: back faces; the box is convex, so each pixel sees at most one.
    exitTarget_->activate();
    exitTarget_->clear();
    glDisable(GL_DEPTH_TEST);
    glCullFace(frontFaces);
    boxProgram->use();
    cube_->bind();
    glDrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_INT, nullptr);

    // Entry points: near-plane points inside the box first, then the visible front faces.
    entryTarget_->activate();
    entryTarget_->clear();
    nearProgram->use();
    empty_->bind();
    glDisable(GL_CULL_FACE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnable(GL_CULL_FACE);
    glCullFace(backFaces);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    boxProgram->use();
    cube_->bind();
    glDrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_INT, nullptr);

    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    VertexArray::unbind();
    RenderTarget::deactivate();
    entry.setData(entryTarget_);
    exit.setData(exitTarget_);
}

}  // namespace lucent
