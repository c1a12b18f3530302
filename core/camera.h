#pragma once
#include <string>

#include <glm/glm.hpp>

namespace lucent {

/// A look-at camera. Near and far planes are derived per frame from the scene bounds
/// (see clipPlanesFor) so the camera can move anywhere, inside the volume included.
struct Camera {
    enum class Projection { Perspective, Orthographic };
    glm::vec3 eye{0.0f, 0.0f, 3.0f};
    glm::vec3 center{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovy = 30.0f;        // degrees, perspective only
    float orthoHeight = 2.0f;  // world units visible vertically, orthographic only
    Projection projection = Projection::Perspective;

    glm::mat4 viewMatrix() const;
    glm::mat4 projectionMatrix(float aspect, float nearPlane, float farPlane) const;
    /// Near/far that enclose a bounding sphere (center c, radius r); near stays positive and
    /// small when the eye is inside the sphere.
    glm::vec2 clipPlanesFor(const glm::vec3& c, float r) const;
    /// Rotates eye (and up) about `center` around the up axis by `degrees`.
    void orbit(float degrees);

    bool operator==(const Camera& o) const = default;
};

/// "eye=x y z;center=x y z;up=x y z;fovy=f;projection=perspective|orthographic;orthoHeight=f"
std::string cameraToString(const Camera& c);
/// Parses the format above; omitted keys keep their value in `base`. Throws ValueError.
Camera cameraFromString(const std::string& s, const Camera& base = Camera{});

}  // namespace lucent
