#pragma once
// The C++ side of shaders/lib/gradients.glsl and shaders/lib/shading.glsl: every raycaster
// that includes them (the built-in Raycaster, plugins) sets their uniforms through these.
#include <glm/glm.hpp>

namespace lucent {

class Program;
struct Camera;
struct Light;
struct ViewFrame;

struct ShadingMaterial {
    float ka = 1.0f;
    float kd = 1.0f;
    float ks = 1.0f;
    float shininess = 20.0f;
};

/// voxelStep, textureToWorld and gradientToWorld = M^-T diag(dims), which takes a voxel-unit
/// gradient to world space (docs/shading-model.md).
void setGradientUniforms(Program& program, const ViewFrame& frame, glm::ivec3 dims);
/// The light, the material and the view of lib/shading.glsl.
void setShadingUniforms(Program& program, const Light& light, const ShadingMaterial& material,
                        const Camera& camera);

}  // namespace lucent
