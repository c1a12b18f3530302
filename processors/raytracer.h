#pragma once
#include <array>
#include <memory>

#include "processors/raycaster.h"
#include "processors/raytracingproperties.h"

namespace lucent {

/// GPU volume ray tracing: mirror reflection and refraction (Snell's law) on top of the
/// Raycaster's direct volume rendering, with the Raycaster's shading and shadows (it is a
/// Raycaster, with every one of its ports and properties). docs/raytracing.md has the model.
///
/// Each ray is cast as by the Raycaster until its first hit, where the hit criterion
/// (`hit`: TF alpha >= hitThreshold, or s >= isoValue) changes from the ray's side to the
/// other, refined by bisection. There it leaves a reflected ray (weight r) and a refracted
/// one (weight t; total internal reflection turns it into the reflected direction), written
/// as new ray textures (origin + weight, direction + side); the rest, 1 - r - t, goes on
/// straight as plain direct volume rendering:
///   C = C_front + (1 - A_front) ((1 - r - t) C_behind + r C_reflected + t C_refracted).
/// Generation k + 1 runs the same ray-casting shader again, from those textures; a ray of
/// the last generation (depth) is cast to the box without hits. Rays leaving the volume see
/// the environment. Depth 0 is the Raycaster's image.
/// Properties (besides the Raycaster's): depth (0..3), hit, hitThreshold, isoValue,
/// reflectivity, transmissivity (r + t > 1 is scaled to 1), indexOutside, indexInside,
/// environment (color | gradient), skyColor.
/// Statistics: "passes" (ray-casting passes run), "samples" with countSamples.
class RayTracer : public Raycaster {
    LUCENT_PROCESSOR(RayTracer, "RayTracer", "Rendering",
                     "Volume ray tracing: mirror reflection and refraction through secondary "
                     "ray textures, depth 0-3")
public:
    RayTracer();
    void process(ProcessContext& ctx) override;
    std::map<std::string, std::string> shaderDefines() const override;

    RayTracingProperties rt;

protected:
    bool needsGradients() const override;
    double skipIsoValue() const override;
    bool skippingAllowed() const override;

private:
    /// The secondary rays of one generation: reflected (0) and refracted (1), each an
    /// origin + weight and a direction + side texture.
    struct Generation {
        std::array<std::unique_ptr<Texture2D>, 4> rays;  // reflect o, d, refract o, d
        std::unique_ptr<Framebuffer> fbo;  // accumulation target + the children's textures (GL: made in process)
        glm::ivec2 size{0};
    };
    /// What every pass of one frame sets alike, computed once per frame.
    struct FrameUniforms {
        glm::mat3 directionToWorld{1.0f};
        glm::mat3 directionToTexture{1.0f};
        glm::mat4 clipToTexture{1.0f};
        std::vector<IndexRegion> regions;
        /// Not a uniform: every pass's shadow-ray budget on llvmpipe (shadowLoopBudget),
        /// asked once per frame.
        std::optional<int> loopBudget;
        void set(Program& program, const RayTracingProperties& rt) const;
    };
    void trace(ProcessContext& ctx, const Inputs& in, const FrameUniforms& frame, int generation,
               int kind, int& passes);
    std::array<Generation, 4> generations_;  // [k]: the rays written by generation k - 1
    bool skippedEnds_ = false;  // a pass of this frame skipped at the rays' ends only
    bool fixedStep_ = false;    // a pass of this frame took whole steps (FIXED_STEP)
};

}  // namespace lucent
