#pragma once
// The ray-tracing properties of the RayTracer, declared once and shared with the
// ReferenceRaycaster, so that `lucent sweep` can hand a RayTracer's settings to the CPU
// reference (docs/raytracing.md).
#include <vector>

#include "core/properties.h"

namespace lucent {

/// A refraction index for the transfer-function coordinates [lo, hi); a region reaching 0 or
/// 1 also holds the coordinates beyond, where the transfer function is constant.
struct IndexRegion {
    float lo = 0.0f, hi = 1.0f, n = 1.0f;
};
inline constexpr int kMaxIndexRegions = 8;

/// "lo hi n; lo hi n; ..." (up to kMaxIndexRegions, 0 <= lo < hi <= 1, 0 < n <= 100; empty:
/// none). Throws ValueError naming the region and what is wrong.
std::vector<IndexRegion> parseIndexRegions(const std::string& text);

/// The `indexRegions` property: a string checked by parseIndexRegions.
class IndexRegionsProperty : public StringProperty {
public:
    using StringProperty::StringProperty;

protected:
    void validate(const std::string& v) const override { parseIndexRegions(v); }
};

struct RayTracingProperties {
    /// defaultDepth: 1 for the RayTracer; 0 for the reference, which then renders as the
    /// plain Raycaster unless a RayTracer's settings are copied in.
    explicit RayTracingProperties(int defaultDepth);

    IntProperty depth;             // recursion depth 0..3
    OptionProperty hit;            // opacity | iso
    FloatProperty hitThreshold;    // hit = opacity: TF alpha that makes a surface
    FloatProperty isoValue;        // hit = iso: TF coordinate of the surface
    FloatProperty reflectivity;    // r
    FloatProperty transmissivity;  // t
    FloatProperty indexOutside;    // n where the hit criterion is false
    FloatProperty indexInside;     // n where it is true
    IndexRegionsProperty indexRegions;  // n per transfer-function region
    OptionProperty environment;    // color | gradient
    ColorProperty skyColor;

    std::vector<Property*> all();
    /// r and t as the passes use them: r + t scaled down to 1 when above it.
    float effectiveReflectivity() const;
    float effectiveTransmissivity() const;
};

}  // namespace lucent
