#include "processors/raycaster.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/gl/glcontext.h"
#include "core/gl/shadermanager.h"
#include "core/scene.h"
#include "core/shadinguniforms.h"
#include "core/strutil.h"

namespace lucent {

namespace {
std::string shadowModeDefine(const std::string& key) {
    if (key == "opaqueRays") return "SHADOW_OPAQUE_RAYS";
    if (key == "alphaRays") return "SHADOW_ALPHA_RAYS";
    if (key == "shadowMap") return "SHADOW_MAP";
    if (key == "deepShadowMap") return "SHADOW_DEEP_MAP";
    if (key == "shadowVolume") return "SHADOW_VOLUME";
    return "SHADOW_NONE";
}
}  // namespace

Raycaster::Raycaster() : RaycastingProperties(Role::Gpu) {
    addPort(volume);
    addPort(entry);
    addPort(exit);
    addPort(tf);
    addPort(gradients);
    addPort(shadowMap);
    addPort(deepShadowMap);
    addPort(shadowVolume);
    addPort(colorBleeding);
    addPort(image);
    for (Property* p : std::initializer_list<Property*>{
             &samplingRate, &ertThreshold, &background, &camera, &shading, &ambient, &diffuse,
             &specular, &lighting, &ka, &kd, &ks, &shininess, &light, &gradient, &gradientSource,
             &shadows, &shadowSamplingRate, &shadowThreshold, &shadowBias, &emptySpaceSkipping,
             &emptySpaceMode, &skipEmptyPixels, &countSamples})
        addProperty(*p);
}

bool Raycaster::usesInport(const InportBase& in) const {
    const bool shaded = shading.get() != "none";
    if (&in == &gradients) return needsGradients() && gradient.get() == "precomputed";
    if (&in == &shadowMap) return shaded && shadows.get() == "shadowMap";
    if (&in == &deepShadowMap) return shaded && shadows.get() == "deepShadowMap";
    if (&in == &shadowVolume) return shaded && shadows.get() == "shadowVolume";
    if (&in == &colorBleeding) return shading.get() == "colorBleeding";
    return true;
}

void Raycaster::initialize(ProcessContext&) { empty_ = std::make_unique<VertexArray>(); }

std::map<std::string, std::string> Raycaster::shaderDefines() const {
    std::map<std::string, std::string> d;
    if (countSamples.get()) d["COUNT_SAMPLES"] = "1";
    if (skipping()) d["SKIP_EMPTY"] = "1";
    if (needsGradients()) {
        if (gradient.get() == "precomputed") d["GRADIENT_PRECOMPUTED"] = "1";
        else d["GRADIENT_METHOD"] = gradientMethodDefine(gradient.get());
        if (gradientSource.get() == "alpha") d["GRADIENT_FROM_ALPHA"] = "1";
    }
    if (shading.get() == "none") return d;  // no lighting code at all
    d["SHADING"] = "1";
    d["SHADE_AMBIENT"] = ambient.get() ? "1" : "0";
    d["SHADE_DIFFUSE"] = diffuse.get() ? "1" : "0";
    d["SHADE_SPECULAR"] = specular.get() && ks.get() > 0.0f ? "1" : "0";
    if (d["SHADE_SPECULAR"] == "1") addShininessDefine(d, shininess.get());
    addShadingDefines(d, light.get(), camera.get());
    if (lighting.get() == "distant") d["SHADE_DISTANT"] = "1";
    if (shadows.get() != "none") d["SHADOW_MODE"] = shadowModeDefine(shadows.get());
    if (shading.get() == "colorBleeding") d["COLOR_BLEEDING"] = "1";
    return d;
}

Raycaster::Inputs Raycaster::gatherInputs() const {
    Inputs in;
    in.volume = volume.data();
    in.entry = entry.data();
    in.exit = exit.data();
    in.tf = tf.data();
    const Volume& vol = *in.volume;
    const std::string& mode = shading.get();
    const bool shaded = mode != "none";
    if (needsGradients() && gradient.get() == "precomputed") {
        in.gradients = gradients.data();
        if (!in.gradients)
            throw Error("gradient is 'precomputed' but the gradients inport has no data "
                        "(connect a GradientPrecompute)");
        if (in.gradients->dims != vol.dims())
            throw Error("precomputed gradients are " + formatSize(in.gradients->dims) +
                        " but the volume is " + formatSize(vol.dims()));
    }
    if (mode == "colorBleeding" && !(in.colorBleeding = colorBleeding.data()))
        throw Error("shading is 'colorBleeding' but the colorBleeding inport has no data "
                    "(connect a ColorBleeding)");
    if (in.colorBleeding && in.colorBleeding->histograms &&
        in.colorBleeding->histograms->volumeDims != vol.dims()) {
        throw Error("the color-bleeding data were computed for a " +
                    formatSize(in.colorBleeding->histograms->volumeDims) + " volume but the volume is " +
                    formatSize(vol.dims()) + " (feed LocalHistograms the raycaster's volume)");
    }
    const std::string shadowMode = shadows.get();
    if (shadowMode != "none" && !shaded)
        throw Error("shadows '" + shadowMode + "' need shading 'phong' (shadows dim the diffuse "
                    "and specular light)");
    auto missing = [&](const char* port, const char* producer) {
        return Error("shadows is '" + shadowMode + "' but the " + port +
                     " inport has no data (connect a " + producer + ")");
    };
    if (shaded && shadowMode == "shadowMap" && !(in.shadowMap = shadowMap.data()))
        throw missing("shadowMap", "ShadowMapper");
    if (shaded && shadowMode == "deepShadowMap" && !(in.deepShadowMap = deepShadowMap.data()))
        throw missing("deepShadowMap", "DeepShadowMapper");
    if (shaded && shadowMode == "shadowVolume" && !(in.shadowVolume = shadowVolume.data()))
        throw missing("shadowVolume", "ShadowVolume");
    // A map made for another light shadows the wrong places: refuse it.
    auto checkLight = [&](const Light& made, const char* producer) {
        if (made == light.get()) return;
        throw Error(std::string("the ") + producer + " was made for the light '" +
                    lightToString(made) + "' but the raycaster shades with '" +
                    lightToString(light.get()) + "' (link the " + producer +
                    "'s light with the raycaster's)");
    };
    if (in.shadowMap) checkLight(in.shadowMap->light, "ShadowMapper");
    if (in.deepShadowMap) checkLight(in.deepShadowMap->light, "DeepShadowMapper");
    if (in.shadowVolume) checkLight(in.shadowVolume->light, "ShadowVolume");
    in.size = in.entry->size();
    return in;
}

const LightFrame* Raycaster::affineLightMap(const Inputs& in) const {
    const LightFrame* f = in.shadowMap       ? &in.shadowMap->frame
                          : in.deepShadowMap ? &in.deepShadowMap->frame
                                             : nullptr;
    return f && lightMapIsAffine(*f, light.get()) ? f : nullptr;
}

std::map<std::string, std::string> Raycaster::definesFor(const Inputs& in) const {
    auto defines = shaderDefines();
    // The shadow maps' lookup filters come with their data, not with a property of ours.
    if (in.shadowMap) defines["SHADOW_FILTER_RADIUS"] = std::to_string(in.shadowMap->filterRadius);
    if (in.deepShadowMap) defines["DEEP_SHADOW_BILINEAR"] = in.deepShadowMap->bilinear ? "1" : "0";
    // A directional light's map coordinates step along the ray instead of being projected.
    if (affineLightMap(in)) defines["LIGHT_AFFINE"] = "1";
    if (in.colorBleeding) defines["COLOR_BLEEDING_TRILINEAR"] = in.colorBleeding->trilinear ? "1" : "0";
    // So does the precomputed gradients' encoding.
    if (in.gradients && in.gradients->packed) {
        defines["GRADIENT_PACKED"] = "1";
        defines["GRADIENT_PACKED_SCALE"] = "float(" + formatFloat(GradientVolume::kPackedScale) + ")";
        if (in.gradients->offsetBinary) defines["GRADIENT_OFFSET_BINARY"] = "1";
    }
    // Shaded samples read value and gradient with one fetch where the texels hold both.
    if (in.gradients && in.gradients->carriesValue && defines.count("SHADING"))
        defines["GRADIENT_CARRIES_VALUE"] = "1";
    if (defines.count("SKIP_EMPTY") && skipsEndsOnly()) defines["SKIP_ENDS"] = "1";
    // The jumps go by the octant distances (updateOccupancy): the searches for the ends, or
    // the test at every sample.
    if (defines.count("SKIP_EMPTY") && occupancy_.octants()) defines["SKIP_OCTANTS"] = "1";
    // A point light outside the volume's box sits on no sample: its light and half vectors
    // never wait for a sample's normal (lib/shading.glsl LIGHT_OFF_SAMPLES). A subclass's
    // shaderDefines may decide it itself.
    const glm::mat4 textureToWorld = volumeTextureToWorld(*in.volume);
    if (defines.count("SHADING") && !defines.count("LIGHT_OFF_SAMPLES") &&
        lightOffSamples(light.get(), textureToWorld))
        defines["LIGHT_OFF_SAMPLES"] = "1";
    // An axis-aligned volume of cubic voxels: the gradient's world direction without the
    // matrix (GRADIENT_WORLD_SIGNS).
    if (needsGradients()) addGradientWorldDefine(defines, textureToWorld, in.volume->dims());
    // A sampling rate of 2^m: whole steps of 2^-m voxels from the entry and one partial step
    // at the end, so that a whole step's opacity correction is m square roots instead of a
    // pow (raycaster.frag FIXED_STEP; 9 % of an unshaded frame). Only where no ray can reach
    // the shader's sample limit, which would stretch the steps (never for a real volume).
    const glm::vec3 dims(in.volume->dims());
    if (auto m = fixedStepExponent(samplingRate.get(), dims, float(1 << 19)))  // MAX_SAMPLES 2^20
        defines["FIXED_STEP"] = std::to_string(*m);
    // The same for the shadow rays (lib/shadowrays.glsl, SHADOW_FIXED_STEP; MAX_SHADOW_SAMPLES 2^16).
    if (auto m = fixedStepExponent(shadowSamplingRate.get(), dims, float(1 << 15));
        m && castsShadowRays())
        defines["SHADOW_FIXED_STEP"] = std::to_string(*m);
    return defines;
}

bool Raycaster::skipsEndsOnly() const {
    return skipping() && occupancy_.skipEndsOnly(emptySpaceMode.get());
}

void Raycaster::setUniforms(Program& program, const Inputs& in) const {
    const Volume& vol = *in.volume;
    ViewFrame frame = viewFrame(camera.get(), vol, in.size);
    glm::vec3 dims(vol.dims());
    program.setUniform("volumeDims", dims);
    program.setUniform("samplingRate", samplingRate.get());
    program.setUniform("ertThreshold", ertThreshold.get());
    program.setUniform("background", background.get());
    program.setUniform("textureToClip", frame.textureToClip());
    program.setUniform("volumeToTF", volumeTextureToTF(vol));
    if (skipping()) occupancy_.bind(program);
    if (needsGradients()) {
        setGradientUniforms(program, frame, vol.dims());
        program.setUniform("tfTexelSize", 1.0f / float(TransferFunction::kTableSize));
    }
    if (shading.get() == "none") return;
    setShadingUniforms(program, light.get(), {ka.get(), kd.get(), ks.get(), shininess.get()},
                       camera.get());
    if (lighting.get() == "distant")
        setDistantShadingUniforms(program, light.get(), camera.get(),
                                  glm::vec3(frame.textureToWorld * glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
    if (shadows.get() != "none")
        setShadowRayUniforms(program, light.get(), frame.textureToWorld,
                             {shadowSamplingRate.get(), shadowThreshold.get(), shadowBias.get()});
    if (const LightFrame* f = affineLightMap(in)) setAffineLightMapUniforms(program, *f, frame.textureToWorld);
    if (in.shadowMap) setLightFrameUniforms(program, in.shadowMap->frame);
    if (in.deepShadowMap) {
        setLightFrameUniforms(program, in.deepShadowMap->frame);
        program.setUniform("deepShadowLayers", in.deepShadowMap->layers);
    }
    if (in.shadowVolume) {
        // Trilinear lookups blend the cells within one cell of the point: where a cell is
        // longer than the bias, that reaches into the material the sample sits on, which
        // then shadows its own surface. The lookup moves on until it is a cell away.
        glm::vec3 cell = glm::vec3(vol.dims()) / glm::vec3(in.shadowVolume->dims);
        float cellVoxels = std::max({cell.x, cell.y, cell.z});
        program.setUniform("shadowVolumeOffset", std::max(0.0f, cellVoxels - shadowBias.get()));
    }
    if (in.colorBleeding) bindColorBleeding(program, *in.colorBleeding);
}

void Raycaster::bindInputs(const Inputs& in) const {
    in.entry->color().bind(0);
    in.exit->color().bind(1);
    in.volume->texture().bind(2);
    in.tf->texture().bind(3);
    if (in.gradients) in.gradients->texture->bind(4);
    if (in.shadowMap) in.shadowMap->depth->bind(5);
    if (in.deepShadowMap) in.deepShadowMap->points->bind(5);
    if (in.shadowVolume) in.shadowVolume->transmittance->bind(5);
}

void Raycaster::updateOccupancy(const Inputs& in) {
    if (!skipping()) return;
    // Samples that read their value from float16 gradient texels may land that much outside
    // a brick's range (in TF coordinates).
    double margin = 1e-4;
    if (in.gradients && in.gradients->carriesValue && shading.get() != "none")
        margin += double(in.gradients->valueError) * std::abs(volumeTextureToTF(*in.volume).x);
    occupancy_.update(in.volume, *in.tf, skipIsoValue(), margin);
}

namespace {

std::optional<int> loopLimit(const ProcessContext& ctx) {
    return ctx.gl ? ctx.gl->loopIterationLimit() : std::nullopt;
}

}  // namespace

double Raycaster::primaryLoopReserve(const Inputs& in) const {
    // The limiter counts a SIMD group's iterations, and every primary step can add forced
    // iterations of the loops inside it (a loop whose lanes are all off still runs once):
    // four per sample, and 1024 for the searches and the loops outside the sampling loop.
    return 4.0 * diagonalSamples(in, samplingRate.get()) + 1024.0;
}

bool Raycaster::castsShadowRays() const {
    const std::string& mode = shadows.get();
    return shading.get() != "none" && (mode == "opaqueRays" || mode == "alphaRays");
}

void Raycaster::warnLongRays(ProcessContext& ctx, const Inputs& in) const {
    // A ray longer than the limit ends there, whatever the budget of its shadow rays.
    const std::optional<int> limit = loopLimit(ctx);
    if (!limit || primaryLoopReserve(in) <= double(*limit)) return;
    ctx.warnings.push_back("the longest rays take up to " +
                           std::to_string(std::int64_t(diagonalSamples(in, samplingRate.get()))) +
                           " samples, which with the loops inside each step may pass llvmpipe's limit of " +
                           std::to_string(*limit) +
                           " loop iterations per SIMD group of pixels: such rays end there (lower samplingRate)");
}

void Raycaster::reportLoopLimit(ProcessContext& ctx, std::uint64_t pixels) const {
    ctx.stats["loopLimitPixels"] = double(pixels);
    // Without the count, so that the frames of an orbit say it once.
    if (pixels > 0)
        ctx.warnings.push_back(
            "some pixels' shadow rays would have passed llvmpipe's limit of " +
            std::to_string(loopLimit(ctx).value_or(kLlvmpipeLoopLimit)) +
            " loop iterations per SIMD group of pixels; the samples whose rays did not fit kept the "
            "visibility of the last ray cast (statistic loopLimitPixels counts the pixels; lower "
            "shadowSamplingRate or samplingRate, or use a shadow volume)");
}

double Raycaster::diagonalSamples(const Inputs& in, float rate) const {
    // The longest ray crosses the volume's diagonal; the partial step and rounding add two.
    return std::ceil(double(glm::length(glm::vec3(in.volume->dims()))) * double(rate)) + 2.0;
}

void Raycaster::resetLoopLimitCounter() {
    resetCounter64(loopLimitCounter_, 1);  // binding 1 in raycaster.frag
}

std::uint64_t Raycaster::loopLimitPixels() const { return readCounter64(*loopLimitCounter_); }

std::optional<int> Raycaster::shadowLoopBudget(const ProcessContext& ctx, const Inputs& in) const {
    const std::optional<int> limit = loopLimit(ctx);
    if (!castsShadowRays() || !limit) return std::nullopt;
    // The worst case: every sample of the longest ray shaded, each with a shadow ray along
    // the volume's diagonal, of at most twice its samples plus 3 iterations, as
    // lib/shadowrays.glsl counts them; the primary ray's own iterations are reserved.
    const double primary = diagonalSamples(in, samplingRate.get());
    const double shadow = diagonalSamples(in, shadowSamplingRate.get());
    const double reserve = primaryLoopReserve(in);
    if (reserve + primary * 2.0 * (shadow + 3.0) <= double(*limit)) return std::nullopt;
    return int(std::max(0.0, double(*limit) - reserve));
}

void Raycaster::resetSampleCounter() {
    if (countSamples.get()) resetCounter64(sampleCounter_, 0);
}

void Raycaster::readSampleCounter(ProcessContext& ctx) const {
    if (!countSamples.get() || !sampleCounter_) return;
    ctx.stats["samples"] = double(readCounter64(*sampleCounter_));
}

void Raycaster::process(ProcessContext& ctx) {
    Inputs in = gatherInputs();
    // New textures hold anything: nothing of them counts as cleared (written_, below), even
    // where this frame throws before its pass.
    if (!target_) {
        target_ = std::make_shared<RenderTarget>(in.size);
        written_.reset();
    } else if (target_->resize(in.size)) {
        written_.reset();
    }

    updateOccupancy(in);  // before the defines: emptySpaceMode auto looks at it
    auto defines = definesFor(in);
    const std::optional<int> loopBudget = shadowLoopBudget(ctx, in);
    if (loopBudget) defines["LOOP_BUDGET"] = "1";
    auto program = ctx.shaders->program({"fullscreen.vert", "raycaster.frag", "", defines});
    ctx.stats["fixedStep"] = defines.count("FIXED_STEP") ? 1.0 : 0.0;
    setUniforms(*program, in);
    bindInputs(in);
    resetSampleCounter();
    if (loopBudget) {
        program->setUniform("loopBudget", *loopBudget);
        resetLoopLimitCounter();
    }

    // Where the entry points come from the box's projection (EntryExitPoints), the pass covers
    // only the rectangle around it; the pixels beyond hold the background and the far depth.
    // A pixel without a ray still runs the whole shader on llvmpipe, masked, with the rest of
    // its SIMD group (an early return is no branch there): 12-19 ms of a 512^2 frame that
    // looks past the volume. Without a cover (below), only the part of the last pass's
    // pixels that this one leaves out is cleared (a whole clear of the target costs llvmpipe
    // about 1 ms), everything once where the target or the background is new. The box's own
    // faces would leave out more pixels, but llvmpipe rasterizes them at a higher cost than
    // it saves (+25 % on the MRI).
    const glm::ivec4 whole(0, 0, in.size.x, in.size.y);
    const std::optional<glm::ivec4> rect =
        in.entry->boxToClip() ? boxPixelRect(*in.entry->boxToClip(), in.size) : std::nullopt;
    const glm::vec4 bg = background.get();
    const glm::vec4 cleared(glm::vec3(bg) * bg.a, bg.a);  // overBackground(0, bg), to the bit
    // Skipping (skipEmptyPixels), the pass also leaves out the rectangle's pixels whose rays
    // meet no occupied brick (ScreenCover, occupiedCover): on the MRI two fifths of its SIMD
    // groups sample nothing. Their rays would come out as the background and the far depth,
    // to the bit, so the pixels of the last pass that this one leaves out are drawn rather
    // than cleared: llvmpipe's scissored clears are drawn quads, one per piece.
    ScreenCover cover(in.size);
    bool tight = false;
    // The rays run between entry and exit points rounded to their texels: each end, and so
    // every sample between them, lies within sqrt(3) times the rounding of the pixel's exact
    // ray. The boxes grow by 4 times it, so that no ray that passes them so near is left out.
    const std::optional<float> rounding = positionRounding(in.entry->colorFormat());
    if (rect) {
        tight = skipEmptyPixels.get() && skipping() && occupancy_.coverReady() && rounding &&
                cover.addBoxes(*in.entry->boxToClip(), occupancy_.cover(), 4.0f * *rounding);
        if (!tight) cover.addRect(*rect);
        cover.clip(*rect);
    } else {
        cover.addRect(whole);
    }
    ScreenCover drawn = cover;
    if (rect) {
        if (!written_ || cleared != clearedTo_) {
            target_->clear(cleared);
        } else if (tight) {
            drawn.unite(*written_);
        } else {
            for (const glm::ivec4& r : written_->rects()) clearOutside(*target_, cleared, r, *rect);
        }
        clearedTo_ = cleared;
    }
    written_ = cover;
    const std::vector<glm::ivec4> rects = drawn.rects();
    ctx.stats["pixels"] = double(pixelCount(rects));
    drawDepthWritingPass(*target_, *program, *empty_, rects);
    readSampleCounter(ctx);
    warnLongRays(ctx, in);
    if (loopBudget) reportLoopLimit(ctx, loopLimitPixels());
    reportSkipping(ctx, skipsEndsOnly());
    image.setData(target_);
}

void Raycaster::reportSkipping(ProcessContext& ctx, bool endsOnly) const {
    if (!skipping()) return;
    ctx.stats["interiorEmpty"] = occupancy_.interiorEmptyFraction();
    ctx.stats["skipEndsOnly"] = endsOnly ? 1.0 : 0.0;
}

}  // namespace lucent
