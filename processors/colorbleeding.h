#pragma once
#include "core/colorbleedingdata.h"
#include "core/datatypes.h"
#include "core/processor.h"
#include "core/properties.h"

namespace lucent {

/// The cheap, per transfer function step of color bleeding (docs/colorbleeding.md): for every
/// cluster of the LocalHistograms the environment color E_env = sum_j tau_alpha(j)
/// tau_rgb(j) LH_j and the local occlusion O_env = sum_j tau_alpha(j) LH_j, with the TF
/// averaged over each bin; uploaded as one small RGBA32F texture (n_c texels). The Raycaster
/// (shading = colorBleeding) reads it with two lookups per sample: the cell's cluster id,
/// then its (E_env, O_env).
/// Inports  histograms (LocalHistograms), tf.
/// Outport  colorBleeding.
/// Properties:
///   strength  weight of the environment's chroma (0..4, default 1):
///             chroma = mix(tau_rgb, E_env / O_env, min(strength O_env, 1)).
///   filter    nearest (default: the sample's cell, two lookups per sample, as in the paper)
///             | trilinear (the eight cells around the sample blended: 16 lookups, smooth
///             where cells are larger than voxels).
/// Stats: clusters.
class ColorBleeding : public Processor {
    LUCENT_PROCESSOR(ColorBleeding, "ColorBleeding", "Lighting",
                     "Environment color and local occlusion per cluster (dynamic ambient occlusion)")
public:
    ColorBleeding();
    void process(ProcessContext& ctx) override;
    bool usesImageSize() const override { return false; }

    Inport<LocalHistogramData> histograms{"histograms", "clustered local histograms"};
    Inport<TransferFunction> tf{"tf", "transfer function"};
    Outport<ColorBleedingData> colorBleeding{"colorBleeding", "E_env and O_env per cluster"};

    FloatProperty strength;
    OptionProperty filter;
};

}  // namespace lucent
