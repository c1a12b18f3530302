#include "modules/anisotropic/anisotropicraycaster.h"

#include "core/gl/shadermanager.h"
#include "core/plugin.h"
#include "core/scene.h"
#include "core/shadinguniforms.h"

namespace lucent {

AnisotropicRaycaster::AnisotropicRaycaster()
    : samplingRate("samplingRate", "Sampling rate", "Samples per voxel length", 2.0f, 0.01f,
                   64.0f, InvalidationLevel::InvalidParameters),
      ertThreshold("ertThreshold", "Early termination",
                   "Accumulated opacity at which a ray stops (1: never early)", 0.99f, 0.5f, 1.0f,
                   InvalidationLevel::InvalidParameters),
      background("background", "Background", "Color behind the volume", {0.0f, 0.0f, 0.0f, 1.0f},
                 InvalidationLevel::InvalidParameters),
      camera("camera", "Camera", "View (link with EntryExitPoints)",
             Camera{{0.0f, 0.0f, 4.5f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}}),
      light("light", "Light", "Light source", Light{}),
      ka("ka", "Ambient reflectance", "ka", 1.0f, 0.0f, 1.0f, InvalidationLevel::InvalidParameters),
      kd("kd", "Diffuse reflectance", "kd", 1.0f, 0.0f, 1.0f, InvalidationLevel::InvalidParameters),
      ks("ks", "Specular reflectance", "ks", 1.0f, 0.0f, 1.0f, InvalidationLevel::InvalidParameters),
      shininess("shininess", "Shininess",
                "Exponent of the Blinn-Phong and the Kajiya-Kay highlight (0: constant)", 20.0f,
                0.0f, 1000.0f, InvalidationLevel::InvalidParameters),
      gradient("gradient", "Gradient", "Gradient estimator", gradientFilterOptions(), "central",
               InvalidationLevel::InvalidProgram),
      gradientSource("gradientSource", "Gradient of", "data or classified opacity",
                     {{"data", "Data"}, {"alpha", "Opacity"}}, "data",
                     InvalidationLevel::InvalidProgram),
      fiberSource("fiberSource", "Fiber direction",
                  "axis: fiberAxis projected onto the surface; gradientTangent: normal x fiberAxis",
                  {{"axis", "Axis projected onto the surface"},
                   {"gradientTangent", "Around the axis (normal x axis)"}},
                  "axis", InvalidationLevel::InvalidProgram),
      fiberAxis("fiberAxis", "Fiber axis", "World-space fiber direction A", {1.0f, 0.0f, 0.0f},
                glm::vec3(-1.0f), glm::vec3(1.0f), InvalidationLevel::InvalidParameters),
      blend("blend", "Blend", "0: Blinn-Phong, 1: Kajiya-Kay strand lighting", 1.0f, 0.0f, 1.0f,
            InvalidationLevel::InvalidParameters) {
    addPort(volume);
    addPort(entry);
    addPort(exit);
    addPort(tf);
    addPort(image);
    for (Property* p : std::initializer_list<Property*>{
             &samplingRate, &ertThreshold, &background, &camera, &light, &ka, &kd, &ks,
             &shininess, &gradient, &gradientSource, &fiberSource, &fiberAxis, &blend})
        addProperty(*p);
}

void AnisotropicRaycaster::initialize(ProcessContext&) { empty_ = std::make_unique<VertexArray>(); }

std::map<std::string, std::string> AnisotropicRaycaster::shaderDefines() const {
    std::map<std::string, std::string> d;
    d["SHADING"] = "1";
    d["GRADIENT_METHOD"] = gradientMethodDefine(gradient.get());
    if (gradientSource.get() == "alpha") d["GRADIENT_FROM_ALPHA"] = "1";
    d["FIBER_SOURCE"] =
        fiberSource.get() == "gradientTangent" ? "FIBER_GRADIENT_TANGENT" : "FIBER_AXIS";
    addShadingDefines(d, light.get(), camera.get());
    return d;
}

void AnisotropicRaycaster::process(ProcessContext& ctx) {
    auto vol = volume.data();
    auto entryRT = entry.data();
    auto exitRT = exit.data();
    auto tfData = tf.data();
    glm::ivec2 size = entryRT->size();
    if (!target_) target_ = std::make_shared<RenderTarget>(size);
    else target_->resize(size);

    auto program = ctx.shaders->program(
        {"fullscreen.vert", "anisotropicraycaster.frag", "", shaderDefines()});
    ViewFrame frame = viewFrame(camera.get(), *vol, size);
    glm::vec3 dims(vol->dims());
    program->setUniform("volumeDims", dims);
    program->setUniform("samplingRate", samplingRate.get());
    program->setUniform("ertThreshold", ertThreshold.get());
    program->setUniform("background", background.get());
    program->setUniform("textureToClip", frame.textureToClip());
    program->setUniform("volumeToTF", volumeTextureToTF(*vol));
    setGradientUniforms(*program, frame, vol->dims());
    setShadingUniforms(*program, light.get(), {ka.get(), kd.get(), ks.get(), shininess.get()},
                       camera.get());
    program->setUniform("fiberAxis", fiberAxis.get());
    program->setUniform("blend", blend.get());

    entryRT->color().bind(0);
    exitRT->color().bind(1);
    vol->texture().bind(2);
    tfData->texture().bind(3);

    drawDepthWritingPass(*target_, *program, *empty_);
    image.setData(target_);
}

}  // namespace lucent

LUCENT_PLUGIN("anisotropic", "1.0", "Kajiya-Kay strand lighting for fibrous tissue",
              [](lucent::PluginContext& c) {
                  c.processors().add<lucent::AnisotropicRaycaster>();
                  c.addShaderPath(LUCENT_PLUGIN_SHADER_DIR);
              })
