#include "processors/raycaster.h"

#include "core/gl/shadermanager.h"
#include "core/scene.h"

namespace lucent {

Raycaster::Raycaster()
    : samplingRate("samplingRate", "Sampling rate", "Samples per voxel length", 2.0f, 0.01f,
                   64.0f, InvalidationLevel::InvalidParameters),
      ertThreshold("ertThreshold", "Early termination",
                   "Accumulated opacity at which a ray stops (1: never early)", 0.99f, 0.5f, 1.0f,
                   InvalidationLevel::InvalidParameters),
      background("background", "Background", "Color behind the volume", {0.0f, 0.0f, 0.0f, 1.0f},
                 InvalidationLevel::InvalidParameters),
      camera("camera", "Camera", "View (link with EntryExitPoints)",
             Camera{{0.0f, 0.0f, 4.5f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}}) {
    addPort(volume);
    addPort(entry);
    addPort(exit);
    addPort(tf);
    addPort(image);
    addProperty(samplingRate);
    addProperty(ertThreshold);
    addProperty(background);
    addProperty(camera);
}

void Raycaster::initialize(ProcessContext&) { empty_ = std::make_unique<VertexArray>(); }

void Raycaster::process(ProcessContext& ctx) {
    auto vol = volume.data();
    auto entryRT = entry.data();
    auto exitRT = exit.data();
    auto tfData = tf.data();
    glm::ivec2 size = entryRT->size();
    if (!target_) target_ = std::make_shared<RenderTarget>(size);
    else target_->resize(size);

    auto program = ctx.shaders->program({"fullscreen.vert", "raycaster.frag", "", {}});
    ViewFrame frame = viewFrame(camera.get(), *vol, size);
    program->setUniform("volumeDims", glm::vec3(vol->dims()));
    program->setUniform("samplingRate", samplingRate.get());
    program->setUniform("ertThreshold", ertThreshold.get());
    program->setUniform("background", background.get());
    program->setUniform("textureToClip", frame.textureToClip());
    program->setUniform("volumeToTF", volumeTextureToTF(*vol));

    entryRT->color().bind(0);
    exitRT->color().bind(1);
    vol->texture().bind(2);
    tfData->texture().bind(3);

    target_->activate();
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    // Depth is written by the shader (first hit); the test must not discard fragments.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    program->use();
    empty_->bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    VertexArray::unbind();
    RenderTarget::deactivate();
    image.setData(target_);
}

}  // namespace lucent
