#include "core/volume.h"

#include "core/gl/glcontext.h"

#include <GL/glew.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

#include "core/gl/gltexture.h"
#include "core/memorybudget.h"

namespace lucent {

const char* voxelTypeName(VoxelType t) {
    switch (t) {
        case VoxelType::UInt8: return "uint8";
        case VoxelType::UInt16: return "uint16";
        case VoxelType::Int16: return "int16";
        case VoxelType::Float32: return "float32";
    }
    return "?";
}

std::size_t voxelTypeSize(VoxelType t) {
    switch (t) {
        case VoxelType::UInt8: return 1;
        case VoxelType::UInt16:
        case VoxelType::Int16: return 2;
        case VoxelType::Float32: return 4;
    }
    return 1;
}

namespace {

std::size_t checkedVoxelCount(glm::ivec3 d) {
    if (d.x < 1 || d.y < 1 || d.z < 1)
        throw std::invalid_argument("Volume: dimensions must be positive, got " + std::to_string(d.x) + "x" +
                                    std::to_string(d.y) + "x" + std::to_string(d.z));
    // Each factor is below 2^31, so two products fit 64 bits; the third is checked.
    std::size_t xy = std::size_t(d.x) * std::size_t(d.y);
    if (std::size_t(d.z) > std::numeric_limits<std::size_t>::max() / 4 / xy)
        throw std::invalid_argument("Volume: dimensions overflow the address space");
    return xy * std::size_t(d.z);
}

template <class T>
void scanRange(const T* v, std::size_t n, glm::dvec2& range, std::size_t& nonFinite) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    std::size_t bad = 0;
    for (std::size_t i = 0; i < n; ++i) {
        double x = static_cast<double>(v[i]);
        if constexpr (std::is_floating_point_v<T>) {
            if (!std::isfinite(x)) {
                ++bad;
                continue;
            }
        }
        lo = std::min(lo, x);
        hi = std::max(hi, x);
    }
    // No finite voxel at all: report an empty range at 0 rather than (inf, -inf).
    range = lo <= hi ? glm::dvec2(lo, hi) : glm::dvec2(0.0);
    nonFinite = bad;
}

template <class T>
T clampRound(double v) {
    double lo = static_cast<double>(std::numeric_limits<T>::lowest());
    double hi = static_cast<double>(std::numeric_limits<T>::max());
    if (std::isnan(v)) return T(0);
    return static_cast<T>(std::clamp(std::round(v), lo, hi));
}

}  // namespace

Volume::Volume(glm::ivec3 dims, VoxelType type, glm::vec3 spacing)
    : dims_(dims), type_(type), spacing_(spacing) {
    std::size_t bytes = checkedVoxelCount(dims) * voxelTypeSize(type);
    // The memory budget is checked before the allocation (core/memorybudget.h).
    reserveHostBytes(bytes, "a " + std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" +
                                std::to_string(dims.z) + " " + voxelTypeName(type) + " volume");
    try {
        data_.resize(bytes);
    } catch (...) {
        releaseHostBytes(bytes);
        throw;
    }
}

Volume::~Volume() {
    releaseHostBytes(data_.size());
    // A texture made under another (possibly destroyed) context must not be deleted here.
    if (texture_ && textureContext_ != GLContext::currentSerial()) texture_->abandon();
}

glm::mat4 Volume::textureToWorld() const {
    // Texture coordinate t = (i + 0.5) / dims at voxel i, whose centre is at i * spacing:
    // position = t * extent - 0.5 * spacing, then the world placement.
    glm::mat4 m = glm::translate(glm::mat4(1.0f), -0.5f * spacing_);
    m = glm::scale(m, extent());
    return world_ * m;
}

std::size_t Volume::voxelCount() const {
    return std::size_t(dims_.x) * std::size_t(dims_.y) * std::size_t(dims_.z);
}

double Volume::voxel(int i, int j, int k) const {
    assert(i >= 0 && j >= 0 && k >= 0 && i < dims_.x && j < dims_.y && k < dims_.z);
    std::size_t idx = std::size_t(i) + std::size_t(dims_.x) * (std::size_t(j) + std::size_t(dims_.y) * std::size_t(k));
    switch (type_) {
        case VoxelType::UInt8: return as<std::uint8_t>()[idx];
        case VoxelType::UInt16: return as<std::uint16_t>()[idx];
        case VoxelType::Int16: return as<std::int16_t>()[idx];
        case VoxelType::Float32: return as<float>()[idx];
    }
    return 0.0;
}

void Volume::setVoxel(int i, int j, int k, double v) {
    assert(i >= 0 && j >= 0 && k >= 0 && i < dims_.x && j < dims_.y && k < dims_.z);
    std::size_t idx = std::size_t(i) + std::size_t(dims_.x) * (std::size_t(j) + std::size_t(dims_.y) * std::size_t(k));
    // Integer types round to nearest and saturate; NaN stores 0.
    switch (type_) {
        case VoxelType::UInt8: as<std::uint8_t>()[idx] = clampRound<std::uint8_t>(v); break;
        case VoxelType::UInt16: as<std::uint16_t>()[idx] = clampRound<std::uint16_t>(v); break;
        case VoxelType::Int16: as<std::int16_t>()[idx] = clampRound<std::int16_t>(v); break;
        case VoxelType::Float32: as<float>()[idx] = static_cast<float>(v); break;
    }
}

void Volume::computeStatistics() const {
    std::call_once(rangeOnce_, [this] {
        std::size_t n = voxelCount();
        switch (type_) {
            case VoxelType::UInt8: scanRange(as<std::uint8_t>(), n, range_, nonFinite_); break;
            case VoxelType::UInt16: scanRange(as<std::uint16_t>(), n, range_, nonFinite_); break;
            case VoxelType::Int16: scanRange(as<std::int16_t>(), n, range_, nonFinite_); break;
            case VoxelType::Float32: scanRange(as<float>(), n, range_, nonFinite_); break;
        }
    });
}

glm::dvec2 Volume::valueRange() const {
    computeStatistics();
    return range_;
}

std::size_t Volume::nonFiniteCount() const {
    computeStatistics();
    return nonFinite_;
}

// Texture normalization (what the shader samples) and how to get data values back:
//   uint8  GL_R8        texel = d / 255                     d = texel * 255
//   uint16 GL_R16       texel = d / 65535                   d = texel * 65535
//   int16  GL_R16_SNORM texel = max(d / 32767, -1)          d = texel * 32767
//          (GL 4.5 spec 2.3.5.1: -32768 and -32767 both become -1)
//   float  GL_R32F      texel = d (non-finite stored as 0)  d = texel
// textureValueScale() is that factor; textureDataRange() = dataRange() / factor is the
// transfer function domain in texel units.
glm::dvec2 Volume::dataRange() const {
    if (hasDataRange_) return dataRange_;
    switch (type_) {
        case VoxelType::UInt8: return {0.0, 255.0};
        case VoxelType::UInt16: return {0.0, 65535.0};
        case VoxelType::Int16: return {-32768.0, 32767.0};
        case VoxelType::Float32: return valueRange();
    }
    return {0.0, 1.0};
}

double Volume::textureValueScale() const {
    switch (type_) {
        case VoxelType::UInt8: return 255.0;
        case VoxelType::UInt16: return 65535.0;
        case VoxelType::Int16: return 32767.0;
        case VoxelType::Float32: return 1.0;
    }
    return 1.0;
}

glm::dvec2 Volume::textureDataRange() const { return dataRange() / textureValueScale(); }

const Texture3D& Volume::texture() const {
    std::lock_guard<std::mutex> lock(textureMutex_);
    if (texture_ && textureContext_ == GLContext::currentSerial()) return *texture_;
    if (texture_) {
        // Made under another context: its name means nothing (or something else) here.
        texture_->abandon();
        texture_.reset();
    }
    GLenum internalFormat = GL_R8, type = GL_UNSIGNED_BYTE;
    switch (type_) {
        case VoxelType::UInt8: internalFormat = GL_R8; type = GL_UNSIGNED_BYTE; break;
        case VoxelType::UInt16: internalFormat = GL_R16; type = GL_UNSIGNED_SHORT; break;
        case VoxelType::Int16: internalFormat = GL_R16_SNORM; type = GL_SHORT; break;
        case VoxelType::Float32: internalFormat = GL_R32F; type = GL_FLOAT; break;
    }
    const void* pixels = data_.data();
    std::vector<float> clean;
    if (type_ == VoxelType::Float32 && nonFiniteCount() > 0) {
        // Linear filtering would spread NaN/Inf to neighbours; upload a sanitized copy.
        const float* src = as<float>();
        clean.assign(src, src + voxelCount());
        for (float& v : clean)
            if (!std::isfinite(v)) v = 0.0f;
        pixels = clean.data();
    }
    // Texture3D sets GL_UNPACK_ALIGNMENT 1 itself, so odd row lengths upload correctly.
    texture_ = std::make_unique<Texture3D>(dims_, internalFormat, GL_RED, type, pixels);
    textureContext_ = GLContext::currentSerial();
    return *texture_;
}

bool Volume::hasTexture() const {
    std::lock_guard<std::mutex> lock(textureMutex_);
    return texture_ != nullptr;
}

}  // namespace lucent
