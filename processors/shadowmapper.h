#pragma once
#include <memory>
#include <string>

#include "core/datatypes.h"
#include "core/emptyspace.h"
#include "core/processor.h"
#include "core/properties.h"
#include "core/shadowdata.h"

namespace lucent {

/// Renders the volume's first hit as seen from the light into a shadow map (docs/shadows.md,
/// "Shadow maps"): per texel, the LightFrame depth of the first point along the texel's ray
/// whose opacity reaches `threshold` (found by marching at samplingRate, then refined by 8
/// bisection steps). A directional light looks orthographically, a point light outside the
/// volume's bounding sphere through a frustum around it, a point light inside it in every
/// direction (octahedral map). The Raycaster (shadows = shadowMap) compares depths, filtered
/// over filterSize^2 texels (percentage-closer filtering).
/// Inports  volume, tf.
/// Outport  shadowMap.
/// Properties:
///   light         the light (link it with the Raycaster's).
///   resolution    texels per side (1..8192, default 512).
///   threshold     the opacity that blocks the light (0..1, default 0.5; link it with the
///                 Raycaster's shadowThreshold so its reference uses the same model).
///   samplingRate  samples per voxel length along the light's rays (0.01..64, default 2).
///   filterSize    width of the percentage-closer filter in texels (1..31, default 3; even
///                 widths take the next odd one). Changing it re-uses the rendered map.
///   emptySpaceSkipping  the light's rays jump over bricks where the transfer function is
///                 transparent (core/emptyspace.h; default on): the same map, sooner.
///   emptySpaceMode  ends | bricks | auto (default): as the Raycaster's, for the light's rays.
/// A camera change does not re-run it; a light, volume or transfer-function change does.
/// Statistic "rendered": 1 when the map was rendered, 0 when only the filter changed.
class ShadowMapper : public Processor {
    LUCENT_PROCESSOR(ShadowMapper, "ShadowMapper", "Lighting",
                     "First-hit depth from the light, for filtered shadow mapping")
public:
    ShadowMapper();
    void process(ProcessContext& ctx) override;
    bool usesImageSize() const override { return false; }

    Inport<Volume> volume{"volume", "the volume"};
    Inport<TransferFunction> tf{"tf", "transfer function"};
    Outport<ShadowMap> shadowMap{"shadowMap", "first-hit depth from the light"};

    LightProperty light;
    IntProperty resolution;
    FloatProperty threshold;
    FloatProperty samplingRate;
    IntProperty filterSize;
    BoolProperty emptySpaceSkipping;
    OptionProperty emptySpaceMode;

private:
    std::shared_ptr<Texture2D> depth_;
    std::string renderedFor_;
    OccupancyCache occupancy_;
};

}  // namespace lucent
