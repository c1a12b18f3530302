#include "core/reference/referenceview.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "core/volume.h"

namespace lucent {

glm::dmat4 referenceTextureToWorld(const Volume& volume) {
    glm::dvec3 extent = glm::dvec3(volume.dims()) * glm::dvec3(volume.spacing());
    double largest = std::max({extent.x, extent.y, extent.z});
    glm::dvec3 size = extent * (2.0 / largest);
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), -0.5 * size);
    m = glm::scale(m, size);
    return glm::dmat4(volume.worldTransform()) * m;
}

ReferenceView makeReferenceView(const Camera& camera, const Volume& volume, glm::ivec2 size) {
    ReferenceView v;
    v.size = size;
    v.textureToWorld = referenceTextureToWorld(volume);
    v.normalMatrix = glm::transpose(glm::inverse(glm::dmat3(v.textureToWorld)));
    glm::dvec3 c = glm::dvec3(v.textureToWorld * glm::dvec4(0.5, 0.5, 0.5, 1.0));
    glm::dvec3 corner = glm::dvec3(v.textureToWorld * glm::dvec4(1.0, 1.0, 1.0, 1.0));
    double r = glm::length(corner - c);

    v.eye = glm::dvec3(camera.eye);
    glm::dvec3 center(camera.center);
    v.viewDirection = glm::normalize(center - v.eye);
    v.orthographic = camera.projection == Camera::Projection::Orthographic;
    double d = glm::dot(c - v.eye, v.viewDirection);
    double farPlane = std::max(d + r * 1.01, 1e-3);
    double nearPlane = v.orthographic ? d - r * 1.01 : std::max(d - r * 1.01, farPlane * 1e-4);
    v.clip = {nearPlane, farPlane};

    v.view = glm::lookAt(v.eye, center, glm::dvec3(camera.up));
    double aspect = double(size.x) / double(std::max(size.y, 1));
    if (v.orthographic) {
        double h = double(camera.orthoHeight) * 0.5;
        v.projection = glm::ortho(-h * aspect, h * aspect, -h, h, nearPlane, farPlane);
    } else {
        v.projection = glm::perspective(glm::radians(double(camera.fovy)), aspect, nearPlane,
                                        farPlane);
    }
    v.clipToTexture = glm::inverse(v.projection * v.view * v.textureToWorld);
    return v;
}

bool clipToUnitBox(const glm::dvec3& origin, const glm::dvec3& dir, double& s0, double& s1) {
    s0 = 0.0;
    s1 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
        if (dir[i] == 0.0) {
            if (origin[i] < 0.0 || origin[i] > 1.0) return false;
            continue;
        }
        double a = (0.0 - origin[i]) / dir[i];
        double b = (1.0 - origin[i]) / dir[i];
        if (a > b) std::swap(a, b);
        s0 = std::max(s0, a);
        s1 = std::min(s1, b);
    }
    // A zero direction leaves s1 infinite: no segment.
    return std::isfinite(s1) && s1 > s0;
}

bool referencePixelRay(const ReferenceView& view, int x, int y, glm::dvec3& origin,
                       glm::dvec3& dir) {
    glm::dvec2 ndc((x + 0.5) / view.size.x * 2.0 - 1.0, (y + 0.5) / view.size.y * 2.0 - 1.0);
    glm::dvec4 a4 = view.clipToTexture * glm::dvec4(ndc, -1.0, 1.0);
    glm::dvec4 b4 = view.clipToTexture * glm::dvec4(ndc, 1.0, 1.0);
    if (!(a4.w != 0.0) || !(b4.w != 0.0)) return false;
    origin = glm::dvec3(a4) / a4.w;
    dir = glm::dvec3(b4) / b4.w - origin;
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(origin[i]) || !std::isfinite(dir[i])) return false;
    return true;
}

ReferenceRay referenceRay(const ReferenceView& view, int x, int y) {
    ReferenceRay ray;
    glm::dvec3 a, dir;
    if (!referencePixelRay(view, x, y, a, dir)) return ray;
    double s0, s1;
    if (!clipToUnitBox(a, dir, s0, s1)) return ray;
    ray.hit = true;
    ray.entry = glm::clamp(a + s0 * dir, 0.0, 1.0);
    ray.exit = glm::clamp(a + s1 * dir, 0.0, 1.0);
    return ray;
}

}  // namespace lucent
