#pragma once
// One volume reader on one input: the header (and, after kDataMarker, a data file) written to
// the scratch folder, read with a small memory budget. A VolumeIOError is the expected
// answer to bad input; anything else escaping (another exception, a crash, a sanitizer
// report, a volume that contradicts its own size) is a finding.
#include <cmath>
#include <string>

#include "core/io/volumeio.h"
#include "tests/fuzz/fuzzutil.h"

namespace lucent::fuzz {

inline void checkVolume(const Volume& v) {
    glm::ivec3 d = v.dims();
    if (d.x < 1 || d.y < 1 || d.z < 1) invariantFailed("volume with a non-positive size");
    std::size_t n = std::size_t(d.x) * std::size_t(d.y) * std::size_t(d.z);
    if (v.voxelCount() != n || v.byteSize() != n * voxelTypeSize(v.type()))
        invariantFailed("volume byte size does not match its dims and type");
    if (v.byteSize() > kVolumeBudget * 2) invariantFailed("volume larger than the budget");
    glm::vec3 s = v.spacing();
    if (!(s.x > 0.0f && s.y > 0.0f && s.z > 0.0f) || !std::isfinite(s.x) || !std::isfinite(s.y) ||
        !std::isfinite(s.z))
        invariantFailed("volume with a non-positive or non-finite spacing");
    glm::dvec2 r = v.valueRange();
    if (!(r.x <= r.y)) invariantFailed("value range is not ordered");
    (void)v.nonFiniteCount();
    (void)v.dataRange();
}

/// Writes the header as `headerName` and the data (or nothing) as `dataName`, then reads.
inline void readVolumeInput(const std::uint8_t* bytes, std::size_t size, const std::string& headerName,
                            const std::string& dataName) {
    SplitInput in = splitInput(bytes, size);
    auto path = writeScratch(headerName, in.header);
    if (in.hasData) writeScratch(dataName, in.data);
    else removeScratch(dataName);
    VolumeReadOptions opts;
    opts.maxBytes = kVolumeBudget;
    try {
        auto v = readVolume(path.string(), opts);
        checkVolume(*v);
    } catch (const VolumeIOError&) {
    }
}

}  // namespace lucent::fuzz
