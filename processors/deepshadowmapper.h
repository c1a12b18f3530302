#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/datatypes.h"
#include "core/deepshadow.h"
#include "core/emptyspace.h"
#include "core/gl/glbuffer.h"
#include "core/processor.h"
#include "core/properties.h"
#include "core/shadowdata.h"

namespace lucent {

/// Deep shadow map (Lokovic and Veach 2000, on the GPU after Hadwiger et al. 2006; see
/// docs/deepshadowmaps.md): per texel of the light's map (core/lightframe.h), the
/// transmittance along the texel's ray as a piecewise-linear function of depth, compressed to
/// control points that stay within `errorBound` of the sampled function. One compute-shader
/// invocation per texel (shaders/deepshadowmapper.comp); the Raycaster reads it with
/// shadows = deepShadowMap. Depends on the volume, the transfer function and the light only:
/// a camera change does not re-run it.
/// Inports  volume, tf.
/// Outport  deepShadowMap: RG32F 3D texture layers x resolution x resolution, (depth, T) at
///          (layer, x, y), unused layers (DeepShadowMap::kUnused, last T); overflowTexels counts the
///          texels whose layers ran out.
/// Properties:
///   light         the light (link it with the Raycaster's).
///   resolution    texels per side of the map (1..4096, default 256).
///   layers        control points per texel (1..64, default 16): 8 bytes per texel each.
///   errorBound    largest transmittance error at the samples (0..1, default 0.01). Where
///                 the layers run out first, the first layers - 1 points are kept and the
///                 last layer takes the ray's final (depth, T), exact at and beyond the end
///                 of the ray; the texel is counted (statistic "overflowTexels"). 0 keeps
///                 every sample that is not on a line with its neighbours, capped by layers.
///   samplingRate  samples per voxel length along the light's rays (0.01..64, default 1).
///   filter        the Raycaster's lookup: bilinear (default: between the four texels around
///                 a sample) | nearest (one texel, about a quarter of the lookup's cost).
///                 Changing it alone re-uses the computed map (statistic "computed" 0).
///   emptySpaceSkipping  the light's rays jump the bricks before the first occupied one,
///                 where the transfer function is transparent (default true): the same
///                 points, fewer samples (not while captureSamples is set).
/// Statistics: overflowTexels, maxPointsUsed (the most layers a texel filled),
///   texelsInVolume (texels whose ray crosses the volume's box), samples (volume samples the
///   rays took), fixedStep (1: whole steps), computed (0: the last map re-used).
class DeepShadowMapper : public Processor {
    LUCENT_PROCESSOR(DeepShadowMapper, "DeepShadowMapper", "Lighting",
                     "Deep shadow map: compressed transmittance along the light's rays")
public:
    DeepShadowMapper();
    void process(ProcessContext& ctx) override;
    bool usesImageSize() const override { return false; }
    /// m where the light rays through a volume of `dims` voxels take whole steps of 2^-m
    /// voxels and one partial step (samplingRate exactly 2^m, fixedStepExponent, and the box
    /// diagonal within kDeepShadowMaxSteps steps), else nothing: even steps. The rebuild then
    /// takes m square roots per step instead of a pow (DSM_FIXED_STEP in
    /// deepshadowmapper.comp; sampleTransmittance mirrors both divisions).
    std::optional<int> wholeStepExponent(const glm::vec3& dims) const;

    Inport<Volume> volume{"volume", "the volume"};
    Inport<TransferFunction> tf{"tf", "transfer function"};
    Outport<DeepShadowMap> deepShadowMap{"deepShadowMap", "deep shadow map"};
    LightProperty light;
    IntProperty resolution;
    IntProperty layers;
    FloatProperty errorBound;
    FloatProperty samplingRate;
    OptionProperty filter;
    BoolProperty emptySpaceSkipping;

    /// For tests and diagnostics, not a property (neither saved nor shown): while set, each
    /// run also reads back the sampled transmittance it compressed, per texel (index
    /// x + y * resolution) the samples (depth, T) from the box entry (empty: the ray misses)
    /// and whether the texel overflowed.
    bool captureSamples = false;
    std::vector<std::vector<DeepShadowPoint>> capturedSamples;
    std::vector<bool> capturedOverflowed;

private:
    std::unique_ptr<Buffer> counters_;
    std::unique_ptr<Buffer> sampleCounter_;  // the rays' samples (lib/samplecounter.glsl)
    OccupancyCache occupancy_;
    std::shared_ptr<const DeepShadowMap> computed_;  // the last map, for filter-only changes
    std::string computedFor_;
    std::map<std::string, double> computedStats_;
};

}  // namespace lucent
