#include "core/gl/glprogram.h"

#include <utility>

#include <glm/gtc/type_ptr.hpp>

namespace lucent {

namespace {

std::string shaderLog(GLuint shader) {
    GLint len = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<std::size_t>(len > 0 ? len : 0), '\0');
    if (len > 0) glGetShaderInfoLog(shader, len, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return log;
}

std::string programLog(GLuint program) {
    GLint len = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<std::size_t>(len > 0 ? len : 0), '\0');
    if (len > 0) glGetProgramInfoLog(program, len, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return log;
}

}  // namespace

const char* shaderStageName(GLenum type) {
    switch (type) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_FRAGMENT_SHADER: return "fragment";
    case GL_GEOMETRY_SHADER: return "geometry";
    case GL_TESS_CONTROL_SHADER: return "tessellation control";
    case GL_TESS_EVALUATION_SHADER: return "tessellation evaluation";
    case GL_COMPUTE_SHADER: return "compute";
    default: return "unknown";
    }
}

Program::Program(const std::vector<ShaderStage>& stages) {
    if (stages.empty()) throw ShaderError("a program needs at least one shader stage");
    std::vector<GLuint> shaders;
    auto cleanup = [&] {
        for (GLuint s : shaders) glDeleteShader(s);
    };
    for (const ShaderStage& st : stages) {
        GLuint s = glCreateShader(st.type);
        if (!s) {
            cleanup();
            throw ShaderError(std::string("glCreateShader failed for the ") +
                              shaderStageName(st.type) + " shader '" + st.name + "'");
        }
        shaders.push_back(s);
        const char* src = st.source.c_str();
        const GLint len = static_cast<GLint>(st.source.size());
        glShaderSource(s, 1, &src, &len);
        glCompileShader(s);
        GLint ok = GL_FALSE;
        glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            std::string log = shaderLog(s);
            cleanup();
            throw ShaderError(std::string(shaderStageName(st.type)) + " shader '" + st.name +
                                  "' failed to compile:\n" + log,
                              log, st.type);
        }
    }
    id_ = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(id_, s);
    glLinkProgram(id_);
    for (GLuint s : shaders) glDetachShader(id_, s);
    cleanup();
    GLint ok = GL_FALSE;
    glGetProgramiv(id_, GL_LINK_STATUS, &ok);
    if (!ok) {
        std::string log = programLog(id_);
        glDeleteProgram(id_);
        id_ = 0;
        std::string names;
        for (const ShaderStage& st : stages) names += (names.empty() ? "" : ", ") + st.name;
        throw ShaderError("program (" + names + ") failed to link:\n" + log, log, 0);
    }
}

Program::~Program() {
    if (id_) glDeleteProgram(id_);
}

Program::Program(Program&& o) noexcept
    : id_(std::exchange(o.id_, 0)), locations_(std::move(o.locations_)) {}

Program& Program::operator=(Program&& o) noexcept {
    if (this != &o) {
        if (id_) glDeleteProgram(id_);
        id_ = std::exchange(o.id_, 0);
        locations_ = std::move(o.locations_);
    }
    return *this;
}

GLint Program::uniformLocation(const std::string& name) const {
    auto it = locations_.find(name);
    if (it != locations_.end()) return it->second;
    GLint loc = glGetUniformLocation(id_, name.c_str());
    locations_.emplace(name, loc);
    return loc;
}

// Location -1 is a documented no-op for glProgramUniform*, but skipping it avoids the call.
#define LUCENT_UNIFORM(Type, call)                                 \
    void Program::setUniform(const std::string& name, Type v) {    \
        GLint loc = uniformLocation(name);                         \
        if (loc >= 0) call;                                        \
    }

LUCENT_UNIFORM(int, glProgramUniform1i(id_, loc, v))
LUCENT_UNIFORM(unsigned, glProgramUniform1ui(id_, loc, v))
LUCENT_UNIFORM(float, glProgramUniform1f(id_, loc, v))
LUCENT_UNIFORM(const glm::vec2&, glProgramUniform2fv(id_, loc, 1, glm::value_ptr(v)))
LUCENT_UNIFORM(const glm::vec3&, glProgramUniform3fv(id_, loc, 1, glm::value_ptr(v)))
LUCENT_UNIFORM(const glm::vec4&, glProgramUniform4fv(id_, loc, 1, glm::value_ptr(v)))
LUCENT_UNIFORM(const glm::ivec2&, glProgramUniform2iv(id_, loc, 1, glm::value_ptr(v)))
LUCENT_UNIFORM(const glm::ivec3&, glProgramUniform3iv(id_, loc, 1, glm::value_ptr(v)))
LUCENT_UNIFORM(const glm::ivec4&, glProgramUniform4iv(id_, loc, 1, glm::value_ptr(v)))
LUCENT_UNIFORM(const glm::mat3&, glProgramUniformMatrix3fv(id_, loc, 1, GL_FALSE, glm::value_ptr(v)))
LUCENT_UNIFORM(const glm::mat4&, glProgramUniformMatrix4fv(id_, loc, 1, GL_FALSE, glm::value_ptr(v)))
LUCENT_UNIFORM(const std::vector<float>&,
               glProgramUniform1fv(id_, loc, static_cast<GLsizei>(v.size()), v.data()))

#undef LUCENT_UNIFORM

void Program::dispatch(GLuint x, GLuint y, GLuint z) const {
    use();
    glDispatchCompute(x, y, z);
}

}  // namespace lucent
