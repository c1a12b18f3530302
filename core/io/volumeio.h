#pragma once
// Volume readers and procedural generators. Every reader validates its header (dimensions,
// voxel type, byte counts against the file size and the memory budget) before allocating.
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/volume.h"

namespace lucent {

/// Thrown for unreadable or invalid volume files. what() names the file and, where it
/// applies, the header field or line, e.g. "head.nhdr:4: field 'sizes': expected 3 values".
class VolumeIOError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct VolumeReadOptions {
    /// Refuse volumes whose voxel data would exceed this many bytes (checked before allocation).
    /// 0: the host memory budget (hostMemoryBudget(), core/memorybudget.h).
    std::size_t maxBytes = 0;
};

/// Reads by extension: .dat (Voreen, with its .raw), .nrrd, .nhdr, .nii, .nii.gz, .mhd, .mha.
std::shared_ptr<Volume> readVolume(const std::string& path, const VolumeReadOptions& opts = {});
/// The extensions readVolume understands, for help texts and file choosers.
std::vector<std::string> volumeFileExtensions();

/// Procedural volumes, sampled from analytic functions at voxel centres.
/// Shapes: "sphere", "torus", "marschner-lobb", "cube-in-cube", "cornell", "glass-cornell".
std::shared_ptr<Volume> generateVolume(const std::string& shape, glm::ivec3 dims,
                                       VoxelType type = VoxelType::UInt8);
std::vector<std::string> proceduralShapes();

/// The analytic field behind a procedural shape, in [0,1], at normalized position p in [0,1]^3
/// (p = (i + 0.5) / dims for voxel i). Throws std::invalid_argument for unknown shapes.
double proceduralValue(const std::string& shape, const glm::dvec3& p);
/// Its analytic gradient with respect to p (for the CPU reference); zero where undefined.
glm::dvec3 proceduralGradient(const std::string& shape, const glm::dvec3& p);

}  // namespace lucent
