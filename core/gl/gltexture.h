#pragma once
// Move-only owners of immutable-storage GL textures (DSA). Destroying one deletes the
// texture; the owning context must be current.
#include <GL/glew.h>

#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/gl/gpumemory.h"

namespace lucent {

/// Estimated bytes per texel of a sized internal format (0 when unknown).
std::size_t bytesPerTexel(GLenum internalFormat);
/// Name of a sized internal format for messages ("GL_RGBA32F"); "0x...." when unknown.
const char* internalFormatName(GLenum internalFormat);

/// Shared plumbing of the texture classes: ownership, binding, sampling state.
class Texture {
public:
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;

    GLuint id() const { return id_; }
    GLenum target() const { return target_; }
    GLenum internalFormat() const { return internalFormat_; }
    std::size_t byteSize() const { return bytes_; }

    void bind(GLuint unit) const { glBindTextureUnit(unit, id_); }
    void setFilter(GLenum min, GLenum mag);
    void setWrap(GLenum wrap);
    /// Forgets the GL name without deleting it: for textures whose context is gone, where a
    /// delete could hit an unrelated texture of a new context that reuses the name.
    void abandon();

protected:
    /// Checks the GPU memory budget (core/memorybudget.h) before creating the texture;
    /// `shape` names it in the error ("2D 512x512").
    Texture(GLenum target, GLenum internalFormat, std::size_t texels, const std::string& shape);
    Texture(Texture&& o) noexcept;
    Texture& operator=(Texture&& o) noexcept;
    ~Texture();

    /// format/type for reading back `components` floats (1: red or depth).
    GLenum readFormat(int components) const;

    GLuint id_ = 0;
    GLenum target_ = 0;
    GLenum internalFormat_ = 0;
    std::size_t bytes_ = 0;

private:
    void release();
};

class Texture1D : public Texture {
public:
    /// Linear filtering, clamp to edge (lookup tables).
    Texture1D(int width, GLenum internalFormat);
    Texture1D(Texture1D&&) noexcept = default;
    Texture1D& operator=(Texture1D&&) noexcept = default;

    int width() const { return width_; }
    void upload(GLenum format, GLenum type, const void* data);
    std::vector<float> readFloats(int components) const;

private:
    int width_;
};

class Texture2D : public Texture {
public:
    /// Linear filtering, clamp to edge.
    Texture2D(glm::ivec2 size, GLenum internalFormat);
    Texture2D(Texture2D&&) noexcept = default;
    Texture2D& operator=(Texture2D&&) noexcept = default;

    glm::ivec2 size() const { return size_; }
    void upload(GLenum format, GLenum type, const void* data);
    /// Row-major from the bottom row (GL order), `components` floats per texel.
    std::vector<float> readFloats(int components) const;

private:
    glm::ivec2 size_;
};

class Texture3D : public Texture {
public:
    /// Linear filtering, clamp to edge; data may be null (storage only).
    Texture3D(glm::ivec3 dims, GLenum internalFormat, GLenum format, GLenum type,
              const void* data);
    Texture3D(Texture3D&&) noexcept = default;
    Texture3D& operator=(Texture3D&&) noexcept = default;

    glm::ivec3 dims() const { return dims_; }
    void upload(GLenum format, GLenum type, const void* data);
    std::vector<float> readFloats(int components) const;

private:
    glm::ivec3 dims_;
};

}  // namespace lucent
