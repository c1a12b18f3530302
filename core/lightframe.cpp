#include "core/lightframe.h"

#include <algorithm>
#include <cmath>

namespace lucent {

namespace {

double signNotZero(double v) { return v < 0.0 ? -1.0 : 1.0; }

void completeFrame(LightFrame& f) {
    glm::dvec3 a = std::abs(f.forward.y) < 0.99 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    f.right = glm::normalize(glm::cross(f.forward, a));
    f.up = glm::cross(f.right, f.forward);
}

}  // namespace

glm::dvec2 octahedralEncode(const glm::dvec3& n) {
    double l1 = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
    if (!(l1 > 0.0)) return {0.5, 0.5};
    glm::dvec2 p(n.x / l1, n.y / l1);
    if (n.z < 0.0)
        p = glm::dvec2((1.0 - std::abs(p.y)) * signNotZero(p.x),
                       (1.0 - std::abs(p.x)) * signNotZero(p.y));
    return p * 0.5 + 0.5;
}

glm::dvec3 octahedralDecode(const glm::dvec2& uv) {
    glm::dvec2 p = uv * 2.0 - 1.0;
    glm::dvec3 n(p.x, p.y, 1.0 - std::abs(p.x) - std::abs(p.y));
    if (n.z < 0.0) {
        double x = n.x;
        n.x = (1.0 - std::abs(n.y)) * signNotZero(x);
        n.y = (1.0 - std::abs(x)) * signNotZero(n.y);
    }
    return glm::normalize(n);
}

LightFrame makeLightFrame(const Light& light, const glm::dmat4& t) {
    glm::dvec3 c(t * glm::dvec4(0.5, 0.5, 0.5, 1.0));
    double r = 0.0;
    for (int i = 0; i < 8; ++i) {
        glm::dvec3 corner(t * glm::dvec4(i & 1, (i >> 1) & 1, (i >> 2) & 1, 1.0));
        r = std::max(r, glm::length(corner - c));
    }
    r = std::max(r, 1e-9);
    LightFrame f;
    glm::dvec3 p(light.position);
    if (light.type == Light::Type::Directional) {
        double len = glm::length(p);
        f.projection = LightFrame::Projection::Orthographic;
        f.forward = len > 0.0 ? -p / len : glm::dvec3(0, 0, -1);
        f.origin = c - 1.01 * r * f.forward;
        f.extent = 1.01 * r;
    } else {
        glm::dvec3 toCentre = c - p;
        double dist = glm::length(toCentre);
        f.origin = p;
        f.forward = dist > 0.0 ? toCentre / dist : glm::dvec3(0, 0, -1);
        if (dist > 1.05 * r) {
            f.projection = LightFrame::Projection::Perspective;
            f.extent = 1.01 * std::tan(std::asin(r / dist));
        } else {
            f.projection = LightFrame::Projection::Omnidirectional;
            f.extent = 1.0;
        }
    }
    completeFrame(f);
    return f;
}

glm::dmat4 LightFrame::orthographicProjection() const {
    // Rows: u = right.(x - o) / 2e + 0.5, v = up.(x - o) / 2e + 0.5, depth = forward.(x - o).
    const glm::dvec3 ru = right / (2.0 * extent), uu = up / (2.0 * extent);
    glm::dmat4 m(0.0);  // column-major: m[column][row]
    for (int c = 0; c < 3; ++c) {
        m[c][0] = ru[c];
        m[c][1] = uu[c];
        m[c][2] = forward[c];
    }
    m[3] = glm::dvec4(0.5 - glm::dot(origin, ru), 0.5 - glm::dot(origin, uu), -glm::dot(origin, forward), 1.0);
    return m;
}

bool LightFrame::project(const glm::dvec3& x, glm::dvec3& uvd) const {
    glm::dvec3 d = x - origin;
    switch (projection) {
    case Projection::Orthographic: {
        uvd = {glm::dot(d, right) / (2.0 * extent) + 0.5, glm::dot(d, up) / (2.0 * extent) + 0.5,
               glm::dot(d, forward)};
        return uvd.x >= 0.0 && uvd.x <= 1.0 && uvd.y >= 0.0 && uvd.y <= 1.0;
    }
    case Projection::Perspective: {
        double z = glm::dot(d, forward);
        if (!(z > 0.0)) return false;
        uvd = {glm::dot(d, right) / (z * extent) * 0.5 + 0.5,
               glm::dot(d, up) / (z * extent) * 0.5 + 0.5, glm::length(d)};
        return uvd.x >= 0.0 && uvd.x <= 1.0 && uvd.y >= 0.0 && uvd.y <= 1.0;
    }
    case Projection::Omnidirectional: {
        double len = glm::length(d);
        glm::dvec3 n = len > 0.0 ? d / len : forward;
        glm::dvec2 uv = octahedralEncode({glm::dot(n, right), glm::dot(n, up), glm::dot(n, forward)});
        uvd = {uv.x, uv.y, len};
        return true;
    }
    }
    return false;
}

void LightFrame::ray(const glm::dvec2& uv, glm::dvec3& o, glm::dvec3& d) const {
    glm::dvec2 p = uv * 2.0 - 1.0;
    switch (projection) {
    case Projection::Orthographic:
        o = origin + right * (p.x * extent) + up * (p.y * extent);
        d = forward;
        return;
    case Projection::Perspective:
        o = origin;
        d = glm::normalize(forward + right * (p.x * extent) + up * (p.y * extent));
        return;
    case Projection::Omnidirectional: {
        glm::dvec3 n = octahedralDecode(uv);
        o = origin;
        d = n.x * right + n.y * up + n.z * forward;
        return;
    }
    }
}

}  // namespace lucent
