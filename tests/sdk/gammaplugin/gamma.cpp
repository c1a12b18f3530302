// Gamma: an image processor written outside Lucent's tree, against its installed headers.
#include <memory>

#include <core/datatypes.h>
#include <core/gl/glbuffer.h>
#include <core/gl/shadermanager.h>
#include <core/plugin.h>
#include <core/processor.h>
#include <core/properties.h>

namespace {

/// Applies c' = c^(1/gamma) to straight color.
class Gamma : public lucent::Processor {
    LUCENT_PROCESSOR(Gamma, "Gamma", "Image Processing", "Gamma correction (out-of-tree plugin)")
public:
    Gamma() {
        addPort(input);
        addPort(output);
        addProperty(gamma);
    }
    void initialize(lucent::ProcessContext&) override {
        empty_ = std::make_unique<lucent::VertexArray>();
    }
    void process(lucent::ProcessContext& ctx) override {
        auto in = input.data();
        if (!target_) target_ = std::make_shared<lucent::RenderTarget>(in->size());
        else target_->resize(in->size());
        // fullscreen.vert comes from Lucent's installed shaders, gamma.frag from this plugin.
        auto program = ctx.shaders->program({"fullscreen.vert", "gamma.frag", "", {}});
        program->setUniform("inverseGamma", 1.0f / gamma.get());
        in->color().bind(0);
        target_->activate();
        program->use();
        empty_->bind();
        glDrawArrays(GL_TRIANGLES, 0, 3);
        lucent::VertexArray::unbind();
        lucent::RenderTarget::deactivate();
        output.setData(target_);
    }

    lucent::Inport<lucent::RenderTarget> input{"input", "image"};
    lucent::Outport<lucent::RenderTarget> output{"output", "gamma-corrected image"};
    lucent::FloatProperty gamma{"gamma", "Gamma", "display gamma", 2.2f, 0.1f, 10.0f,
                                lucent::InvalidationLevel::InvalidParameters};

private:
    std::unique_ptr<lucent::VertexArray> empty_;
    std::shared_ptr<lucent::RenderTarget> target_;
};

void registerGamma(lucent::PluginContext& c) {
    c.processors().add<Gamma>();
    c.addShaderPath(LUCENT_PLUGIN_SHADER_DIR);
}

}  // namespace

LUCENT_PLUGIN("gamma", "1.0", "Gamma correction", registerGamma)
