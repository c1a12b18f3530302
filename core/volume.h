#pragma once
// Volume data: a regular 3D grid of scalars in its native precision.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lucent {

class Texture3D;

enum class VoxelType { UInt8, UInt16, Int16, Float32 };

/// Name used in files, the CLI and error messages ("uint8", "uint16", "int16", "float32").
const char* voxelTypeName(VoxelType t);
std::size_t voxelTypeSize(VoxelType t);

/// A scalar volume. Voxel (i,j,k) is stored at index i + dims.x*(j + dims.y*k).
/// World space: voxel centres at worldTransform * (i*spacing.x, j*spacing.y, k*spacing.z).
/// Immutable once handed to a port; the GL texture is created on first use and cached.
class Volume {
public:
    Volume(glm::ivec3 dims, VoxelType type, glm::vec3 spacing = glm::vec3(1.0f));
    ~Volume();
    Volume(const Volume&) = delete;
    Volume& operator=(const Volume&) = delete;

    glm::ivec3 dims() const { return dims_; }
    VoxelType type() const { return type_; }
    glm::vec3 spacing() const { return spacing_; }
    void setSpacing(glm::vec3 s) { spacing_ = s; }
    /// Extra placement (rotation/offset) applied after spacing; identity by default.
    const glm::mat4& worldTransform() const { return world_; }
    void setWorldTransform(const glm::mat4& m) { world_ = m; }
    /// Physical size of the box spanned by voxel centres' cells: dims * spacing.
    glm::vec3 extent() const { return glm::vec3(dims_) * spacing_; }
    /// Maps texture coordinates [0,1]^3 to world coordinates.
    glm::mat4 textureToWorld() const;

    std::size_t voxelCount() const;
    std::size_t byteSize() const { return data_.size(); }
    void* data() { return data_.data(); }
    const void* data() const { return data_.data(); }
    template <class T> T* as() { return reinterpret_cast<T*>(data_.data()); }
    template <class T> const T* as() const { return reinterpret_cast<const T*>(data_.data()); }

    /// Value at voxel (i,j,k) as double (no bounds check beyond assert).
    double voxel(int i, int j, int k) const;
    void setVoxel(int i, int j, int k, double v);

    /// Finite min/max over all voxels (NaN/Inf ignored); (0,0) when none is finite. Computed
    /// once on the first call (thread-safe) and cached: write the data before asking.
    glm::dvec2 valueRange() const;
    /// Number of non-finite voxels (NaN or Inf); 0 for integer types.
    std::size_t nonFiniteCount() const;
    /// The range used to map data to [0,1] for transfer function lookups. Defaults to the full
    /// type range for integer types and valueRange() for float32.
    glm::dvec2 dataRange() const;
    void setDataRange(glm::dvec2 r) { dataRange_ = r; hasDataRange_ = true; }
    /// Data value = sampled texel * textureValueScale(): 255 (uint8), 65535 (uint16),
    /// 32767 (int16, R16_SNORM), 1 (float32).
    double textureValueScale() const;
    /// dataRange() in texel units (divided by textureValueScale()), for shader uniforms.
    glm::dvec2 textureDataRange() const;

    /// Human-readable origin ("file.nii.gz", "procedural sphere 64^3").
    const std::string& source() const { return source_; }
    void setSource(std::string s) { source_ = std::move(s); }
    /// The procedural shape this volume was sampled from ("" for data from files), so the
    /// CPU reference can use the analytic gradient (proceduralGradient).
    const std::string& proceduralShape() const { return proceduralShape_; }
    void setProceduralShape(std::string s) { proceduralShape_ = std::move(s); }

    /// The GL texture for this volume (native precision, linear filtering), uploaded on first
    /// call with a current GL context. Float data has NaN/Inf replaced by 0 on upload.
    const Texture3D& texture() const;
    /// True once texture() has uploaded.
    bool hasTexture() const;

private:
    glm::ivec3 dims_;
    VoxelType type_;
    glm::vec3 spacing_;
    glm::mat4 world_{1.0f};
    std::vector<std::uint8_t> data_;
    std::string source_;
    std::string proceduralShape_;
    glm::dvec2 dataRange_{0.0, 1.0};
    bool hasDataRange_ = false;
    mutable std::once_flag rangeOnce_;
    mutable glm::dvec2 range_{0.0, 0.0};
    mutable std::size_t nonFinite_ = 0;
    mutable std::mutex textureMutex_;
    mutable std::unique_ptr<Texture3D> texture_;
    mutable std::uint64_t textureContext_ = 0;  // GLContext::serial() it was made under

    void computeStatistics() const;
};

}  // namespace lucent
