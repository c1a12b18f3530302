#include "processors/volumesource.h"

#include <filesystem>

#include "core/error.h"
#include "core/io/volumeio.h"

namespace lucent {

namespace {
std::vector<OptionProperty::Option> generatorOptions() {
    std::vector<OptionProperty::Option> opts{{"file", "From file"}};
    for (auto& s : proceduralShapes()) opts.push_back({s, s});
    return opts;
}
VoxelType parseType(const std::string& s) {
    if (s == "uint16") return VoxelType::UInt16;
    if (s == "int16") return VoxelType::Int16;
    if (s == "float32") return VoxelType::Float32;
    return VoxelType::UInt8;
}
}  // namespace

VolumeSource::VolumeSource()
    : file("file", "File", "Volume file (.dat, .nrrd, .nhdr, .nii, .nii.gz, .mhd, .mha)", "",
           FileProperty::Mode::Open, "Volumes (*.dat *.nrrd *.nhdr *.nii *.nii.gz *.mhd *.mha)"),
      generator("generator", "Generator", "'file' reads `file`; otherwise a procedural shape",
                generatorOptions(), "file"),
      size("size", "Size", "Edge length of procedural volumes in voxels", 64, 1, 1024),
      voxelType("voxelType", "Voxel type", "Storage type of procedural volumes",
                {{"uint8", "uint8"}, {"uint16", "uint16"}, {"int16", "int16"},
                 {"float32", "float32"}},
                "uint8") {
    addPort(volume);
    addProperty(file);
    addProperty(generator);
    addProperty(size);
    addProperty(voxelType);
}

std::vector<std::string> VolumeSource::inputFileProblems() const {
    if (generator.get() != "file") return {};
    if (file.get().empty()) return {"property 'file' is empty and generator is 'file'"};
    std::string m = inputFileProblem(file);
    if (m.empty()) return {};
    return {m};
}

void VolumeSource::process(ProcessContext& ctx) {
    std::string key;
    if (generator.get() == "file") {
        auto path = file.resolved();
        if (path.empty()) throw Error("property 'file' is empty and generator is 'file'");
        std::error_code ec;
        auto stamp = std::filesystem::last_write_time(path, ec);
        key = "file:" + path.string() + ":" +
              std::to_string(ec ? 0 : stamp.time_since_epoch().count());
    } else {
        key = generator.get() + ":" + std::to_string(size.get()) + ":" + voxelType.get();
    }
    if (key == loadedKey_ && volume.hasData()) {
        ctx.outputsChanged = false;
        return;
    }
    std::shared_ptr<Volume> v;
    if (generator.get() == "file") v = readVolume(file.resolved().string());
    else v = generateVolume(generator.get(), glm::ivec3(size.get()), parseType(voxelType.get()));
    volume.setData(std::move(v));
    loadedKey_ = key;
}

}  // namespace lucent
