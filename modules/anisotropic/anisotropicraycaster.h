#pragma once
#include <map>
#include <memory>
#include <string>

#include "core/datatypes.h"
#include "core/gl/glbuffer.h"
#include "core/processor.h"
#include "core/properties.h"

namespace lucent {

/// Direct volume rendering like the Raycaster, always shaded, with Kajiya-Kay strand lighting
/// (Kajiya & Kay 1989) for fibrous tissue blended with Blinn-Phong (docs/anisotropic.md):
///   c_shaded = (1 - blend) BlinnPhong + blend (ka c I_a + att (kd c I_d sin(T,L)
///              + ks I_s max(sin(T,L) sin(T,V) - (T.L)(T.V), 0)^shininess)).
/// The CPU reference is modules/anisotropic/kajiyakay.h.
/// Inports  volume, entry, exit (from EntryExitPoints), tf (transfer function).
/// Outport  image: RGBA32F, color premultiplied by alpha; depth of the first contributing
///          sample.
/// Properties (the ids shared with the Raycaster mean the same):
///   samplingRate, ertThreshold, background, camera, light, ka, kd, ks, shininess
///   gradient        forward | backward | central | sobel | filteredSobel
///   gradientSource  data | alpha
///   fiberSource     axis: T = normalize(A - (A.N) N), the fiber axis projected onto the
///                   iso-surface's tangent plane; gradientTangent: T = normalize(N x A), the
///                   tangent running around A. Both fall back to a fixed tangent
///                   perpendicular to N where they degenerate (A parallel to N).
///   fiberAxis       A, a world-space direction (not normalized; its length does not matter
///                   except that 0 always takes the fallback).
///   blend           0 plain Blinn-Phong (the Raycaster's image), 1 pure Kajiya-Kay.
class AnisotropicRaycaster : public Processor {
    LUCENT_PROCESSOR(AnisotropicRaycaster, "AnisotropicRaycaster", "Rendering",
                     "Raycasting with Kajiya-Kay strand lighting for fibrous tissue (plugin)")
public:
    AnisotropicRaycaster();
    void initialize(ProcessContext& ctx) override;
    void process(ProcessContext& ctx) override;

    /// The feature defines the current properties compile into the shader.
    std::map<std::string, std::string> shaderDefines() const;

    Inport<Volume> volume{"volume", "the volume to render"};
    Inport<RenderTarget> entry{"entry", "entry points"};
    Inport<RenderTarget> exit{"exit", "exit points"};
    Inport<TransferFunction> tf{"tf", "transfer function"};
    Outport<RenderTarget> image{"image", "rendered image"};

    FloatProperty samplingRate;
    FloatProperty ertThreshold;
    ColorProperty background;
    CameraProperty camera;
    LightProperty light;
    FloatProperty ka;
    FloatProperty kd;
    FloatProperty ks;
    FloatProperty shininess;
    OptionProperty gradient;
    OptionProperty gradientSource;
    OptionProperty fiberSource;
    Vec3Property fiberAxis;
    FloatProperty blend;

private:
    std::unique_ptr<VertexArray> empty_;
    std::shared_ptr<RenderTarget> target_;
};

}  // namespace lucent
