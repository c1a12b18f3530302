#pragma once
#include <memory>
#include <string>

#include "core/datatypes.h"
#include "core/gradientvolume.h"
#include "core/processor.h"
#include "core/properties.h"

namespace lucent {

/// Computes the gradient of the volume's transfer-function coordinate at every voxel centre
/// (a compute shader running the raycaster's own estimators), once per volume and method:
/// a camera, light or transfer-function change does not re-run it.
/// Inport   volume.
/// Outport  gradients: RGBA16F/RGBA32F 3D texture, xyz = gradient in voxel units, w = the
///          volume's value (core/gradientvolume.h), or RGBA8_SNORM (snorm8), or RGBA8 (unorm8:
///          the packed direction in offset binary, w the volume's value).
/// Properties:
///   method      forward | backward | central | sobel | filteredSobel (default sobel): the
///               filter's cost is paid once here instead of per sample.
///   format      float16 (8 bytes per voxel, default) | float32 (16 bytes per voxel) |
///               snorm8 | unorm8 (4 bytes per voxel).
///   carryValue  (default true) offer w as the volume's value where it is exact enough
///               (float32; float16 or unorm8 of an 8-bit volume): a shaded sample reads value and
///               gradient with one fetch instead of two. Off: the raycaster fetches the
///               volume too (the comparison of docs/performance.md). Changing it alone
///               re-uses the computed texels (statistic "computed" 0): they hold the same.
class GradientPrecompute : public Processor {
    LUCENT_PROCESSOR(GradientPrecompute, "GradientPrecompute", "Volume Processing",
                     "Precomputes per-voxel gradients for raycasters")
public:
    GradientPrecompute();
    void process(ProcessContext& ctx) override;
    bool usesImageSize() const override { return false; }

    Inport<Volume> volume{"volume", "the volume"};
    Outport<GradientVolume> gradients{"gradients", "per-voxel gradients"};
    OptionProperty method;
    OptionProperty format;
    BoolProperty carryValue;

private:
    std::shared_ptr<const GradientVolume> computed_;  // the last result, for carryValue changes
    std::string computedFor_;                          // its method and format
};

}  // namespace lucent
