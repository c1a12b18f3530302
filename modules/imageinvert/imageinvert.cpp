#include "modules/imageinvert/imageinvert.h"

#include "core/gl/shadermanager.h"
#include "core/plugin.h"

namespace lucent {

ImageInvert::ImageInvert()
    : amount("amount", "Amount", "0 keeps the image, 1 inverts it", 1.0f, 0.0f, 1.0f,
             InvalidationLevel::InvalidParameters) {
    addPort(input);
    addPort(output);
    addProperty(amount);
}

void ImageInvert::initialize(ProcessContext&) { empty_ = std::make_unique<VertexArray>(); }

void ImageInvert::process(ProcessContext& ctx) {
    auto in = input.data();
    if (!target_) target_ = std::make_shared<RenderTarget>(in->size());
    else target_->resize(in->size());
    auto program = ctx.shaders->program({"fullscreen.vert", "imageinvert.frag", "", {}});
    program->setUniform("amount", amount.get());
    in->color().bind(0);
    target_->activate();
    program->use();
    empty_->bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    VertexArray::unbind();
    RenderTarget::deactivate();
    output.setData(target_);
}

}  // namespace lucent

LUCENT_PLUGIN("imageinvert", "1.0", "Inverts image colors", [](lucent::PluginContext& c) {
    c.processors().add<lucent::ImageInvert>();
    c.addShaderPath(LUCENT_PLUGIN_SHADER_DIR);
})
