#include "processors/raytracer.h"

#include "core/error.h"
#include "core/gl/shadermanager.h"
#include "core/scene.h"

namespace lucent {

RayTracer::RayTracer() : rt(1) {
    for (Property* p : rt.all()) addProperty(*p);
}

bool RayTracer::needsGradients() const { return Raycaster::needsGradients() || rt.depth.get() > 0; }

double RayTracer::skipIsoValue() const {
    return rt.depth.get() > 0 && rt.hit.get() == "iso" ? rt.isoValue.get() : -1.0;
}

// An opacity hit at threshold 0 is everywhere, transparent space included.
bool RayTracer::skippingAllowed() const {
    return rt.depth.get() == 0 || rt.hit.get() == "iso" || rt.hitThreshold.get() > 0.0f;
}

std::map<std::string, std::string> RayTracer::shaderDefines() const {
    auto d = Raycaster::shaderDefines();
    d["RAY_TRACING"] = "1";
    if (rt.environment.get() == "gradient") d["ENVIRONMENT_GRADIENT"] = "1";
    if (rt.hit.get() == "iso") d["HIT_ISO"] = "1";
    // Secondary rays of weight 0 are never written: their code and passes are left out.
    if (rt.effectiveReflectivity() > 0.0f) d["SPAWN_REFLECT"] = "1";
    if (rt.effectiveTransmissivity() > 0.0f) d["SPAWN_REFRACT"] = "1";
    return d;
}

void RayTracer::process(ProcessContext& ctx) {
    Inputs in = gatherInputs();
    if (!target_) target_ = std::make_shared<RenderTarget>(in.size);
    else target_->resize(in.size);
    target_->clear();
    updateOccupancy(in);
    resetSampleCounter();
    FrameUniforms frame;
    ViewFrame view = viewFrame(camera.get(), *in.volume, in.size);
    frame.directionToWorld = glm::mat3(view.textureToWorld);
    frame.directionToTexture = glm::inverse(frame.directionToWorld);
    frame.clipToTexture = glm::inverse(view.textureToClip());
    frame.regions = parseIndexRegions(rt.indexRegions.get());
    // Every pass's shadow rays keep to llvmpipe's loop limit, as the Raycaster's do.
    frame.loopBudget = shadowLoopBudget(ctx, in);
    if (frame.loopBudget) resetLoopLimitCounter();  // every pass adds its pixels
    int passes = 0;
    skippedEnds_ = false;
    fixedStep_ = false;
    trace(ctx, in, frame, 0, 0, passes);
    readSampleCounter(ctx);
    warnLongRays(ctx, in);
    if (frame.loopBudget) reportLoopLimit(ctx, loopLimitPixels());
    reportSkipping(ctx, skippedEnds_);
    ctx.stats["passes"] = passes;
    ctx.stats["fixedStep"] = fixedStep_ ? 1.0 : 0.0;
    image.setData(target_);
}

// One ray-casting pass of generation `generation` (0: the primary rays from the entry and
// exit points; k > 0: the rays of kind `kind` that generation k - 1 wrote), adding its
// weighted colour into the image; then, depth first, the passes of the rays it spawned
// (each generation's textures are overwritten only after both kinds of its rays are done).
void RayTracer::FrameUniforms::set(Program& program, const RayTracingProperties& rt) const {
    program.setUniform("directionToWorld", directionToWorld);
    program.setUniform("directionToTexture", directionToTexture);
    program.setUniform("clipToTexture", clipToTexture);
    program.setUniform("skyColor", rt.skyColor.get());
    program.setUniform("hitValue", rt.hit.get() == "iso" ? rt.isoValue.get() : rt.hitThreshold.get());
    program.setUniform("reflectivity", rt.effectiveReflectivity());
    program.setUniform("transmissivity", rt.effectiveTransmissivity());
    program.setUniform("indexOutside", rt.indexOutside.get());
    program.setUniform("indexInside", rt.indexInside.get());
    program.setUniform("indexRegionCount", int(regions.size()));
    for (std::size_t k = 0; k < regions.size(); ++k)
        program.setUniform("indexRegions[" + std::to_string(k) + "]",
                           glm::vec3(regions[k].lo, regions[k].hi, regions[k].n));
}

void RayTracer::trace(ProcessContext& ctx, const Inputs& in, const FrameUniforms& frame,
                      int generation, int kind, int& passes) {
    const int depth = rt.depth.get();
    const bool spawn = generation < depth;
    auto defines = definesFor(in);
    if (generation > 0) defines["RAY_INPUT"] = "1";
    const std::optional<int>& loopBudget = frame.loopBudget;
    if (loopBudget) defines["LOOP_BUDGET"] = "1";
    if (spawn) {
        defines["RAY_SPAWN"] = "1";
        // Its rays look for their hit in every brick they pass (raycaster.frag).
        defines.erase("SKIP_ENDS");
        if (rt.effectiveReflectivity() + rt.effectiveTransmissivity() >= 1.0f)
            defines["SPAWN_STOPS"] = "1";
    } else {
        defines.erase("SPAWN_REFLECT");
        defines.erase("SPAWN_REFRACT");
    }
    const bool reflect = spawn && defines.count("SPAWN_REFLECT");
    const bool refract = spawn && defines.count("SPAWN_REFRACT");
    auto program = ctx.shaders->program({"fullscreen.vert", "raycaster.frag", "", defines});
    if (defines.count("SKIP_ENDS")) skippedEnds_ = true;
    // Only rays that look for no hit (the last generation) take whole steps at power-of-two
    // rates: raycaster.frag leaves FIXED_STEP out with RAY_SPAWN.
    if (defines.count("FIXED_STEP") && !spawn) fixedStep_ = true;
    setUniforms(*program, in);
    frame.set(*program, rt);
    bindInputs(in);
    if (loopBudget) program->setUniform("loopBudget", *loopBudget);
    if (generation > 0) {
        const Generation& g = generations_[std::size_t(generation)];
        g.rays[std::size_t(2 * kind)]->bind(0);
        g.rays[std::size_t(2 * kind + 1)]->bind(1);
    }

    // Output 0 adds into the image; outputs 1-4 are the next generation's ray textures.
    Generation* next = spawn ? &generations_[std::size_t(generation + 1)] : nullptr;
    if (next) {
        if (next->size != in.size) {
            for (auto& t : next->rays) t.reset();
            next->fbo.reset();
            next->size = in.size;
        }
        for (int k = 0; k < 4; ++k) {
            bool wanted = k < 2 ? reflect : refract;
            auto& tex = next->rays[std::size_t(k)];
            // Read with texelFetch only: the filter does not matter.
            if (wanted && !tex) tex = std::make_unique<Texture2D>(in.size, GL_RGBA32F);
        }
        if (!next->fbo) next->fbo = std::make_unique<Framebuffer>();
        next->fbo->attachColor(0, target_->color());
        next->fbo->attachDepth(target_->depth());
        GLenum buffers[5] = {GL_COLOR_ATTACHMENT0, GL_NONE, GL_NONE, GL_NONE, GL_NONE};
        for (int k = 0; k < 4; ++k) {
            if (!next->rays[std::size_t(k)]) continue;
            next->fbo->attachColor(k + 1, *next->rays[std::size_t(k)]);
            if ((k < 2 && reflect) || (k >= 2 && refract))
                buffers[k + 1] = GLenum(GL_COLOR_ATTACHMENT1 + k);
        }
        glNamedFramebufferDrawBuffers(next->fbo->id(), 5, buffers);
        next->fbo->checkComplete();
        next->fbo->bind(in.size);
    } else {
        target_->activate();
    }

    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    for (int k = 1; k <= 4; ++k) glDisablei(GL_BLEND, GLuint(k));
    glDisable(GL_CULL_FACE);
    // The primary pass writes the depth of the first contributing sample; later passes
    // leave it.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(generation == 0 ? GL_TRUE : GL_FALSE);
    program->use();
    empty_->bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    VertexArray::unbind();
    RenderTarget::deactivate();
    ++passes;
    // Rendering into a texture and then sampling it needs no barrier (only image stores do).
    if (!spawn) return;
    if (reflect) trace(ctx, in, frame, generation + 1, 0, passes);
    if (refract) trace(ctx, in, frame, generation + 1, 1, passes);
}

}  // namespace lucent
