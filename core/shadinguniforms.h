#pragma once
// The C++ side of shaders/lib/gradients.glsl, shading.glsl, shadowrays.glsl and
// lightspace.glsl: every raycaster that includes them (the built-in Raycaster, plugins) and
// every shadow processor sets their uniforms through these.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/properties.h"

namespace lucent {

class Program;
struct Camera;
struct Light;
struct LightFrame;
struct ViewFrame;

struct ShadingMaterial {
    float ka = 1.0f;
    float kd = 1.0f;
    float ks = 1.0f;
    float shininess = 20.0f;
};

/// The gradient filters of lib/gradients.glsl in the order of its GRADIENT_METHOD values, for
/// every property that picks one (the Raycaster, GradientPrecompute, plugins' raycasters).
std::vector<OptionProperty::Option> gradientFilterOptions();
/// GRADIENT_FORWARD .. GRADIENT_FILTERED_SOBEL for a filter key (central for any other).
std::string gradientMethodDefine(const std::string& key);

/// voxelStep, textureToWorld and gradientToWorld = M^-T diag(dims), which takes a voxel-unit
/// gradient to world space (docs/shading-model.md).
void setGradientUniforms(Program& program, const ViewFrame& frame, glm::ivec3 dims);
/// GRADIENT_WORLD_SIGNS for raycaster.frag where that gradientToWorld is c diag(s), c > 0 and
/// s of ±1 (to float rounding): a volume of cubic voxels whose axes are the world's, the
/// usual case. The world gradient then points along the voxel-unit gradient with the signs s,
/// and the built-in shading, which uses its direction only, skips the matrix.
void addGradientWorldDefine(std::map<std::string, std::string>& defines,
                            const glm::mat4& textureToWorld, glm::ivec3 dims);
/// LIGHT_DIRECTIONAL and CAMERA_ORTHOGRAPHIC (0 or 1) for lib/shading.glsl: the light's and
/// the camera's kind compiled in, so no sample pays for the other kind's code (llvmpipe runs
/// both sides of a branch on a uniform). Without them the shader reads the uniforms.
void addShadingDefines(std::map<std::string, std::string>& defines, const Light& light,
                       const Camera& camera);
/// The light in the texture space of a volume whose texture-to-world matrix is given: a
/// point light's position, a directional light's direction towards it (w 0, so the matrix's
/// translation does not move it). Not finite where the matrix is not invertible.
glm::dvec3 lightInTexture(const Light& light, const glm::mat4& textureToWorld);
/// Whether `light` is a point light that lies outside the box textureToWorld([0,1]^3) by more
/// than a thousandth of the box in texture space, so that no sample of a ray caster (all of
/// them in the box, to the entry points' rounding) lies within 1e-12 of it: LIGHT_OFF_SAMPLES
/// for lib/shading.glsl, which then takes every sample's light and half vector from its
/// position alone. False for directional lights, and where the matrix is not invertible.
bool lightOffSamples(const Light& light, const glm::mat4& textureToWorld);
/// SHININESS_BITS for lib/shading.glsl where the shininess is an integer in [0, 1023]: the
/// number of its binary digits (0 for 0). The specular power is then taken by squarings and
/// a multiply per set bit, exact to float rounding and cheaper than llvmpipe's pow; the bits
/// themselves stay a uniform, so one program serves every exponent of the same length (at
/// most 11 programs however the shininess is dragged). Nothing for other shininesses (pow).
void addShininessDefine(std::map<std::string, std::string>& defines, float shininess);
/// The light, the material and the view of lib/shading.glsl.
void setShadingUniforms(Program& program, const Light& light, const ShadingMaterial& material,
                        const Camera& camera);
/// SHADE_DISTANT's uniforms (lib/shading.glsl): the light and the viewer at infinity, seen
/// from `centre` (world space; the volume's centre): the unit vectors toward the viewer and
/// the light, their half vector (0 where the light is opposite the viewer) and the light's
/// attenuation at the centre's distance.
/// Every sample is then lit alike but for its normal, as VTK's fixed-point mapper shades.
void setDistantShadingUniforms(Program& program, const Light& light, const Camera& camera,
                               const glm::vec3& centre);

/// m where `rate` is exactly 2^m with m in [-6, 6], else nothing: the sampling rates (samples
/// per voxel length) whose rays take whole steps of 2^-m voxels and one partial step at the end
/// (FIXED_STEP in raycaster.frag, SHADOW_FIXED_STEP in lib/shadowrays.glsl), so that a whole
/// step's opacity correction is m square roots instead of a pow.
std::optional<int> fixedStepExponent(float rate);
/// fixedStepExponent(rate) where every ray through a volume of `dims` voxels (at most its
/// diagonal long) takes fewer than `maxSteps` whole steps at that rate, else nothing: a
/// shader's sample limit would otherwise stretch the steps (never for a real volume).
std::optional<int> fixedStepExponent(float rate, const glm::vec3& dims, float maxSteps);

struct ShadowRaySettings {
    float rate = 1.0f;       // samples per voxel length
    float threshold = 0.5f;  // opaque rays
    float bias = 1.0f;       // voxel lengths
};

/// The light in texture space (position, or direction towards it) and the shadow-ray
/// settings of lib/shadowrays.glsl, for a volume whose texture-to-world matrix is given.
void setShadowRayUniforms(Program& program, const Light& light, const glm::mat4& textureToWorld,
                          const ShadowRaySettings& settings);
/// The uniforms of lib/lightspace.glsl.
void setLightFrameUniforms(Program& program, const LightFrame& frame);
/// Whether a light map's lookups can step along the ray (LIGHT_AFFINE in lib/shadows.glsl):
/// a directional light, whose map frame is orthographic.
bool lightMapIsAffine(const LightFrame& frame, const Light& light);
/// LIGHT_AFFINE's textureToLightMap: texture position to the map's (u, v, depth).
void setAffineLightMapUniforms(Program& program, const LightFrame& frame,
                               const glm::mat4& textureToWorld);
/// The uniforms of lib/lightrays.glsl: the light frame and worldToTexture.
void setLightRayUniforms(Program& program, const LightFrame& frame,
                         const glm::mat4& textureToWorld);

}  // namespace lucent
