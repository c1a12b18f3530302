#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "core/colorbleedingdata.h"
#include "core/datatypes.h"
#include "core/emptyspace.h"
#include "core/screencover.h"
#include "core/gl/glbuffer.h"
#include "core/gradientvolume.h"
#include "core/processor.h"
#include "core/properties.h"
#include "core/shadowdata.h"
#include "processors/raycastingproperties.h"

namespace lucent {

/// Front-to-back direct volume rendering between entry and exit points, with opacity
/// correction for the sampling rate, early ray termination and optional Blinn-Phong shading
/// (docs/shading-model.md). Features a network does not use are compiled out of the shader.
/// Inports  volume, entry, exit (from EntryExitPoints), tf (transfer function),
///          gradients (optional, from GradientPrecompute; required when gradient is
///          "precomputed").
/// Outport  image: RGBA32F, color premultiplied by alpha; depth of the first contributing
///          sample.
/// Properties:
///   samplingRate  samples per voxel length (0.01..64, default 2). Cost grows linearly;
///                 below 1 thin structures alias. Opacity is corrected so the image
///                 converges as the rate grows.
///   ertThreshold  accumulated opacity at which a ray stops (0.5..1, default 0.99; 1 never
///                 stops early, exact but slower).
///   background    straight RGBA color behind the volume.
///   camera        the view; link it with EntryExitPoints' camera (depth, view vector).
///   shading       none | phong (Blinn-Phong) | colorBleeding (environment color and local
///                 occlusion from the colorBleeding inport, docs/colorbleeding.md). none
///                 compiles out gradients and lighting.
///   ambient, diffuse, specular  switch each term; off compiles it out.
///   ka, kd, ks    ambient, diffuse, specular reflectance (0..1); the transfer function color
///                 is the ambient and diffuse material color, specular is white. ks = 0
///                 compiles the specular term out too.
///   shininess     Blinn-Phong exponent (0..1000, default 20); 0 makes specular constant.
///   lighting      exact (default): light and view vectors per sample; distant: the light and
///                 the viewer at infinity, seen from the volume's centre (an approximation,
///                 a quality knob; exact for a directional light and an orthographic camera).
///   light         point or directional light with colors and attenuation (link it with
///                 every lighting processor).
///   gradient      forward | backward | central | sobel | filteredSobel: estimated per sample
///                 (4, 4, 6, 54, 64 volume fetches); precomputed: one fetch from the
///                 gradients inport.
///   gradientSource  data (gradient of the volume) | alpha (of the classified opacity).
///   shadows       none | opaqueRays | alphaRays (a shadow ray per shaded sample) |
///                 shadowMap | deepShadowMap | shadowVolume (one lookup in the data of the
///                 inport of that name). Needs shading "phong"; the visibility scales the
///                 diffuse and specular terms (docs/shadows.md). none compiles shadows out.
///   shadowSamplingRate  samples per voxel length along shadow rays (0.01..64, default 1).
///   shadowThreshold  opaqueRays: the opacity that blocks the light (0..1, default 0.5).
///   shadowBias    voxel lengths between a sample and the point whose visibility it takes
///                 (0..16, default 1), for every technique: avoids self-shadowing acne.
///   emptySpaceSkipping  jump over bricks of 4^3 voxels where the transfer function is
///                 transparent (core/emptyspace.h); the image does not change (default on).
///   emptySpaceMode  ends | bricks | auto: jump only over the empty bricks before the
///                 first and after the last occupied one along the ray, outside the sampling
///                 loop, which then tests no occupancy (ends; the fastest for compact
///                 objects), or at every sample (bricks; for empty space between occupied
///                 bricks), or ends where at most kEndsOnlyInteriorEmpty (core/emptyspace.h)
///                 of the occupied part is empty (interiorEmptyFraction), else bricks
///                 (auto, default). Shadow rays follow the same mode.
///   skipEmptyPixels  with emptySpaceSkipping, the pass covers only the pixels whose rays
///                 can meet an occupied brick (core/screencover.h, occupiedCover; default
///                 on; the image does not change); statistic "pixels": the pixels covered.
///   countSamples  count the volume samples taken (one atomic add per ray) and report them
///                 as the "samples" statistic, for samples-per-second figures; off by
///                 default, and compiled out when off.
class Raycaster : public Processor, public RaycastingProperties {
    LUCENT_PROCESSOR(Raycaster, "Raycaster", "Rendering",
                     "Front-to-back direct volume rendering with opacity correction and shading")
public:
    Raycaster();
    void initialize(ProcessContext& ctx) override;
    void process(ProcessContext& ctx) override;
    /// gradients only for gradient "precomputed", each shadow inport only for its technique.
    bool usesInport(const InportBase& in) const override;

    /// The feature defines the current properties compile into the shader.
    virtual std::map<std::string, std::string> shaderDefines() const;

    Inport<Volume> volume{"volume", "the volume to render"};
    Inport<RenderTarget> entry{"entry", "entry points"};
    Inport<RenderTarget> exit{"exit", "exit points"};
    Inport<TransferFunction> tf{"tf", "transfer function"};
    Inport<GradientVolume> gradients{"gradients", "precomputed gradients (optional)", true};
    Inport<ShadowMap> shadowMap{"shadowMap", "shadow map (shadows = shadowMap)", true};
    Inport<DeepShadowMap> deepShadowMap{"deepShadowMap",
                                        "deep shadow map (shadows = deepShadowMap)", true};
    Inport<ShadowVolume> shadowVolume{"shadowVolume", "shadow volume (shadows = shadowVolume)",
                                      true};
    Inport<ColorBleedingData> colorBleeding{
        "colorBleeding", "environment color and occlusion (shading = colorBleeding)", true};
    Outport<RenderTarget> image{"image", "rendered image"};

    // The properties (samplingRate .. countSamples) come from RaycastingProperties.

protected:
    /// Whether the shader takes gradients: for shading, and (RayTracer) for hit normals.
    virtual bool needsGradients() const { return shading.get() != "none"; }

    /// The input data of one frame, checked: what every pass of a frame binds.
    struct Inputs {
        std::shared_ptr<const Volume> volume;
        std::shared_ptr<const RenderTarget> entry, exit;
        std::shared_ptr<const TransferFunction> tf;
        std::shared_ptr<const GradientVolume> gradients;
        std::shared_ptr<const ShadowMap> shadowMap;
        std::shared_ptr<const DeepShadowMap> deepShadowMap;
        std::shared_ptr<const ShadowVolume> shadowVolume;
        std::shared_ptr<const ColorBleedingData> colorBleeding;
        glm::ivec2 size{0};
    };
    /// Reads the inports and throws Error for missing or mismatched data.
    Inputs gatherInputs() const;
    /// shaderDefines() plus what comes with the data (both shadow maps' lookup filters, the
    /// gradients' encoding, the light maps' affine stepping).
    std::map<std::string, std::string> definesFor(const Inputs& in) const;
    /// The frame of the light map the inputs hold (shadow map or deep shadow map) where its
    /// coordinates step along the ray (LIGHT_AFFINE: a directional light), else null.
    const LightFrame* affineLightMap(const Inputs& in) const;
    /// Sets every uniform the properties and the data give, for the image size in.size.
    void setUniforms(Program& program, const Inputs& in) const;
    /// Binds the entry and exit points to units 0 and 1 and the volume, transfer function,
    /// gradients, shadow and color-bleeding data to theirs.
    void bindInputs(const Inputs& in) const;
    /// Zeroes the sample counter (when countSamples) before the first pass of a frame, and
    /// reads it into ctx.stats["samples"] after the last.
    void resetSampleCounter();
    void readSampleCounter(ProcessContext& ctx) const;

    /// The hit iso value a ray tracer's passes look for (bricks holding it are not empty), or
    /// -1; and whether skipping is safe at all for its hit criterion.
    virtual double skipIsoValue() const { return -1.0; }
    virtual bool skippingAllowed() const { return true; }
    /// Whether this frame skips empty space: the property on, and allowed.
    bool skipping() const { return emptySpaceSkipping.get() && skippingAllowed(); }
    /// Whether this frame skips only at the ends (emptySpaceMode; needs updateOccupancy). A
    /// pass whose rays look for a hit (the RayTracer's RAY_SPAWN) must not: it needs the
    /// test at every brick it passes.
    bool skipsEndsOnly() const;
    /// The statistics interiorEmpty and skipEndsOnly (whether a pass of this frame skipped
    /// at the rays' ends only) of this frame, when skipping.
    void reportSkipping(ProcessContext& ctx, bool endsOnly) const;
    /// Makes the occupancy of the bricks for this frame's volume and transfer function
    /// (OccupancyCache: a camera move re-uses it; its octant texture bound to unit 14 by
    /// setUniforms).
    void updateOccupancy(const Inputs& in);
    /// Where llvmpipe's loop limit could cut a pixel's shadow rays short (lib/shadowrays.glsl,
    /// LOOP_BUDGET): the loop iterations the shadow rays may take, else nothing.
    std::optional<int> shadowLoopBudget(const ProcessContext& ctx, const Inputs& in) const;
    /// The most samples a ray at `rate` can take (along the volume's diagonal).
    double diagonalSamples(const Inputs& in, float rate) const;
    /// The loop iterations a primary ray may take with the loops inside its steps, without
    /// its shadow rays: the part of the loop limit that warnLongRays checks and that
    /// shadowLoopBudget leaves out.
    double primaryLoopReserve(const Inputs& in) const;
    /// Whether the samples cast shadow rays (shadows opaqueRays or alphaRays, and shaded).
    bool castsShadowRays() const;
    /// Zeroes LOOP_BUDGET's pixel counter (SSBO 1) once per frame, before its passes, which
    /// add to it; loopLimitPixels reads it (a wait for the GPU) once after them.
    void resetLoopLimitCounter();
    std::uint64_t loopLimitPixels() const;
    /// A warning where the longest rays may pass llvmpipe's loop limit on their own.
    void warnLongRays(ProcessContext& ctx, const Inputs& in) const;
    /// The statistic loopLimitPixels, and a warning where it is not 0.
    void reportLoopLimit(ProcessContext& ctx, std::uint64_t pixels) const;

    std::unique_ptr<Buffer> sampleCounter_;
    std::unique_ptr<Buffer> loopLimitCounter_;  // LOOP_BUDGET: pixels whose shadow rays ran out
    /// Every brick jump of ours reads the octant texture (SKIP_OCTANTS): one inlined fetch
    /// where the RG8 occupancy's is a call (docs/performance.md).
    OccupancyCache occupancy_{kDefaultBrickSize, true};
    std::unique_ptr<VertexArray> empty_;
    std::shared_ptr<RenderTarget> target_;
    // The pixels the last pass may have left other than the background (its ScreenCover:
    // boxPixelRect's rectangle, or the pixels whose rays may meet an occupied brick; the whole
    // target without a rectangle; nothing where the target is new and all of it must be
    // cleared), and the color the target's other pixels were cleared to.
    std::optional<ScreenCover> written_;
    glm::vec4 clearedTo_{0.0f};
};

}  // namespace lucent
