#pragma once
#include <string>

#include <glm/glm.hpp>

namespace lucent {

/// A light source for Phong shading: a point light (position, with distance attenuation
/// 1 / (c + l d + q d^2)) or a directional light (position is the direction towards the light).
struct Light {
    enum class Type { Point, Directional };
    Type type = Type::Point;
    glm::vec3 position{2.0f, 2.0f, 3.0f};
    glm::vec3 ambient{0.3f};
    glm::vec3 diffuse{0.7f};
    glm::vec3 specular{0.5f};
    /// Constant, linear and quadratic attenuation coefficients. All zero is refused when set:
    /// the attenuation would divide by zero.
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f};

    bool operator==(const Light& o) const = default;
};

/// "type=point;position=x y z;ambient=r g b;diffuse=r g b;specular=r g b;attenuation=c l q"
std::string lightToString(const Light& l);
/// Omitted keys keep their value in `base`. Throws ValueError.
Light lightFromString(const std::string& s, const Light& base = Light{});

}  // namespace lucent
