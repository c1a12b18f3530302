#include "core/gl/gltexture.h"

#include <atomic>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/gl/glcontext.h"
#include "core/memorybudget.h"

namespace lucent {

namespace {
std::atomic<std::int64_t> g_gpuBytes{0};

void checkSize(long long v, const char* what) {
    if (v <= 0) throw GLError(std::string("texture ") + what + " must be positive, got " +
                              std::to_string(v));
}

// Uploads are tightly packed: volumes with odd widths would break the default alignment 4.
struct UnpackAlignment1 {
    GLint old = 4;
    UnpackAlignment1() {
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &old);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    }
    ~UnpackAlignment1() { glPixelStorei(GL_UNPACK_ALIGNMENT, old); }
};

struct PackAlignment1 {
    GLint old = 4;
    PackAlignment1() {
        glGetIntegerv(GL_PACK_ALIGNMENT, &old);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
    }
    ~PackAlignment1() { glPixelStorei(GL_PACK_ALIGNMENT, old); }
};
}  // namespace

std::int64_t gpuBytesAllocated() { return g_gpuBytes.load(std::memory_order_relaxed); }

void detail::addGpuBytes(std::int64_t delta) {
    g_gpuBytes.fetch_add(delta, std::memory_order_relaxed);
}

std::size_t bytesPerTexel(GLenum f) {
    switch (f) {
    case GL_R8: case GL_R8_SNORM: case GL_R8UI: case GL_R8I: return 1;
    case GL_R16: case GL_R16_SNORM: case GL_R16F: case GL_R16UI: case GL_R16I:
    case GL_RG8: case GL_RG8UI: case GL_DEPTH_COMPONENT16: return 2;
    case GL_RGB8: return 3;
    case GL_R32F: case GL_R32UI: case GL_R32I: case GL_RG16F: case GL_RG16: case GL_RGBA8:
    case GL_RGBA8_SNORM: case GL_SRGB8_ALPHA8: case GL_RGBA8UI: case GL_RGB10_A2:
    case GL_DEPTH_COMPONENT24: case GL_DEPTH_COMPONENT32F: case GL_DEPTH24_STENCIL8:
    case GL_R11F_G11F_B10F: return 4;
    case GL_RGB16F: case GL_RGB16: return 6;
    case GL_RG32F: case GL_RGBA16F: case GL_RGBA16: case GL_RGBA16UI: case GL_DEPTH32F_STENCIL8:
        return 8;
    case GL_RGB32F: return 12;
    case GL_RGBA32F: case GL_RGBA32UI: case GL_RGBA32I: return 16;
    default: return 0;
    }
}

const char* internalFormatName(GLenum f) {
    switch (f) {
    case GL_R8: return "GL_R8";
    case GL_R16: return "GL_R16";
    case GL_R16F: return "GL_R16F";
    case GL_R32F: return "GL_R32F";
    case GL_RG8: return "GL_RG8";
    case GL_RG16F: return "GL_RG16F";
    case GL_RG32F: return "GL_RG32F";
    case GL_RGB8: return "GL_RGB8";
    case GL_RGBA8: return "GL_RGBA8";
    case GL_RGBA16: return "GL_RGBA16";
    case GL_RGBA16F: return "GL_RGBA16F";
    case GL_RGBA32F: return "GL_RGBA32F";
    case GL_DEPTH_COMPONENT16: return "GL_DEPTH_COMPONENT16";
    case GL_DEPTH_COMPONENT24: return "GL_DEPTH_COMPONENT24";
    case GL_DEPTH_COMPONENT32F: return "GL_DEPTH_COMPONENT32F";
    case GL_DEPTH24_STENCIL8: return "GL_DEPTH24_STENCIL8";
    default: {
        thread_local char buf[16];
        std::snprintf(buf, sizeof buf, "0x%04X", f);
        return buf;
    }
    }
}

Texture::Texture(GLenum target, GLenum internalFormat, std::size_t texels, const std::string& shape)
    : target_(target), internalFormat_(internalFormat),
      bytes_(texels * bytesPerTexel(internalFormat)) {
    checkGpuAllocation(bytes_, std::string("a ") + shape + " " + internalFormatName(internalFormat) +
                                   " texture");
    glCreateTextures(target, 1, &id_);
    if (!id_) throw GLError("glCreateTextures failed (is a GL context current?)");
    detail::addGpuBytes(static_cast<std::int64_t>(bytes_));
}

Texture::Texture(Texture&& o) noexcept
    : id_(std::exchange(o.id_, 0)), target_(o.target_), internalFormat_(o.internalFormat_),
      bytes_(std::exchange(o.bytes_, 0)) {}

Texture& Texture::operator=(Texture&& o) noexcept {
    if (this != &o) {
        release();
        id_ = std::exchange(o.id_, 0);
        target_ = o.target_;
        internalFormat_ = o.internalFormat_;
        bytes_ = std::exchange(o.bytes_, 0);
    }
    return *this;
}

Texture::~Texture() { release(); }

void Texture::abandon() {
    if (id_) detail::addGpuBytes(-static_cast<std::int64_t>(bytes_));
    id_ = 0;
    bytes_ = 0;
}

void Texture::release() {
    if (id_) glDeleteTextures(1, &id_);
    detail::addGpuBytes(-static_cast<std::int64_t>(bytes_));
    id_ = 0;
    bytes_ = 0;
}

void Texture::setFilter(GLenum min, GLenum mag) {
    glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(min));
    glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(mag));
}

void Texture::setWrap(GLenum wrap) {
    glTextureParameteri(id_, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap));
    glTextureParameteri(id_, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap));
    glTextureParameteri(id_, GL_TEXTURE_WRAP_R, static_cast<GLint>(wrap));
}

GLenum Texture::readFormat(int components) const {
    switch (components) {
    case 1:
        return (internalFormat_ == GL_DEPTH_COMPONENT16 || internalFormat_ == GL_DEPTH_COMPONENT24 ||
                internalFormat_ == GL_DEPTH_COMPONENT32F)
                   ? GL_DEPTH_COMPONENT
                   : GL_RED;
    case 2: return GL_RG;
    case 3: return GL_RGB;
    case 4: return GL_RGBA;
    default:
        throw std::invalid_argument("readFloats: components must be 1..4, got " +
                                    std::to_string(components));
    }
}

namespace {
std::vector<float> readTexture(GLuint id, GLenum format, int components, std::size_t texels) {
    std::vector<float> out(texels * static_cast<std::size_t>(components));
    PackAlignment1 pack;
    glGetTextureImage(id, 0, format, GL_FLOAT, static_cast<GLsizei>(out.size() * sizeof(float)),
                      out.data());
    return out;
}
}  // namespace

Texture1D::Texture1D(int width, GLenum internalFormat)
    : Texture(GL_TEXTURE_1D, internalFormat, width > 0 ? static_cast<std::size_t>(width) : 0,
              "1D " + std::to_string(width)),
      width_(width) {
    checkSize(width, "width");
    glTextureStorage1D(id_, 1, internalFormat, width);
    setFilter(GL_LINEAR, GL_LINEAR);
    setWrap(GL_CLAMP_TO_EDGE);
}

void Texture1D::upload(GLenum format, GLenum type, const void* data) {
    UnpackAlignment1 unpack;
    glTextureSubImage1D(id_, 0, 0, width_, format, type, data);
}

std::vector<float> Texture1D::readFloats(int components) const {
    return readTexture(id_, readFormat(components), components, static_cast<std::size_t>(width_));
}

Texture2D::Texture2D(glm::ivec2 size, GLenum internalFormat)
    : Texture(GL_TEXTURE_2D, internalFormat,
              size.x > 0 && size.y > 0 ? static_cast<std::size_t>(size.x) * size.y : 0,
              "2D " + std::to_string(size.x) + "x" + std::to_string(size.y)),
      size_(size) {
    checkSize(size.x, "width");
    checkSize(size.y, "height");
    glTextureStorage2D(id_, 1, internalFormat, size.x, size.y);
    setFilter(GL_LINEAR, GL_LINEAR);
    setWrap(GL_CLAMP_TO_EDGE);
}

void Texture2D::upload(GLenum format, GLenum type, const void* data) {
    UnpackAlignment1 unpack;
    glTextureSubImage2D(id_, 0, 0, 0, size_.x, size_.y, format, type, data);
}

std::vector<float> Texture2D::readFloats(int components) const {
    return readTexture(id_, readFormat(components), components,
                       static_cast<std::size_t>(size_.x) * size_.y);
}

Texture3D::Texture3D(glm::ivec3 dims, GLenum internalFormat, GLenum format, GLenum type,
                     const void* data)
    : Texture(GL_TEXTURE_3D, internalFormat,
              dims.x > 0 && dims.y > 0 && dims.z > 0
                  ? static_cast<std::size_t>(dims.x) * dims.y * dims.z
                  : 0,
              "3D " + std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" +
                  std::to_string(dims.z)),
      dims_(dims) {
    checkSize(dims.x, "width");
    checkSize(dims.y, "height");
    checkSize(dims.z, "depth");
    glTextureStorage3D(id_, 1, internalFormat, dims.x, dims.y, dims.z);
    setFilter(GL_LINEAR, GL_LINEAR);
    setWrap(GL_CLAMP_TO_EDGE);
    if (data) upload(format, type, data);
}

void Texture3D::upload(GLenum format, GLenum type, const void* data) {
    UnpackAlignment1 unpack;
    glTextureSubImage3D(id_, 0, 0, 0, 0, dims_.x, dims_.y, dims_.z, format, type, data);
}

std::vector<float> Texture3D::readFloats(int components) const {
    return readTexture(id_, readFormat(components), components,
                       static_cast<std::size_t>(dims_.x) * dims_.y * dims_.z);
}

}  // namespace lucent
