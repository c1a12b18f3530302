#pragma once
#include <memory>
#include <string>

#include "core/colorbleedingdata.h"
#include "core/datatypes.h"
#include "core/gradientvolume.h"
#include "core/processor.h"
#include "core/properties.h"
#include "core/shadowdata.h"
#include "processors/raycastingproperties.h"
#include "processors/raytracingproperties.h"

namespace lucent {

/// The converged double-precision CPU reference (core/reference/, docs/reference.md) as a
/// drop-in for the Raycaster: the same ports and property ids, so a sweep can swap one for
/// the other by copying property values by id.
/// Inports  volume, tf; entry, exit (optional, unused: rays are computed analytically from
///          the camera); gradients (optional, unused: the reference takes analytic or
///          converged gradients).
/// Outport  image: RGBA32F of ProcessContext::imageSize, color premultiplied by alpha;
///          depth is cleared to 1.
/// Properties:
///   samplingRate, ertThreshold, gradient, lighting, countSamples, emptySpaceSkipping
///                 accepted for compatibility and ignored: the reference samples at
///                 referenceRate everywhere, never stops early, lights every sample exactly,
///                 uses
///                 analytic gradients for smooth procedural volumes (central differences of
///                 the double trilinear field otherwise) and reports no sample statistic.
///   referenceRate samples per voxel length of the reference (1..1024, default 32).
///   referenceGradient  analytic (default: the procedural field's own gradient for sphere,
///                 torus and marschner-lobb, central differences for other volumes) |
///                 central (central differences of the double trilinear field everywhere:
///                 the converged "central" filter, for golden tests of the shading alone).
///   background, camera, shading, ambient, diffuse, specular, ka, kd, ks, shininess, light,
///   gradientSource  as the Raycaster's (docs/shading-model.md).
///   shadows       as the Raycaster's, with exact shadows: opaqueRays and shadowMap take
///                 the opaque model (shadowThreshold), alphaRays, deepShadowMap and
///                 shadowVolume the alpha model (docs/shadows.md).
///   shadowThreshold, shadowBias  as the Raycaster's; shadowSamplingRate is ignored.
///   referenceShadowRate  samples per voxel length of the reference's shadow rays (1..1024,
///                 default 16).
///   depth, hit, hitThreshold, isoValue, reflectivity, transmissivity, indexOutside,
///   indexInside, environment, skyColor  the RayTracer's (docs/raytracing.md), traced in
///                 double with converged hits; depth 0 (the default) is the Raycaster's model.
///   threads       worker threads (0..64, 0 = all cores); the image does not depend on it.
///   cache         read and write the on-disk reference cache (default true).
class ReferenceRaycaster : public Processor, public RaycastingProperties {
    LUCENT_PROCESSOR(ReferenceRaycaster, "ReferenceRaycaster", "Rendering",
                     "Converged double-precision CPU reference of the Raycaster")
public:
    ReferenceRaycaster();
    void process(ProcessContext& ctx) override;
    /// Only volume and tf: the reference computes rays, gradients and shadows itself.
    bool usesInport(const InportBase& in) const override { return &in == &volume || &in == &tf; }

    Inport<Volume> volume{"volume", "the volume to render"};
    Inport<RenderTarget> entry{"entry", "entry points (unused: rays are analytic)", true};
    Inport<RenderTarget> exit{"exit", "exit points (unused: rays are analytic)", true};
    Inport<TransferFunction> tf{"tf", "transfer function"};
    Inport<GradientVolume> gradients{"gradients", "precomputed gradients (unused)", true};
    Inport<ShadowMap> shadowMap{"shadowMap", "shadow map (unused: shadows are exact)", true};
    Inport<DeepShadowMap> deepShadowMap{"deepShadowMap", "deep shadow map (unused)", true};
    Inport<ShadowVolume> shadowVolume{"shadowVolume", "shadow volume (unused)", true};
    Inport<ColorBleedingData> colorBleeding{"colorBleeding", "color bleeding (unused)", true};
    Outport<RenderTarget> image{"image", "reference image"};

    // samplingRate .. countSamples come from RaycastingProperties (Role::Reference); the
    // reference's own:
    FloatProperty referenceRate;
    OptionProperty referenceGradient;
    FloatProperty referenceShadowRate;
    IntProperty threads;
    BoolProperty cache;
    /// The RayTracer's properties, depth 0 by default (the plain Raycaster's image).
    RayTracingProperties rt{0};

    /// Whether the last process() read its image from the cache.
    bool lastCacheHit() const { return lastCacheHit_; }
    /// Why the last image could not be stored in the cache ("" when it was or was read).
    const std::string& lastCacheWarning() const { return lastCacheWarning_; }

private:
    std::shared_ptr<RenderTarget> target_;
    bool lastCacheHit_ = false;
    std::string lastCacheWarning_;
};

}  // namespace lucent
