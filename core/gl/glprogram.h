#pragma once
// Move-only GLSL program built from in-memory stage sources. ShaderManager builds them from
// files; use this class directly only for generated sources.
#include <GL/glew.h>

#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

namespace lucent {

/// A shader failed to preprocess, compile or link. what() is meant for people; log() is
/// the driver's raw info log (empty for preprocessing errors).
class ShaderError : public std::runtime_error {
public:
    explicit ShaderError(const std::string& what, std::string log = {}, GLenum stage = 0)
        : std::runtime_error(what), log_(std::move(log)), stage_(stage) {}
    const std::string& log() const { return log_; }
    /// GL_VERTEX_SHADER etc. for compile errors, 0 for link and preprocessing errors.
    GLenum stage() const { return stage_; }

private:
    std::string log_;
    GLenum stage_;
};

struct ShaderStage {
    GLenum type;         // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER, ...
    std::string source;  // complete, including #version
    std::string name;    // for messages
};

/// "vertex", "fragment", "compute", ...
const char* shaderStageName(GLenum type);

class Program {
public:
    /// Compiles and links; throws ShaderError with the info log on failure.
    explicit Program(const std::vector<ShaderStage>& stages);
    ~Program();
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;
    Program(Program&& o) noexcept;
    Program& operator=(Program&& o) noexcept;

    GLuint id() const { return id_; }
    void use() const { glUseProgram(id_); }

    /// -1 for names the program does not have (the linker drops unused uniforms).
    GLint uniformLocation(const std::string& name) const;

    // Set through glProgramUniform*, so the program need not be in use. Unknown names are
    // ignored.
    void setUniform(const std::string& name, int v);
    void setUniform(const std::string& name, unsigned v);
    void setUniform(const std::string& name, float v);
    void setUniform(const std::string& name, const glm::vec2& v);
    void setUniform(const std::string& name, const glm::vec3& v);
    void setUniform(const std::string& name, const glm::vec4& v);
    void setUniform(const std::string& name, const glm::ivec2& v);
    void setUniform(const std::string& name, const glm::ivec3& v);
    void setUniform(const std::string& name, const glm::ivec4& v);
    void setUniform(const std::string& name, const glm::mat3& v);
    void setUniform(const std::string& name, const glm::mat4& v);
    void setUniform(const std::string& name, const std::vector<float>& v);

    /// Compute programs: use() and glDispatchCompute.
    void dispatch(GLuint x, GLuint y = 1, GLuint z = 1) const;

private:
    GLuint id_ = 0;
    mutable std::unordered_map<std::string, GLint> locations_;
};

}  // namespace lucent
