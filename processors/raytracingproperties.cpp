#include "processors/raytracingproperties.h"

namespace lucent {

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
            &transmissivity, &indexOutside, &indexInside, &environment, &skyColor};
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
