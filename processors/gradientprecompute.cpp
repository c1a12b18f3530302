#include "processors/gradientprecompute.h"

#include <map>
#include <string>

#include "core/gl/shadermanager.h"
#include "core/scene.h"
#include "core/shadinguniforms.h"

namespace lucent {

namespace {
/// The texture of a `format` value and its image format qualifier in the compute shader.
struct TexelFormat {
    GLenum internal;
    const char* qualifier;
};
const TexelFormat& texelFormat(const std::string& format) {
    static const std::map<std::string, TexelFormat> formats{{"float16", {GL_RGBA16F, "rgba16f"}},
                                                            {"float32", {GL_RGBA32F, "rgba32f"}},
                                                            {"snorm8", {GL_RGBA8_SNORM, "rgba8_snorm"}},
                                                            {"unorm8", {GL_RGBA8, "rgba8"}}};
    return formats.at(format);  // the option property holds one of these
}
}  // namespace

GradientPrecompute::GradientPrecompute()
    : method("method", "Method", "Gradient estimator", gradientFilterOptions(), "sobel",
             InvalidationLevel::InvalidProgram),
      format("format", "Format", "Storage precision",
             {{"float16", "16-bit float (8 bytes per voxel)"},
              {"float32", "32-bit float (16 bytes per voxel)"},
              {"snorm8", "8-bit direction and square-root length (4 bytes per voxel)"},
              {"unorm8", "snorm8's direction in offset binary, with the 8-bit value (4 bytes "
                         "per voxel, one fetch)"}},
             "float16",
             InvalidationLevel::InvalidResult),
      carryValue("carryValue", "Carry value",
                 "Let shaded samples read the volume's value from the gradient texels (one "
                 "fetch instead of two) where they hold it exactly enough",
                 true, InvalidationLevel::InvalidResult) {
    addPort(volume);
    addPort(gradients);
    addProperty(method);
    addProperty(format);
    addProperty(carryValue);
    method.setQualityKnob();
    format.setQualityKnob();
    carryValue.setQualityKnob();
}

void GradientPrecompute::process(ProcessContext& ctx) {
    auto vol = volume.data();
    const std::string& f = format.get();
    const TexelFormat& t = texelFormat(f);
    const bool offsetBinary = f == "unorm8";
    const bool packed = f == "snorm8" || offsetBinary;
    // unorm8's w is an 8-bit volume's value exactly; snorm8's w is the direction's length.
    const bool carries = carryValue.get() &&
                         (offsetBinary ? vol->type() == VoxelType::UInt8
                                       : !packed && (f == "float32" || vol->type() == VoxelType::UInt8));
    const float valueError = carries && f == "float16" ? 1.0f / 2048.0f : 0.0f;

    // carryValue only says whether the raycaster may read w: the texels stay as they are.
    const std::string key = method.get() + "|" + f;
    if (computed_ && !volume.hasChanged() && key == computedFor_) {
        auto same = std::make_shared<GradientVolume>(*computed_);
        same->carriesValue = carries;
        same->valueError = valueError;
        ctx.stats["computed"] = 0.0;
        computed_ = same;
        gradients.setData(std::move(same));
        return;
    }

    std::map<std::string, std::string> defines{
        {"GRADIENT_METHOD", gradientMethodDefine(method.get())}, {"GRADIENT_FORMAT", t.qualifier}};
    if (packed) defines["GRADIENT_PACKED"] = "1";
    if (offsetBinary) defines["GRADIENT_OFFSET_BINARY"] = "1";
    auto program = ctx.shaders->program({"", "", "gradientprecompute.comp", defines});
    auto out = std::make_shared<GradientVolume>();
    out->dims = vol->dims();
    out->method = method.get();
    out->packed = packed;
    out->offsetBinary = offsetBinary;
    out->carriesValue = carries;
    out->valueError = valueError;
    program->setUniform("packedScale", GradientVolume::kPackedScale);
    out->texture = std::make_shared<Texture3D>(vol->dims(), t.internal, GL_RGBA, GL_FLOAT, nullptr);

    glm::vec3 dims(vol->dims());
    program->setUniform("dims", vol->dims());
    program->setUniform("voxelStep", 1.0f / dims);
    program->setUniform("volumeToTF", volumeTextureToTF(*vol));
    vol->texture().bind(2);
    glBindImageTexture(0, out->texture->id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, t.internal);
    program->dispatch((vol->dims().x + 7) / 8, (vol->dims().y + 7) / 8, (vol->dims().z + 3) / 4);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    glBindImageTexture(0, 0, 0, GL_TRUE, 0, GL_WRITE_ONLY, t.internal);
    ctx.stats["computed"] = 1.0;
    computed_ = out;
    computedFor_ = key;
    gradients.setData(std::move(out));
}

}  // namespace lucent
