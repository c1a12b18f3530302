#include "processors/raytracingproperties.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/strutil.h"

namespace lucent {

std::vector<IndexRegion> parseIndexRegions(const std::string& text) {
    std::vector<IndexRegion> regions;
    std::stringstream all(text);
    std::string part;
    int index = 0;
    while (std::getline(all, part, ';')) {
        ++index;
        if (part.find_first_not_of(" \t\r\n") == std::string::npos) continue;
        std::istringstream in(part);
        IndexRegion r;
        std::string extra;
        std::string where = "region " + std::to_string(index) + " '" + part + "'";
        if (!(in >> r.lo >> r.hi >> r.n) || (in >> extra))
            throw ValueError(where + ": expected three numbers 'lo hi n'");
        if (!std::isfinite(r.lo) || !std::isfinite(r.hi) || r.lo < 0.0f || r.hi > 1.0f || !(r.lo < r.hi))
            throw ValueError(where + ": needs 0 <= lo < hi <= 1 (transfer-function coordinates)");
        if (!std::isfinite(r.n) || !(r.n > 0.0f) || r.n > 100.0f)
            throw ValueError(where + ": the refraction index must be in (0, 100]");
        regions.push_back(r);
        if (int(regions.size()) > kMaxIndexRegions)
            throw ValueError("at most " + std::to_string(kMaxIndexRegions) + " index regions, got more");
    }
    return regions;
}

RayTracingProperties::RayTracingProperties(int defaultDepth)
    : depth("depth", "Recursion depth",
            "Generations of secondary rays (0: the plain raycaster's image)", defaultDepth, 0, 3,
            InvalidationLevel::InvalidProgram),
      hit("hit", "Hit", "What makes the surface a ray bounces off",
          {{"opacity", "Opacity threshold"}, {"iso", "Iso value"}}, "opacity",
          InvalidationLevel::InvalidProgram),
      hitThreshold("hitThreshold", "Hit threshold",
                   "hit = opacity: the transfer-function alpha at which a ray hits", 0.5f, 0.0f,
                   1.0f, InvalidationLevel::InvalidParameters),
      isoValue("isoValue", "Iso value",
               "hit = iso: the transfer-function coordinate of the surface", 0.5f, 0.0f, 1.0f,
               InvalidationLevel::InvalidParameters),
      reflectivity("reflectivity", "Reflectivity", "Weight r of the mirror-reflected ray", 0.5f,
                   0.0f, 1.0f, InvalidationLevel::InvalidProgram),
      transmissivity("transmissivity", "Transmissivity", "Weight t of the refracted ray", 0.0f,
                     0.0f, 1.0f, InvalidationLevel::InvalidProgram),
      indexOutside("indexOutside", "Refraction index outside",
                   "Where the hit criterion is false (air 1.0)", 1.0f, 0.01f, 100.0f,
                   InvalidationLevel::InvalidParameters),
      indexInside("indexInside", "Refraction index inside",
                  "Where the hit criterion is true (glass 1.5)", 1.5f, 0.01f, 100.0f,
                  InvalidationLevel::InvalidParameters),
      indexRegions("indexRegions", "Refraction index regions",
                   "'lo hi n; ...': the index of the material whose transfer-function "
                   "coordinate lies in [lo, hi); elsewhere indexOutside / indexInside",
                   "", InvalidationLevel::InvalidParameters),
      environment("environment", "Environment", "What rays leaving the volume see",
                  {{"color", "Background color"}, {"gradient", "Background to sky gradient"}},
                  "color", InvalidationLevel::InvalidProgram),
      skyColor("skyColor", "Sky color",
               "environment = gradient: the color straight up (world +y); straight down is "
               "the background",
               {0.55f, 0.7f, 0.95f, 1.0f}, InvalidationLevel::InvalidParameters) {
    depth.setQualityKnob();
}

std::vector<Property*> RayTracingProperties::all() {
    return {&depth,        &hit,          &hitThreshold, &isoValue,     &reflectivity,
            &transmissivity, &indexOutside, &indexInside, &indexRegions, &environment, &skyColor};
}

float RayTracingProperties::effectiveReflectivity() const {
    float sum = reflectivity.get() + transmissivity.get();
    return sum > 1.0f ? reflectivity.get() / sum : reflectivity.get();
}

float RayTracingProperties::effectiveTransmissivity() const {
    float sum = reflectivity.get() + transmissivity.get();
    return sum > 1.0f ? transmissivity.get() / sum : transmissivity.get();
}

}  // namespace lucent
