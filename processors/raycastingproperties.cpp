#include "processors/raycastingproperties.h"

#include "core/shadinguniforms.h"

namespace lucent {

std::vector<OptionProperty::Option> shadowOptions() {
    return {{"none", "None"},
            {"opaqueRays", "Shadow rays, opaque"},
            {"alphaRays", "Shadow rays, alpha"},
            {"shadowMap", "Shadow map (shadowMap inport)"},
            {"deepShadowMap", "Deep shadow map (deepShadowMap inport)"},
            {"shadowVolume", "Shadow volume (shadowVolume inport)"}};
}

std::vector<OptionProperty::Option> lightingOptions() {
    return {{"exact", "Per sample: the light and the viewer where they are"},
            {"distant", "Distant: light and viewer at infinity, seen from the volume's centre"}};
}

std::vector<OptionProperty::Option> emptySpaceModeOptions() {
    return {{"auto", "Auto"}, {"ends", "Ends of the ray"}, {"bricks", "Every brick"}};
}

namespace {

using Role = RaycastingProperties::Role;
constexpr InvalidationLevel parameters = InvalidationLevel::InvalidParameters;

/// What a property that picks compiled shader features invalidates: the GPU's program; the
/// reference has none.
InvalidationLevel program(bool gpu) { return gpu ? InvalidationLevel::InvalidProgram : parameters; }

std::vector<OptionProperty::Option> gradientOptions() {
    auto opts = gradientFilterOptions();
    opts.push_back({"precomputed", "Precomputed (gradients inport)"});
    return opts;
}

std::vector<OptionProperty::Option> shadingOptions(Role role) {
    std::vector<OptionProperty::Option> opts{{"none", "None"}, {"phong", "Blinn-Phong"}};
    if (role == Role::Gpu) opts.push_back({"colorBleeding", "Color bleeding (colorBleeding inport)"});
    return opts;
}

}  // namespace

RaycastingProperties::RaycastingProperties(Role role) : RaycastingProperties(role, role == Role::Gpu) {}

RaycastingProperties::RaycastingProperties(Role role, bool gpu)
    : samplingRate("samplingRate", "Sampling rate",
                   gpu ? "Samples per voxel length"
                       : "Ignored (the Raycaster's rate; the reference uses referenceRate)",
                   2.0f, 0.01f, 64.0f, parameters),
      ertThreshold("ertThreshold", "Early termination",
                   gpu ? "Accumulated opacity at which a ray stops (1: never early)"
                       : "Ignored (the reference never stops early)",
                   0.99f, 0.5f, 1.0f, parameters),
      background("background", "Background", "Color behind the volume", {0.0f, 0.0f, 0.0f, 1.0f},
                 parameters),
      camera("camera", "Camera", "View (link with EntryExitPoints)",
             Camera{{0.0f, 0.0f, 4.5f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}}),
      shading("shading", "Shading", "none or Blinn-Phong", shadingOptions(role), "none",
              program(gpu)),
      ambient("ambient", "Ambient", "Ambient term", true, program(gpu)),
      diffuse("diffuse", "Diffuse", "Diffuse term", true, program(gpu)),
      specular("specular", "Specular", "Specular term", true, program(gpu)),
      lighting("lighting", "Lighting",
               gpu ? "Light and view vectors per sample, or once for the volume's centre"
                   : "Ignored (the reference lights every sample exactly)",
               lightingOptions(), "exact", program(gpu)),
      ka("ka", "Ambient reflectance", "ka", 1.0f, 0.0f, 1.0f, parameters),
      kd("kd", "Diffuse reflectance", "kd", 1.0f, 0.0f, 1.0f, parameters),
      ks("ks", "Specular reflectance", gpu ? "ks (0 compiles the specular term out)" : "ks", 1.0f,
         0.0f, 1.0f, parameters),
      shininess("shininess", "Shininess", "Blinn-Phong exponent", 20.0f, 0.0f, 1000.0f, parameters),
      light("light", "Light", "Light source", Light{}),
      gradient("gradient", "Gradient",
               gpu ? "Gradient estimator" : "Ignored (the reference uses analytic or converged gradients)",
               gradientOptions(), "central", program(gpu)),
      gradientSource("gradientSource", "Gradient of", "data or classified opacity",
                     {{"data", "Data"}, {"alpha", "Opacity"}}, "data", program(gpu)),
      shadows("shadows", "Shadows",
              gpu ? "Shadow technique (needs shading phong)"
                  : "Exact shadows: opaque or alpha model of the technique",
              shadowOptions(), "none", program(gpu)),
      shadowSamplingRate("shadowSamplingRate", "Shadow sampling rate",
                         gpu ? "Samples per voxel length along shadow rays"
                             : "Ignored (the reference uses referenceShadowRate)",
                         1.0f, 0.01f, 64.0f, parameters),
      shadowThreshold("shadowThreshold", "Shadow threshold",
                      gpu ? "Opaque shadow rays: the opacity that blocks the light"
                          : "Opaque shadows: the opacity that blocks the light",
                      0.5f, 0.0f, 1.0f, parameters),
      shadowBias("shadowBias", "Shadow bias",
                 "Voxel lengths toward the light before shadows are looked up", 1.0f, 0.0f, 16.0f,
                 parameters),
      emptySpaceSkipping("emptySpaceSkipping", "Empty-space skipping",
                         gpu ? "Jump over bricks where the transfer function is transparent (the "
                               "image does not change)"
                             : "Ignored (the reference samples everywhere; skipping changes no pixel)",
                         true, program(gpu)),
      emptySpaceMode("emptySpaceMode", "Empty space skipped",
                     gpu ? "Where rays jump over empty bricks: only before the first and after "
                           "the last occupied one (ends: no test inside the sampling loop), at "
                           "every sample (bricks), or ends unless much of the occupied part is "
                           "empty (auto). The image does not change (the RayTracer's passes "
                           "that look for hits: always bricks)"
                         : "Ignored (the reference samples everywhere)",
                     emptySpaceModeOptions(), "auto", program(gpu)),
      skipEmptyPixels("skipEmptyPixels", "Skip empty pixels",
                      gpu ? "With empty-space skipping: leave the pixels whose rays meet no "
                            "occupied brick out of the Raycaster's pass (the image does not "
                            "change; the RayTracer ignores it)"
                          : "Ignored (the reference samples every pixel)",
                      true, parameters),
      countSamples("countSamples", "Count samples",
                   gpu ? "Report the number of volume samples taken (statistic 'samples')"
                       : "Ignored (the reference reports no statistic)",
                   false, program(gpu)) {
    for (Property* p : std::initializer_list<Property*>{&samplingRate, &ertThreshold, &gradient,
                                                         &lighting, &shadowSamplingRate})
        p->setQualityKnob();
}

}  // namespace lucent
