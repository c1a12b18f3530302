#pragma once
// The properties the Raycaster and its CPU reference (ReferenceRaycaster) share, declared
// once: the same ids, types, ranges and defaults, so that values copy across by id (`lucent
// sweep --reference cpu`) and a network can swap one type for the other. Each processor adds
// them in its own order, among its own properties.
#include <vector>

#include "core/properties.h"

namespace lucent {

/// The Raycaster's shadow techniques (the `shadows` property).
std::vector<OptionProperty::Option> shadowOptions();
/// The Raycaster's `lighting` values (exact, distant).
std::vector<OptionProperty::Option> lightingOptions();
/// Where rays skip empty space (`emptySpaceMode` of the Raycaster, the ShadowVolume and the
/// ShadowMapper): auto, ends, bricks (OccupancyCache::skipEndsOnly).
std::vector<OptionProperty::Option> emptySpaceModeOptions();

struct RaycastingProperties {
    /// Gpu: the Raycaster's descriptions, and the invalidation of its shader (a property that
    /// changes the compiled features invalidates the program). Reference: the reference's
    /// descriptions (it ignores the GPU's quality knobs: "Ignored (...)") and parameters
    /// invalidation throughout, since no shader is compiled.
    enum class Role { Gpu, Reference };
    explicit RaycastingProperties(Role role);

    FloatProperty samplingRate;
    FloatProperty ertThreshold;
    ColorProperty background;
    CameraProperty camera;
    OptionProperty shading;
    BoolProperty ambient;
    BoolProperty diffuse;
    BoolProperty specular;
    OptionProperty lighting;
    FloatProperty ka;
    FloatProperty kd;
    FloatProperty ks;
    FloatProperty shininess;
    LightProperty light;
    OptionProperty gradient;
    OptionProperty gradientSource;
    OptionProperty shadows;
    FloatProperty shadowSamplingRate;
    FloatProperty shadowThreshold;
    FloatProperty shadowBias;
    BoolProperty emptySpaceSkipping;
    OptionProperty emptySpaceMode;
    BoolProperty skipEmptyPixels;
    BoolProperty countSamples;

private:
    RaycastingProperties(Role role, bool gpu);
};

}  // namespace lucent
