#pragma once
// What the tests that run a compute shader of tests/data/shaders share: a GL context, a
// ShaderManager that finds the test shaders before the built-in ones, and the SSBO round trip
// of the point shaders (inputs at binding 1, outputs at binding 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <vector>

#include "core/gl/glbuffer.h"
#include "core/gl/glcontext.h"
#include "core/gl/glprogram.h"
#include "core/gl/shadermanager.h"

namespace lucent::test {

/// The context and the shaders of one test; GL must have raised no error by its end.
struct TestShaderGL {
    std::unique_ptr<GLContext> gl = GLContext::create(GLBackend::OSMesa);
    ShaderManager shaders{{std::filesystem::path(LUCENT_SOURCE_DIR) / "tests/data/shaders",
                           std::filesystem::path(LUCENT_SOURCE_DIR) / "shaders"}};
    TestShaderGL() = default;
    TestShaderGL(const TestShaderGL&) = delete;
    TestShaderGL& operator=(const TestShaderGL&) = delete;
    ~TestShaderGL() {
        EXPECT_EQ(gl->checkErrors(), "");
        shaders.clear();
    }
};

/// Runs `program` (in use, its uniforms set) for `groups` work groups over `in` at SSBO 1,
/// and returns the `outCount` values it wrote to SSBO 2.
template <class Out, class In>
std::vector<Out> runOverBuffers(Program& program, const std::vector<In>& in, std::size_t outCount,
                                GLuint groups) {
    Buffer input(GL_SHADER_STORAGE_BUFFER), output(GL_SHADER_STORAGE_BUFFER);
    input.setData(in.size() * sizeof(In), in.data());
    output.setData(outCount * sizeof(Out), nullptr);
    input.bindBase(1);
    output.bindBase(2);
    program.dispatch(groups);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<Out> got(outCount);
    glGetNamedBufferSubData(output.id(), 0, GLsizeiptr(got.size() * sizeof(Out)), got.data());
    return got;
}

}  // namespace lucent::test
