#include "core/gl/glbuffer.h"

#include <utility>

#include "core/gl/glcontext.h"
#include "core/gl/gpumemory.h"
#include "core/memorybudget.h"

namespace lucent {

namespace {
GLsizei typeSize(GLenum type) {
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_HALF_FLOAT: return 2;
    case GL_DOUBLE: return 8;
    default: return 4;
    }
}
}  // namespace

Buffer::Buffer(GLenum target) : target_(target) {
    glCreateBuffers(1, &id_);
    if (!id_) throw GLError("glCreateBuffers failed (is a GL context current?)");
}

Buffer::~Buffer() { release(); }

Buffer::Buffer(Buffer&& o) noexcept
    : id_(std::exchange(o.id_, 0)), target_(o.target_), size_(std::exchange(o.size_, 0)) {}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
    if (this != &o) {
        release();
        id_ = std::exchange(o.id_, 0);
        target_ = o.target_;
        size_ = std::exchange(o.size_, 0);
    }
    return *this;
}

void Buffer::release() {
    if (id_) glDeleteBuffers(1, &id_);
    detail::addGpuBytes(-static_cast<std::int64_t>(size_));
    id_ = 0;
    size_ = 0;
}

void Buffer::setData(std::size_t size, const void* data, GLenum usage) {
    if (size > size_) checkGpuAllocation(size - size_, "a buffer of " + std::to_string(size) + " bytes");
    glNamedBufferData(id_, static_cast<GLsizeiptr>(size), data, usage);
    detail::addGpuBytes(static_cast<std::int64_t>(size) - static_cast<std::int64_t>(size_));
    size_ = size;
}

void Buffer::setSubData(std::size_t offset, std::size_t size, const void* data) {
    glNamedBufferSubData(id_, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(size), data);
}

VertexArray::VertexArray() {
    glCreateVertexArrays(1, &id_);
    if (!id_) throw GLError("glCreateVertexArrays failed (is a GL context current?)");
}

VertexArray::~VertexArray() {
    if (id_) glDeleteVertexArrays(1, &id_);
}

VertexArray::VertexArray(VertexArray&& o) noexcept : id_(std::exchange(o.id_, 0)) {}

VertexArray& VertexArray::operator=(VertexArray&& o) noexcept {
    if (this != &o) {
        if (id_) glDeleteVertexArrays(1, &id_);
        id_ = std::exchange(o.id_, 0);
    }
    return *this;
}

void VertexArray::attribute(GLuint index, const Buffer& buf, int components, GLenum type,
                            GLsizei stride, GLintptr offset, bool normalized) {
    if (stride == 0) stride = components * typeSize(type);
    // One binding point per attribute keeps the helper simple; offset goes in the binding.
    glVertexArrayVertexBuffer(id_, index, buf.id(), offset, stride);
    glVertexArrayAttribFormat(id_, index, components, type, normalized ? GL_TRUE : GL_FALSE, 0);
    glVertexArrayAttribBinding(id_, index, index);
    glEnableVertexArrayAttrib(id_, index);
}

void VertexArray::setIndexBuffer(const Buffer& buf) { glVertexArrayElementBuffer(id_, buf.id()); }

void resetCounter64(std::unique_ptr<Buffer>& buffer, GLuint index) {
    if (!buffer) buffer = std::make_unique<Buffer>(GL_SHADER_STORAGE_BUFFER);
    const std::uint32_t zero[2] = {0, 0};
    buffer->setData(sizeof zero, zero, GL_DYNAMIC_READ);
    buffer->bindBase(index);
}

std::uint64_t readCounter64(const Buffer& buffer) {
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::uint32_t words[2] = {0, 0};
    glGetNamedBufferSubData(buffer.id(), 0, sizeof words, words);
    return (std::uint64_t(words[1]) << 32) | words[0];
}

}  // namespace lucent
