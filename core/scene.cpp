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
// What the GL texture returns for a stored value: R8/R16 unsigned normalized (v / max),
// R16_SNORM signed normalized (v / 32767), R32F the value itself.
double textureScale(const Volume& v) {
    switch (v.type()) {
        case VoxelType::UInt8: return 255.0;
        case VoxelType::UInt16: return 65535.0;
        case VoxelType::Int16: return 32767.0;
        case VoxelType::Float32: return 1.0;
    }
    return 1.0;
}
}  // namespace

glm::vec2 volumeTextureToTF(const Volume& v) {
    glm::dvec2 r = v.dataRange();
    double span = r.y - r.x;
    if (!(span > 0.0)) span = 1.0;
    double s = textureScale(v) / span;
    double o = -r.x / span;
    return {float(s), float(o)};
}

double volumeValueToTF(const Volume& v, double value) {
    glm::dvec2 r = v.dataRange();
    double span = r.y - r.x;
    if (!(span > 0.0)) span = 1.0;
    return (value - r.x) / span;
}

}  // namespace lucent
