#include "core/camera.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "core/strutil.h"

namespace lucent {

glm::mat4 Camera::viewMatrix() const { return glm::lookAt(eye, center, up); }

glm::mat4 Camera::projectionMatrix(float aspect, float n, float f) const {
    if (projection == Projection::Orthographic) {
        float h = orthoHeight * 0.5f;
        return glm::ortho(-h * aspect, h * aspect, -h, h, n, f);
    }
    return glm::perspective(glm::radians(fovy), aspect, n, f);
}

glm::vec2 Camera::clipPlanesFor(const glm::vec3& c, float r) const {
    glm::vec3 dir = glm::normalize(center - eye);
    float d = glm::dot(c - eye, dir);
    float farPlane = std::max(d + r * 1.01f, 1e-3f);
    if (projection == Projection::Orthographic) {
        // Orthographic rays are parallel: the near plane may lie behind the eye.
        return {d - r * 1.01f, farPlane};
    }
    // Inside the bounding sphere the near plane must stay positive but small, so the
    // near-plane clipping of the proxy geometry gives correct entry points.
    float nearPlane = std::max(d - r * 1.01f, farPlane * 1e-4f);
    return {nearPlane, farPlane};
}

void Camera::orbit(float degrees) {
    glm::mat4 rot = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::normalize(up));
    eye = center + glm::vec3(rot * glm::vec4(eye - center, 0.0f));
}

std::string cameraToString(const Camera& c) {
    return "eye=" + formatVec(c.eye) + ";center=" + formatVec(c.center) + ";up=" + formatVec(c.up) +
           ";fovy=" + formatFloat(c.fovy) + ";projection=" +
           (c.projection == Camera::Projection::Perspective ? "perspective" : "orthographic") +
           ";orthoHeight=" + formatFloat(c.orthoHeight);
}

Camera cameraFromString(const std::string& s, const Camera& base) {
    Camera c = base;
    auto kv = parseKeyValues(s, {"eye", "center", "up", "fovy", "projection", "orthoHeight"},
                             "camera");
    for (auto& [k, v] : kv) {
        if (k == "eye") c.eye = parseVec3(v, "camera eye");
        else if (k == "center") c.center = parseVec3(v, "camera center");
        else if (k == "up") c.up = parseVec3(v, "camera up");
        else if (k == "fovy") c.fovy = parseFloat(v, "camera fovy");
        else if (k == "orthoHeight") c.orthoHeight = parseFloat(v, "camera orthoHeight");
        else if (k == "projection") {
            if (v == "perspective") c.projection = Camera::Projection::Perspective;
            else if (v == "orthographic") c.projection = Camera::Projection::Orthographic;
            else throw ValueError("camera projection: '" + v + "' (allowed: perspective, orthographic)");
        }
    }
    return c;
}

}  // namespace lucent
