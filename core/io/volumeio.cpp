#include "core/io/volumeio.h"

#include <filesystem>
#include <system_error>

#include "core/io/readerutil.h"

namespace lucent {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::vector<std::string> volumeFileExtensions() {
    return {".dat", ".nrrd", ".nhdr", ".nii", ".nii.gz", ".mhd", ".mha"};
}

std::shared_ptr<Volume> readVolume(const std::string& path, const VolumeReadOptions& opts) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) io::fail(path, "file not found");
    if (std::filesystem::is_directory(path, ec)) io::fail(path, "is a folder, not a volume file");
    // A FIFO or a device would block or never end.
    if (!std::filesystem::is_regular_file(path, ec)) io::fail(path, "is not a regular file");

    std::string lower = io::toLower(path);
    std::shared_ptr<Volume> vol;
    if (endsWith(lower, ".dat")) vol = io::readDat(path, opts);
    else if (endsWith(lower, ".nrrd") || endsWith(lower, ".nhdr")) vol = io::readNrrd(path, opts);
    else if (endsWith(lower, ".nii") || endsWith(lower, ".nii.gz")) vol = io::readNifti(path, opts);
    else if (endsWith(lower, ".mhd") || endsWith(lower, ".mha")) vol = io::readMhd(path, opts);
    else {
        std::string list;
        for (const auto& e : volumeFileExtensions()) list += (list.empty() ? "" : ", ") + e;
        io::fail(path, "unknown volume file extension (supported: " + list + ")");
    }
    vol->setSource(path);
    return vol;
}

}  // namespace lucent
