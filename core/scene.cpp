#include "core/scene.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "core/camera.h"
#include "core/volume.h"

namespace lucent {

glm::mat4 volumeTextureToWorld(const Volume& v) {
    glm::vec3 extent = glm::vec3(v.dims()) * v.spacing();
    float largest = std::max({extent.x, extent.y, extent.z});
    glm::vec3 size = extent * (2.0f / largest);
    glm::mat4 m = glm::translate(glm::mat4(1.0f), -0.5f * size);
    m = glm::scale(m, size);
    return v.worldTransform() * m;
}

ViewFrame viewFrame(const Camera& camera, const Volume& volume, glm::ivec2 imageSize) {
    ViewFrame f;
    f.textureToWorld = volumeTextureToWorld(volume);
    glm::vec3 c = glm::vec3(f.textureToWorld * glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    glm::vec3 corner = glm::vec3(f.textureToWorld * glm::vec4(1.0f, 1.0f, 1.0f, 1.0f));
    float r = glm::length(corner - c);
    f.clip = camera.clipPlanesFor(c, r);
    f.view = camera.viewMatrix();
    float aspect = float(imageSize.x) / float(std::max(imageSize.y, 1));
    f.projection = camera.projectionMatrix(aspect, f.clip.x, f.clip.y);
    return f;
}


namespace {
/// The data range's width; an empty range maps as if it were [lo, lo + 1].
double dataSpan(const Volume& v) {
    glm::dvec2 r = v.dataRange();
    double span = r.y - r.x;
    return span > 0.0 ? span : 1.0;
}
}  // namespace

glm::vec2 volumeTextureToTF(const Volume& v) {
    // Texture value t is the stored value / textureValueScale() (unsigned/signed normalized
    // formats; R32F holds the value itself).
    double span = dataSpan(v);
    double s = v.textureValueScale() / span;
    double o = -v.dataRange().x / span;
    return {float(s), float(o)};
}

double volumeValueToTF(const Volume& v, double value) {
    return (value - v.dataRange().x) / dataSpan(v);
}

}  // namespace lucent
