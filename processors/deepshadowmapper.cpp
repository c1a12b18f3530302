#include "processors/deepshadowmapper.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>

#include "core/error.h"
#include "core/gl/shadermanager.h"
#include "core/lightframe.h"
#include "core/strutil.h"
#include "core/scene.h"
#include "core/shadinguniforms.h"

namespace lucent {

static_assert(DeepShadowMap::kUnused == kDeepShadowUnused);

std::optional<int> DeepShadowMapper::wholeStepExponent(const glm::vec3& dims) const {
    return fixedStepExponent(samplingRate.get(), dims, float(kDeepShadowMaxSteps));
}

DeepShadowMapper::DeepShadowMapper()
    : light("light", "Light", "Light source (link with the Raycaster)", Light{}),
      resolution("resolution", "Resolution", "Texels per side of the map", 256, 1, 4096),
      layers("layers", "Layers", "Control points per texel", 16, 1, 64),
      errorBound("errorBound", "Error bound",
                 "Largest transmittance error of the compression (layers permitting)", 0.01f,
                 0.0f, 1.0f),
      samplingRate("samplingRate", "Sampling rate",
                   "Samples per voxel length along the light's rays", 1.0f, 0.01f, 64.0f),
      filter("filter", "Lookup filter", "The Raycaster's lookup: bilinear or nearest texel",
             {{"bilinear", "Bilinear (four texels)"}, {"nearest", "Nearest texel"}},
             "bilinear"),
      emptySpaceSkipping("emptySpaceSkipping", "Empty-space skipping",
                         "Jump over the bricks before the first occupied one, where the "
                         "transfer function is transparent (the map does not change)",
                         true) {
    addPort(volume);
    addPort(tf);
    addPort(deepShadowMap);
    addProperty(light);
    addProperty(resolution);
    addProperty(layers);
    addProperty(errorBound);
    addProperty(samplingRate);
    addProperty(filter);
    addProperty(emptySpaceSkipping);
    // How finely the map approximates the exact alpha shadows, not what they are.
    for (Property* p :
         std::initializer_list<Property*>{&resolution, &layers, &errorBound, &samplingRate, &filter})
        p->setQualityKnob();
}

void DeepShadowMapper::process(ProcessContext& ctx) {
    auto vol = volume.data();
    auto tfData = tf.data();
    const int res = resolution.get();
    const int nLayers = layers.get();
    const glm::mat4 textureToWorld = volumeTextureToWorld(*vol);
    const glm::vec3 dims(vol->dims());
    const bool bilinear = filter.get() == "bilinear";

    // Only the lookup filter changed: the computed map stays valid.
    const std::string key = lightToString(light.get()) + "|" + std::to_string(res) + "|" +
                            std::to_string(nLayers) + "|" + formatFloat(errorBound.get()) + "|" +
                            formatFloat(samplingRate.get()) +
                            (emptySpaceSkipping.get() && !captureSamples ? "|skip" : "");
    if (computed_ && !captureSamples && !volume.hasChanged() && !tf.hasChanged() &&
        key == computedFor_) {
        auto same = std::make_shared<DeepShadowMap>(*computed_);
        same->bilinear = bilinear;
        for (auto& [k, v] : computedStats_) ctx.stats[k] = v;
        ctx.stats["computed"] = 0.0;
        computed_ = same;
        deepShadowMap.setData(std::move(same));
        return;
    }

    auto out = std::make_shared<DeepShadowMap>();
    out->bilinear = bilinear;
    out->frame = makeLightFrame(light.get(), glm::dmat4(textureToWorld));
    out->light = light.get();
    out->size = glm::ivec2(res);
    out->layers = nLayers;
    out->errorBound = errorBound.get();
    out->points = std::make_shared<Texture3D>(glm::ivec3(nLayers, res, res), GL_RG32F, GL_RG,
                                              GL_FLOAT, nullptr);
    out->points->setFilter(GL_NEAREST, GL_NEAREST);

    const bool capture = captureSamples;
    std::map<std::string, std::string> defines{{"DSM_CAPTURE", capture ? "1" : "0"}};
    // The capture keeps every sample for the tests: no skipping then.
    const bool skip = emptySpaceSkipping.get() && !capture;
    if (skip) {
        defines["SKIP_EMPTY"] = "1";
        occupancy_.update(vol, *tfData);
    }
    const std::optional<int> wholeSteps = wholeStepExponent(dims);
    if (wholeSteps) defines["DSM_FIXED_STEP"] = std::to_string(*wholeSteps);
    ctx.stats["fixedStep"] = wholeSteps ? 1.0 : 0.0;
    auto program = ctx.shaders->program({"", "", "deepshadowmapper.comp", defines});
    if (skip) occupancy_.bind(*program);
    setLightRayUniforms(*program, out->frame, textureToWorld);
    program->setUniform("volumeToTF", volumeTextureToTF(*vol));
    program->setUniform("volumeDims", dims);
    program->setUniform("mapSize", glm::ivec2(res));
    program->setUniform("layers", nLayers);
    program->setUniform("errorBound", errorBound.get());
    program->setUniform("samplingRate", samplingRate.get());

    if (!counters_) counters_ = std::make_unique<Buffer>(GL_SHADER_STORAGE_BUFFER);
    const std::uint32_t zero[3] = {0, 0, 0};
    counters_->setData(sizeof zero, zero, GL_DYNAMIC_READ);
    counters_->bindBase(0);
    resetCounter64(sampleCounter_, 3);  // SAMPLE_COUNTER_BINDING in deepshadowmapper.comp

    // A ray crosses at most the box diagonal, length(dims) voxel lengths: n + 1 samples with
    // even steps, at most floor(L rate) + 2 with whole ones (the partial step's).
    const std::size_t texels = std::size_t(res) * std::size_t(res);
    int stride = 0;
    std::unique_ptr<Buffer> samples, counts;
    if (capture) {
        stride = int(std::min(std::ceil(double(glm::length(dims)) * samplingRate.get()),
                              double(kDeepShadowMaxSteps))) + 2;
        samples = std::make_unique<Buffer>(GL_SHADER_STORAGE_BUFFER);
        samples->setData(texels * std::size_t(stride) * 2 * sizeof(float), nullptr,
                         GL_DYNAMIC_READ);
        counts = std::make_unique<Buffer>(GL_SHADER_STORAGE_BUFFER);
        counts->setData(texels * sizeof(std::uint32_t), nullptr, GL_DYNAMIC_READ);
        samples->bindBase(1);
        counts->bindBase(2);
        program->setUniform("captureStride", stride);
    }

    vol->texture().bind(0);
    tfData->texture().bind(1);
    glBindImageTexture(0, out->points->id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RG32F);
    program->dispatch(GLuint((res + 7) / 8), GLuint((res + 7) / 8));
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                    GL_BUFFER_UPDATE_BARRIER_BIT);
    glBindImageTexture(0, 0, 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RG32F);

    std::uint32_t words[3] = {0, 0, 0};
    glGetNamedBufferSubData(counters_->id(), 0, sizeof words, words);
    out->overflowTexels = std::int64_t(words[0]);
    ctx.stats["overflowTexels"] = double(words[0]);
    ctx.stats["maxPointsUsed"] = double(words[1]);
    ctx.stats["texelsInVolume"] = double(words[2]);
    ctx.stats["samples"] = double(readCounter64(*sampleCounter_));
    computedStats_ = ctx.stats;
    ctx.stats["computed"] = 1.0;
    computedFor_ = key;

    capturedSamples.clear();
    capturedOverflowed.clear();
    if (capture) {
        std::vector<float> raw(texels * std::size_t(stride) * 2);
        std::vector<std::uint32_t> n(texels);
        glGetNamedBufferSubData(samples->id(), 0, GLsizeiptr(raw.size() * sizeof(float)),
                                raw.data());
        glGetNamedBufferSubData(counts->id(), 0, GLsizeiptr(n.size() * sizeof(std::uint32_t)),
                                n.data());
        capturedSamples.resize(texels);
        capturedOverflowed.resize(texels);
        for (std::size_t t = 0; t < texels; ++t) {
            capturedOverflowed[t] = (n[t] & 0x80000000u) != 0;
            n[t] &= 0x7fffffffu;
            if (n[t] > std::uint32_t(stride))
                throw Error("deep shadow capture: texel " + std::to_string(t) + " took " +
                            std::to_string(n[t]) + " samples, more than the " +
                            std::to_string(stride) + " reserved");
            for (std::uint32_t i = 0; i < n[t]; ++i) {
                const float* p = &raw[(t * std::size_t(stride) + i) * 2];
                capturedSamples[t].push_back({double(p[0]), double(p[1])});
            }
        }
    }
    computed_ = out;
    deepShadowMap.setData(std::move(out));
}

}  // namespace lucent
