#pragma once
#include <memory>

#include "core/datatypes.h"
#include "core/emptyspace.h"
#include "core/processor.h"
#include "core/properties.h"
#include "core/shadowdata.h"

namespace lucent {

/// The 3D shadow cache (docs/shadows.md, "Shadow volume"): the light's transmittance from every
/// cell centre of a grid over the volume, integrated by an alpha shadow ray (the Raycaster's
/// alphaRays without bias), so the Raycaster (shadows = shadowVolume) needs one trilinear
/// lookup per sample. It re-runs when the light, the transfer function or the volume changes;
/// a camera change does not re-run it.
/// Inports  volume, tf.
/// Outport  shadowVolume.
/// Properties:
///   light         the light (link it with the Raycaster's).
///   resolution    cells along the volume's longest axis (1..1024, default 128); the other
///                 axes get cells in proportion to their voxel counts (at least 1).
///   samplingRate  samples per voxel length along the shadow rays (0.01..64, default 1).
///   format        float16 (2 bytes per cell, default) | float32.
///   emptySpaceSkipping  the cells' shadow rays jump over bricks where the transfer function
///                 is transparent (core/emptyspace.h; default on): the same cache, sooner.
///   emptySpaceMode  ends | bricks | auto (default): as the Raycaster's, for the cells' rays.
class ShadowVolumeProcessor : public Processor {
    LUCENT_PROCESSOR(ShadowVolumeProcessor, "ShadowVolume", "Lighting",
                     "Precomputed light transmittance per voxel (3D shadow cache)")
public:
    ShadowVolumeProcessor();
    void process(ProcessContext& ctx) override;
    bool usesImageSize() const override { return false; }

    /// The grid for a volume of `dims` voxels at `resolution` cells along the longest axis.
    static glm::ivec3 gridDims(glm::ivec3 dims, int resolution);

    Inport<Volume> volume{"volume", "the volume"};
    Inport<TransferFunction> tf{"tf", "transfer function"};
    Outport<ShadowVolume> shadowVolume{"shadowVolume", "transmittance to the light per cell"};

    LightProperty light;
    IntProperty resolution;
    FloatProperty samplingRate;
    OptionProperty format;
    BoolProperty emptySpaceSkipping;
    OptionProperty emptySpaceMode;

private:
    // 8^3 bricks: the cells' rays start inside the volume and are short, so their ends loops
    // pay for every extra brick; with 4^3 bricks the MRI's 128-cell rebuild took 8 % longer
    // (docs/notes.md, 2026-12-17 night; docs/processors.md).
    OccupancyCache occupancy_{8};
};

}  // namespace lucent
