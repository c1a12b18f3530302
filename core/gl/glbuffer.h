#pragma once
// Move-only buffer and vertex array objects (DSA).
#include <GL/glew.h>

#include <cstddef>
#include <cstdint>
#include <memory>

namespace lucent {

class Buffer {
public:
    explicit Buffer(GLenum target);
    ~Buffer();
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
    Buffer(Buffer&& o) noexcept;
    Buffer& operator=(Buffer&& o) noexcept;

    GLuint id() const { return id_; }
    GLenum target() const { return target_; }
    std::size_t size() const { return size_; }

    /// (Re)allocates size bytes, optionally filled from data.
    void setData(std::size_t size, const void* data, GLenum usage = GL_STATIC_DRAW);
    void setSubData(std::size_t offset, std::size_t size, const void* data);
    void bind() const { glBindBuffer(target_, id_); }
    /// For GL_SHADER_STORAGE_BUFFER / GL_UNIFORM_BUFFER targets.
    void bindBase(GLuint index) const { glBindBufferBase(target_, index, id_); }

private:
    void release();

    GLuint id_ = 0;
    GLenum target_;
    std::size_t size_ = 0;
};

/// A 64-bit count that shaders keep in two 32-bit words, low then high
/// (shaders/lib/samplecounter.glsl): makes `buffer` where it is null, zeroes it and binds it
/// to shader storage binding `index`; reads it back after the passes.
void resetCounter64(std::unique_ptr<Buffer>& buffer, GLuint index);
std::uint64_t readCounter64(const Buffer& buffer);

class VertexArray {
public:
    VertexArray();
    ~VertexArray();
    VertexArray(const VertexArray&) = delete;
    VertexArray& operator=(const VertexArray&) = delete;
    VertexArray(VertexArray&& o) noexcept;
    VertexArray& operator=(VertexArray&& o) noexcept;

    GLuint id() const { return id_; }
    void bind() const { glBindVertexArray(id_); }
    static void unbind() { glBindVertexArray(0); }

    /// Feeds attribute `index` from buf: `components` values of `type` (float attribute;
    /// integer types are converted, normalized if asked), starting at offset, stride bytes
    /// apart (0: tightly packed).
    void attribute(GLuint index, const Buffer& buf, int components, GLenum type = GL_FLOAT,
                   GLsizei stride = 0, GLintptr offset = 0, bool normalized = false);
    void setIndexBuffer(const Buffer& buf);

private:
    GLuint id_ = 0;
};

}  // namespace lucent
