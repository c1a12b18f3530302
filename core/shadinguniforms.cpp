#include "core/shadinguniforms.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/camera.h"
#include "core/gl/glprogram.h"
#include "core/light.h"
#include "core/lightframe.h"
#include "core/reference/referenceshading.h"
#include "core/scene.h"

namespace lucent {

std::vector<OptionProperty::Option> gradientFilterOptions() {
    return {{"forward", "Forward differences"},
            {"backward", "Backward differences"},
            {"central", "Central differences"},
            {"sobel", "Sobel 3x3x3"},
            {"filteredSobel", "Filtered Sobel"}};
}

std::string gradientMethodDefine(const std::string& key) {
    if (key == "forward") return "GRADIENT_FORWARD";
    if (key == "backward") return "GRADIENT_BACKWARD";
    if (key == "sobel") return "GRADIENT_SOBEL";
    if (key == "filteredSobel") return "GRADIENT_FILTERED_SOBEL";
    return "GRADIENT_CENTRAL";
}

namespace {
glm::mat3 gradientToWorldOf(const glm::mat4& textureToWorld, glm::ivec3 dims) {
    // Normals transform with the inverse transpose; the voxel-unit gradient becomes a
    // texture-space one by scaling with dims.
    glm::vec3 d(dims);
    glm::mat3 m(textureToWorld);
    glm::mat3 dimsScale(glm::vec3(d.x, 0, 0), glm::vec3(0, d.y, 0), glm::vec3(0, 0, d.z));
    return glm::inverse(glm::transpose(m)) * dimsScale;
}
}  // namespace

void setGradientUniforms(Program& program, const ViewFrame& frame, glm::ivec3 dims) {
    program.setUniform("voxelStep", 1.0f / glm::vec3(dims));
    program.setUniform("textureToWorld", frame.textureToWorld);
    program.setUniform("gradientToWorld", gradientToWorldOf(frame.textureToWorld, dims));
}

void addGradientWorldDefine(std::map<std::string, std::string>& defines,
                            const glm::mat4& textureToWorld, glm::ivec3 dims) {
    const glm::mat3 g = gradientToWorldOf(textureToWorld, dims);
    const float c = std::max({std::abs(g[0][0]), std::abs(g[1][1]), std::abs(g[2][2])});
    if (!(c > 0.0f) || !std::isfinite(c)) return;
    const float tolerance = 1e-6f * c;  // float rounding of dims / extent per axis
    std::string signs;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const float e = g[j][i];  // row i, column j
            if (i != j && !(std::abs(e) <= tolerance)) return;
            if (i == j && !(std::abs(std::abs(e) - c) <= tolerance)) return;
            if (i == j) signs += std::string(signs.empty() ? "" : ", ") + (e > 0.0f ? "1.0" : "-1.0");
        }
    defines["GRADIENT_WORLD_SIGNS"] = "vec3(" + signs + ")";
}

void addShadingDefines(std::map<std::string, std::string>& defines, const Light& light,
                       const Camera& camera) {
    const bool directional = light.type == Light::Type::Directional;
    defines["LIGHT_DIRECTIONAL"] = directional ? "1" : "0";
    // A directional light without a direction lights every sample along its own normal, as in
    // the reference (decided here in double, as the reference decides): only a light with a
    // direction has one light and half vector per ray (lib/shading.glsl SHADE_PER_RAY_LIGHT).
    if (directional && glm::length(glm::dvec3(light.position)) < kReferenceTinyLength)
        defines["LIGHT_NO_DIRECTION"] = "1";
    // A point light of attenuation (1, 0, 0) divides by 1 at every sample: compiled out
    // (LIGHT_UNATTENUATED), the same pixels bit for bit.
    if (!directional && light.attenuation == glm::vec3(1.0f, 0.0f, 0.0f))
        defines["LIGHT_UNATTENUATED"] = "1";
    defines["CAMERA_ORTHOGRAPHIC"] = camera.projection == Camera::Projection::Orthographic ? "1" : "0";
}

glm::dvec3 lightInTexture(const Light& light, const glm::mat4& textureToWorld) {
    const glm::dmat4 m(textureToWorld);
    const double det = glm::determinant(m);
    if (!(std::abs(det) > 0.0) || !std::isfinite(det))
        return glm::dvec3(std::numeric_limits<double>::quiet_NaN());
    const bool point = light.type == Light::Type::Point;
    return glm::dvec3(glm::inverse(m) * glm::dvec4(glm::dvec3(light.position), point ? 1.0 : 0.0));
}

bool lightOffSamples(const Light& light, const glm::mat4& textureToWorld) {
    if (light.type != Light::Type::Point) return false;
    const glm::dvec3 t = lightInTexture(light, textureToWorld);
    if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z)) return false;
    constexpr double kMargin = 1e-3;
    for (int k = 0; k < 3; ++k)
        if (t[k] < -kMargin || t[k] > 1.0 + kMargin) return true;
    return false;
}

void addShininessDefine(std::map<std::string, std::string>& defines, float shininess) {
    if (!(shininess >= 0.0f && shininess <= 1023.0f) || shininess != std::floor(shininess)) return;
    int bits = 0;
    for (int k = int(shininess); k > 0; k >>= 1) ++bits;
    defines["SHININESS_BITS"] = std::to_string(bits);
}

std::optional<int> fixedStepExponent(float rate) {
    int exponent = 0;
    // frexp: rate = mantissa 2^exponent with the mantissa in [0.5, 1).
    if (!(rate > 0.0f) || std::frexp(rate, &exponent) != 0.5f) return std::nullopt;
    const int m = exponent - 1;
    if (m < -6 || m > 6) return std::nullopt;
    return m;
}

std::optional<int> fixedStepExponent(float rate, const glm::vec3& dims, float maxSteps) {
    const std::optional<int> m = fixedStepExponent(rate);
    if (!m || !(glm::length(dims) * rate < maxSteps)) return std::nullopt;
    return m;
}

void setShadingUniforms(Program& program, const Light& l, const ShadingMaterial& material,
                        const Camera& cam) {
    program.setUniform("lightType", l.type == Light::Type::Point ? 0 : 1);
    program.setUniform("lightPosition", l.position);
    program.setUniform("lightAmbient", l.ambient);
    program.setUniform("lightDiffuse", l.diffuse);
    program.setUniform("lightSpecular", l.specular);
    program.setUniform("lightAttenuation", l.attenuation);
    program.setUniform("ka", material.ka);
    program.setUniform("kd", material.kd);
    program.setUniform("ks", material.ks);
    program.setUniform("shininess", material.shininess);
    // The material times the light, once per draw rather than at every sample: llvmpipe
    // compiles shaders without loop-invariant code motion (shaders/lib/hoisting.glsl).
    program.setUniform("ambientTerm", material.ka * l.ambient);
    program.setUniform("diffuseTerm", material.kd * l.diffuse);
    program.setUniform("specularTerm", material.ks * l.specular);
    program.setUniform("cameraOrthographic",
                       cam.projection == Camera::Projection::Orthographic ? 1 : 0);
    program.setUniform("eyePosition", cam.eye);
    program.setUniform("viewDirection", glm::normalize(cam.center - cam.eye));
}

void setDistantShadingUniforms(Program& program, const Light& l, const Camera& cam,
                               const glm::vec3& centre) {
    glm::dvec3 c(centre), eye(cam.eye);
    // An orthographic camera's view vector is the exact shader's, to the bit: where a normal
    // is edge-on to the view, the two-sided flip turns on the last bit of V.
    const glm::vec3 axis = cam.center - cam.eye;
    glm::dvec3 V = glm::length(axis) > 0.0f ? glm::dvec3(-glm::normalize(axis)) : glm::dvec3(0, 0, 1);
    if (cam.projection != Camera::Projection::Orthographic && glm::length(eye - c) > 1e-12)
        V = glm::normalize(eye - c);  // a camera on the centre looks along its axis
    const bool point = l.type == Light::Type::Point;
    glm::dvec3 toLight = point ? glm::dvec3(l.position) - c : glm::dvec3(l.position);
    const double d = glm::length(toLight);
    glm::dvec3 L = d > 1e-12 ? toLight / d : V;  // a light on the centre: lit head-on
    const double att = referenceAttenuation(l, c);  // the model's, at the centre
    glm::dvec3 h = V + L;
    // The light opposite the viewer: no half vector; the shader then uses N, as per sample.
    glm::dvec3 H = glm::length(h) >= 1e-6 ? glm::normalize(h) : glm::dvec3(0.0);
    program.setUniform("distantView", glm::vec3(V));
    program.setUniform("distantLight", glm::vec3(L));
    program.setUniform("distantHalf", glm::vec3(H));
    program.setUniform("distantAttenuation", float(att));
}

void setShadowRayUniforms(Program& program, const Light& l, const glm::mat4& textureToWorld,
                          const ShadowRaySettings& settings) {
    program.setUniform("shadowLightIsPoint", l.type == Light::Type::Point ? 1 : 0);
    program.setUniform("shadowLight", glm::vec3(lightInTexture(l, textureToWorld)));
    program.setUniform("shadowRate", settings.rate);
    program.setUniform("shadowThreshold", settings.threshold);
    program.setUniform("shadowBias", settings.bias);
}

void setLightFrameUniforms(Program& program, const LightFrame& f) {
    program.setUniform("lightProjection", int(f.projection));
    program.setUniform("lightOrigin", glm::vec3(f.origin));
    program.setUniform("lightForward", glm::vec3(f.forward));
    program.setUniform("lightRight", glm::vec3(f.right));
    program.setUniform("lightUp", glm::vec3(f.up));
    program.setUniform("lightExtent", float(f.extent));
}

bool lightMapIsAffine(const LightFrame& frame, const Light& light) {
    return frame.projection == LightFrame::Projection::Orthographic &&
           light.type == Light::Type::Directional;
}

void setAffineLightMapUniforms(Program& program, const LightFrame& frame,
                               const glm::mat4& textureToWorld) {
    program.setUniform("textureToLightMap",
                       glm::mat4(frame.orthographicProjection() * glm::dmat4(textureToWorld)));
}

void setLightRayUniforms(Program& program, const LightFrame& frame,
                         const glm::mat4& textureToWorld) {
    setLightFrameUniforms(program, frame);
    program.setUniform("worldToTexture", glm::mat4(glm::inverse(glm::dmat4(textureToWorld))));
}

}  // namespace lucent
