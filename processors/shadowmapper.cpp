#include "processors/shadowmapper.h"

#include <map>

#include "core/gl/shadermanager.h"
#include "core/scene.h"
#include "core/shadinguniforms.h"
#include "core/strutil.h"
#include "processors/raycastingproperties.h"

namespace lucent {

ShadowMapper::ShadowMapper()
    : light("light", "Light", "Light source (link with the Raycaster)", Light{}),
      resolution("resolution", "Resolution", "Texels per side", 512, 1, 8192),
      threshold("threshold", "Threshold", "Opacity that blocks the light", 0.5f, 0.0f, 1.0f),
      samplingRate("samplingRate", "Sampling rate", "Samples per voxel length along light rays",
                   2.0f, 0.01f, 64.0f),
      filterSize("filterSize", "Filter size", "Percentage-closer filter width in texels", 3, 1,
                 31),
      emptySpaceSkipping("emptySpaceSkipping", "Empty-space skipping",
                         "Jump over bricks where the transfer function is transparent (the map "
                         "does not change)",
                         true),
      emptySpaceMode("emptySpaceMode", "Empty space skipped",
                     "Where the light's rays jump over empty bricks: only at their ends (ends: "
                     "no test inside the loop), at every sample (bricks), or ends unless much "
                     "of the occupied part is empty (auto). The map does not change",
                     emptySpaceModeOptions(), "auto") {
    addPort(volume);
    addPort(tf);
    addPort(shadowMap);
    addProperty(light);
    addProperty(resolution);
    addProperty(threshold);
    addProperty(samplingRate);
    addProperty(filterSize);
    addProperty(emptySpaceSkipping);
    addProperty(emptySpaceMode);
    resolution.setQualityKnob();
    samplingRate.setQualityKnob();
    filterSize.setQualityKnob();
}

void ShadowMapper::process(ProcessContext& ctx) {
    auto vol = volume.data();
    auto tfData = tf.data();
    const glm::mat4 textureToWorld = volumeTextureToWorld(*vol);
    const LightFrame frame = makeLightFrame(light.get(), glm::dmat4(textureToWorld));
    const int res = resolution.get();
    // A threshold of 0 blocks the light at every sample, transparent ones too: no skipping.
    const bool skip = emptySpaceSkipping.get() && threshold.get() > 0.0f;
    const std::string key = lightToString(light.get()) + "|" + std::to_string(res) + "|" +
                            formatFloat(threshold.get()) + "|" + formatFloat(samplingRate.get()) +
                            (skip ? "|skip|" + emptySpaceMode.get() : "");

    const bool render = !depth_ || volume.hasChanged() || tf.hasChanged() || key != renderedFor_;
    if (render) {
        if (!depth_ || depth_->size() != glm::ivec2(res)) {
            depth_ = std::make_shared<Texture2D>(glm::ivec2(res), GL_R32F);
            depth_->setFilter(GL_NEAREST, GL_NEAREST);
        }
        std::map<std::string, std::string> defines;
        if (skip) {
            defines["SKIP_EMPTY"] = "1";
            occupancy_.update(vol, *tfData);
            if (occupancy_.skipEndsOnly(emptySpaceMode.get())) defines["SKIP_ENDS"] = "1";
        }
        auto program = ctx.shaders->program({"", "", "shadowmapper.comp", defines});
        if (skip) occupancy_.bind(*program);
        setLightRayUniforms(*program, frame, textureToWorld);
        program->setUniform("mapSize", glm::ivec2(res));
        program->setUniform("volumeDims", glm::vec3(vol->dims()));
        program->setUniform("volumeToTF", volumeTextureToTF(*vol));
        program->setUniform("samplingRate", samplingRate.get());
        program->setUniform("threshold", threshold.get());
        program->setUniform("noOccluder", ShadowMap::kNoOccluder);
        vol->texture().bind(2);
        tfData->texture().bind(3);
        glBindImageTexture(0, depth_->id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
        program->dispatch(GLuint(res + 7) / 8, GLuint(res + 7) / 8);
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
        renderedFor_ = key;
    }
    ctx.stats["rendered"] = render ? 1.0 : 0.0;

    auto out = std::make_shared<ShadowMap>();
    out->depth = depth_;
    out->frame = frame;
    out->light = light.get();
    out->size = glm::ivec2(res);
    out->threshold = threshold.get();
    out->filterRadius = filterSize.get() / 2;
    shadowMap.setData(std::move(out));
}

}  // namespace lucent
