#include "processors/shadowvolume.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/gl/shadermanager.h"
#include "core/scene.h"
#include "core/shadinguniforms.h"
#include "processors/raycastingproperties.h"

namespace lucent {

ShadowVolumeProcessor::ShadowVolumeProcessor()
    : light("light", "Light", "Light source (link with the Raycaster)", Light{}),
      resolution("resolution", "Resolution", "Cells along the longest axis", 128, 1, 1024),
      samplingRate("samplingRate", "Sampling rate", "Samples per voxel length along shadow rays",
                   1.0f, 0.01f, 64.0f),
      format("format", "Format", "Storage precision",
             {{"float16", "16-bit float"}, {"float32", "32-bit float"}}, "float16"),
      emptySpaceSkipping("emptySpaceSkipping", "Empty-space skipping",
                         "Jump over bricks where the transfer function is transparent (the "
                         "cache does not change)",
                         true),
      emptySpaceMode("emptySpaceMode", "Empty space skipped",
                     "Where the cells' rays jump over empty bricks: only at their ends (ends: no "
                     "test inside the loop), at every sample (bricks), or ends unless much of "
                     "the occupied part is empty (auto). The cache does not change",
                     emptySpaceModeOptions(), "auto") {
    addPort(volume);
    addPort(tf);
    addPort(shadowVolume);
    addProperty(light);
    addProperty(resolution);
    addProperty(samplingRate);
    addProperty(format);
    addProperty(emptySpaceSkipping);
    addProperty(emptySpaceMode);
    resolution.setQualityKnob();
    samplingRate.setQualityKnob();
    format.setQualityKnob();
}

glm::ivec3 ShadowVolumeProcessor::gridDims(glm::ivec3 dims, int res) {
    int longest = std::max({dims.x, dims.y, dims.z, 1});
    glm::ivec3 g;
    for (int i = 0; i < 3; ++i)
        g[i] = std::max(1, int(std::lround(double(res) * double(dims[i]) / double(longest))));
    return g;
}

void ShadowVolumeProcessor::process(ProcessContext& ctx) {
    auto vol = volume.data();
    auto tfData = tf.data();
    const bool half = format.get() == "float16";
    const GLenum internal = half ? GL_R16F : GL_R32F;
    const glm::ivec3 grid = gridDims(vol->dims(), resolution.get());
    std::map<std::string, std::string> defines{{"SHADOW_FORMAT", half ? "r16f" : "r32f"}};
    if (emptySpaceSkipping.get()) {
        defines["SKIP_EMPTY"] = "1";
        occupancy_.update(vol, *tfData);
        if (occupancy_.skipEndsOnly(emptySpaceMode.get())) defines["SKIP_ENDS"] = "1";
    }
    // A power-of-two rate: whole steps along the cells' shadow rays (lib/shadowrays.glsl).
    if (auto m = fixedStepExponent(samplingRate.get(), glm::vec3(vol->dims()), float(1 << 15)))
        defines["SHADOW_FIXED_STEP"] = std::to_string(*m);
    auto program = ctx.shaders->program({"", "", "shadowvolume.comp", defines});
    if (emptySpaceSkipping.get()) occupancy_.bind(*program);

    auto out = std::make_shared<ShadowVolume>();
    out->dims = grid;
    out->light = light.get();
    out->transmittance = std::make_shared<Texture3D>(grid, internal, GL_RED, GL_FLOAT, nullptr);

    // The cells' own shadow rays start at their centres: the Raycaster applies its bias when
    // it looks the cache up.
    setShadowRayUniforms(*program, light.get(), volumeTextureToWorld(*vol),
                         {samplingRate.get(), 0.5f, 0.0f});
    program->setUniform("gridDims", grid);
    program->setUniform("volumeDims", glm::vec3(vol->dims()));
    program->setUniform("volumeToTF", volumeTextureToTF(*vol));
    vol->texture().bind(2);
    tfData->texture().bind(3);
    glBindImageTexture(0, out->transmittance->id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, internal);
    program->dispatch(GLuint(grid.x + 3) / 4, GLuint(grid.y + 3) / 4, GLuint(grid.z + 3) / 4);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    glBindImageTexture(0, 0, 0, GL_TRUE, 0, GL_WRITE_ONLY, internal);
    shadowVolume.setData(std::move(out));
}

}  // namespace lucent
