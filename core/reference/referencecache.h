#pragma once
// An on-disk cache of reference images, so repeated comparisons (sweeps, golden tests) render
// each reference once.
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/image/image.h"
#include "core/reference/referencerenderer.h"

namespace lucent {

class Volume;

/// Part of every cache key. Bump it whenever the reference computes different pixels for the
/// same inputs (the model, a fallback, the default of a field), which orphans old entries.
inline constexpr std::uint32_t kReferenceModelVersion = 1;

/// cacheDirectory("reference"): $LUCENT_CACHE_DIR/reference, else
/// $XDG_CACHE_HOME/lucent/reference, else $HOME/.cache/lucent/reference; empty when none of
/// them is set.
std::filesystem::path referenceCacheDirectory();

/// The lines of a cache key that name a volume: dims, type, spacing, world transform, data
/// range, procedural shape, size and a hash of the voxels ("name=value\n" each). Every
/// on-disk cache keyed by a volume uses them.
std::string volumeKeyLines(const Volume& volume);
/// Appends "name=value\n": one line of a cache key.
void appendKeyLine(std::string& key, const char* name, const std::string& value);
/// False when LUCENT_NO_REFERENCE_CACHE is set to anything but "" or "0".
bool referenceCacheEnabled();

/// hashBytes over the voxel bytes (every call: a few GB/s, cheaper than trusting a
/// pointer whose volume may have been freed or edited).
std::uint64_t referenceVolumeHash(const Volume& volume);

/// The canonical text of everything the image depends on, one "name=value" per line in
/// exact text forms (formatDouble / formatFloat, cameraToString, lightToString,
/// transferFunctionToString): model version, volume dims, type, spacing, world transform,
/// data range, procedural shape, voxel hash; TF keys; camera, size, rate, background,
/// shading and, when shaded, term switches, ka, kd, ks, shininess, light, gradient
/// source and mode. Threads are not
/// part of it (the image does not depend on them).
std::string referenceCacheKey(const ReferenceScene& scene);

/// The file of a key: <directory>/<hashString(key) in hex>.lref.
std::filesystem::path referenceCacheFile(const std::filesystem::path& directory,
                                         const std::string& key);

/// File format (host byte order): "LUCREF\0\0" (8 bytes), uint32 format version,
/// uint32 model version, uint32 width, height, channels, key length; the key text; then
/// width * height * channels float32, top row first. Returns false (and leaves `image`
/// alone) for a missing, truncated or corrupt file, a different key or size, or a
/// non-finite pixel.
bool readReferenceCacheFile(const std::filesystem::path& file, const std::string& key,
                            glm::ivec2 size, Image& image);
/// Writes atomically (writeFileAtomic); throws Error when the folder is not writable.
void writeReferenceCacheFile(const std::filesystem::path& file, const std::string& key,
                             const Image& image);

struct ReferenceResult {
    Image image;
    bool cacheHit = false;
    /// The cache file read or written; empty when the cache is disabled or has no folder.
    std::filesystem::path cacheFile;
    /// Why the result could not be stored (the image is still valid); empty when it was.
    std::string cacheWarning;
};

/// renderReference through the cache: a valid file for referenceCacheKey(scene) is returned
/// as is (cacheHit); otherwise the image is rendered and stored. Unreadable files are
/// ignored and rewritten; a folder that cannot be written leaves cacheWarning set.
ReferenceResult renderReferenceCached(const ReferenceScene& scene,
                                      const ReferenceProgress& progress = {});

}  // namespace lucent
