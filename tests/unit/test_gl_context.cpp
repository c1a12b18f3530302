// GL context backends and the RAII wrappers: every test renders or reads back exact values.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/gl/glbuffer.h"
#include "core/gl/glcontext.h"
#include "core/gl/glframebuffer.h"
#include "core/gl/glprogram.h"
#include "core/gl/gltexture.h"
#include "core/rendertarget.h"

using namespace lucent;

namespace {

const char* kFullscreenVert = R"(#version 450 core
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
})";

const char* kSolidFrag = R"(#version 450 core
uniform vec4 uColor;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = uColor; })";

void expectAllTexels(const std::vector<float>& data, std::array<float, 4> rgba) {
    ASSERT_EQ(data.size() % 4, 0u);
    for (std::size_t i = 0; i < data.size(); ++i)
        ASSERT_EQ(data[i], rgba[i % 4]) << "component " << i % 4 << " of texel " << i / 4;
}

// Clears to one color and draws a fullscreen triangle of another; returns both read-backs.
void clearAndDraw(std::vector<float>& cleared, std::vector<float>& drawn) {
    const glm::ivec2 size(8, 4);
    Texture2D color(size, GL_RGBA32F);
    Framebuffer fbo;
    fbo.attachColor(0, color);
    fbo.setDrawBuffers(1);
    fbo.checkComplete();
    fbo.bind(size);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    cleared = color.readFloats(4);

    Program prog({{GL_VERTEX_SHADER, kFullscreenVert, "fullscreen.vert"},
                  {GL_FRAGMENT_SHADER, kSolidFrag, "solid.frag"}});
    prog.setUniform("uColor", glm::vec4(0.1f, 0.2f, 0.3f, -4.5f));
    prog.setUniform("uNotThere", 3.0f);  // optimized away or absent: silently ignored
    VertexArray vao;
    vao.bind();
    prog.use();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    Framebuffer::unbind();
    drawn = color.readFloats(4);
}

class GLContextTest : public ::testing::TestWithParam<GLBackend> {
protected:
    void SetUp() override { ctx_ = GLContext::create(GetParam()); }
    void TearDown() override {
        ASSERT_EQ(ctx_->checkErrors(), "");
        ctx_.reset();
    }
    std::unique_ptr<GLContext> ctx_;
};

}  // namespace

TEST_P(GLContextTest, Reports45CoreLlvmpipe) {
    EXPECT_EQ(ctx_->backend(), GetParam());
    EXPECT_NE(ctx_->version().find("4.5 (Core Profile)"), std::string::npos) << ctx_->version();
    EXPECT_NE(ctx_->renderer().find("llvmpipe"), std::string::npos) << ctx_->renderer();
    // What the processors ask instead of reading the renderer string themselves.
    EXPECT_TRUE(ctx_->isLlvmpipe());
    EXPECT_TRUE(ctx_->isSoftware());
    EXPECT_EQ(ctx_->loopIterationLimit(), std::optional<int>(kLlvmpipeLoopLimit));
    GLint mask = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_TRUE(GLEW_VERSION_4_5);
}

TEST_P(GLContextTest, ClearsAndDrawsExactFloats) {
    std::vector<float> cleared, drawn;
    clearAndDraw(cleared, drawn);
    ASSERT_EQ(cleared.size(), 8u * 4u * 4u);
    expectAllTexels(cleared, {0.25f, 0.5f, 0.75f, 1.0f});
    expectAllTexels(drawn, {0.1f, 0.2f, 0.3f, -4.5f});
}

TEST_P(GLContextTest, CheckErrorsNamesLabelAndError) {
    EXPECT_EQ(ctx_->checkErrors(), "");
    ctx_->setActiveLabel("Raycaster 'rc'");
    glBindTexture(GL_TEXTURE_2D, 987654);  // never generated: invalid in core profile
    EXPECT_EQ(ctx_->checkErrors(), "Raycaster 'rc': GL_INVALID_OPERATION");
    EXPECT_EQ(ctx_->checkErrors(), "");
    ctx_->setActiveLabel("");
    glEnable(0x1234);
    EXPECT_EQ(ctx_->checkErrors(), "GL: GL_INVALID_ENUM");
}

TEST_P(GLContextTest, DebugMessagesCarryTheLabel) {
    ctx_->takeDebugMessages();
    ctx_->setActiveLabel("Blur 'b1'");
    glBindTexture(GL_TEXTURE_2D, 987654);
    ctx_->setActiveLabel("Other 'o'");
    const std::string m = ctx_->takeDebugMessages();
    EXPECT_EQ(m.rfind("Blur 'b1': GL error (high", 0), 0u) << m;
    EXPECT_EQ(m.find("Other"), std::string::npos) << m;
    EXPECT_EQ(ctx_->takeDebugMessages(), "");
    ctx_->checkErrors();
}

TEST_P(GLContextTest, TexturesUploadAndReadBack) {
    // R32F 2D.
    Texture2D r({3, 2}, GL_R32F);
    const float rv[] = {1.5f, -2.0f, 3.25f, 0.0f, 1e-3f, 7.0f};
    r.upload(GL_RED, GL_FLOAT, rv);
    EXPECT_EQ(r.readFloats(1), std::vector<float>(rv, rv + 6));
    EXPECT_EQ(r.internalFormat(), static_cast<GLenum>(GL_R32F));
    EXPECT_EQ(r.size(), glm::ivec2(3, 2));

    // RGBA32F 1D lookup table.
    Texture1D lut(4, GL_RGBA32F);
    std::vector<float> lv(16);
    for (int i = 0; i < 16; ++i) lv[i] = static_cast<float>(i) * 0.5f;
    lut.upload(GL_RGBA, GL_FLOAT, lv.data());
    EXPECT_EQ(lut.readFloats(4), lv);
    EXPECT_EQ(lut.byteSize(), 64u);

    // R8 3D with odd dimensions: rows are not 4-byte aligned.
    const glm::ivec3 dims(3, 5, 7);
    std::vector<std::uint8_t> vox(3 * 5 * 7);
    for (std::size_t i = 0; i < vox.size(); ++i) vox[i] = static_cast<std::uint8_t>(i * 7 % 256);
    Texture3D vol(dims, GL_R8, GL_RED, GL_UNSIGNED_BYTE, vox.data());
    EXPECT_EQ(vol.dims(), dims);
    EXPECT_EQ(vol.byteSize(), vox.size());
    std::vector<float> back = vol.readFloats(1);
    ASSERT_EQ(back.size(), vox.size());
    for (std::size_t i = 0; i < vox.size(); ++i) ASSERT_FLOAT_EQ(back[i], vox[i] / 255.0f) << i;

    // Depth attachment cleared to a known value.
    Texture2D color({4, 4}, GL_RGBA16F), depth({4, 4}, GL_DEPTH_COMPONENT32F);
    Framebuffer fbo;
    fbo.attachColor(0, color);
    fbo.attachDepth(depth);
    fbo.checkComplete();
    fbo.bind({4, 4});
    glClearDepth(0.375);
    glClear(GL_DEPTH_BUFFER_BIT);
    Framebuffer::unbind();
    EXPECT_EQ(depth.readFloats(1), std::vector<float>(16, 0.375f));
}

TEST_P(GLContextTest, VertexBufferDraw) {
    // A quad from a vertex buffer covering the left half of a 4x2 target.
    const float verts[] = {-1.f, -1.f, 0.f, -1.f, 0.f, 1.f, -1.f, 1.f};
    Buffer vbo(GL_ARRAY_BUFFER);
    vbo.setData(sizeof verts, verts);
    const std::uint32_t idx[] = {0, 1, 2, 0, 2, 3};
    Buffer ibo(GL_ELEMENT_ARRAY_BUFFER);
    ibo.setData(sizeof idx, idx);
    VertexArray vao;
    vao.attribute(0, vbo, 2);
    vao.setIndexBuffer(ibo);
    Program prog({{GL_VERTEX_SHADER,
                   "#version 450 core\nlayout(location=0) in vec2 p;\n"
                   "void main() { gl_Position = vec4(p, 0.0, 1.0); }",
                   "inline.vert"},
                  {GL_FRAGMENT_SHADER,
                   "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(1.0, 2.0, 3.0, 4.0); }",
                   "inline.frag"}});
    Texture2D color({4, 2}, GL_RGBA32F);
    Framebuffer fbo;
    fbo.attachColor(0, color);
    fbo.checkComplete();
    fbo.bind({4, 2});
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    vao.bind();
    prog.use();
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, nullptr);
    Framebuffer::unbind();
    const std::vector<float> px = color.readFloats(4);
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 4; ++x) {
            const float expected = x < 2 ? 1.0f : 0.0f;
            EXPECT_EQ(px[(y * 4 + x) * 4], expected) << x << "," << y;
        }
    }
}

TEST_P(GLContextTest, IncompleteFramebufferNamesStatus) {
    Framebuffer empty;
    try {
        empty.checkComplete();
        FAIL() << "expected GLError";
    } catch (const GLError& e) {
        EXPECT_NE(std::string(e.what()).find("GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT"),
                  std::string::npos)
            << e.what();
    }
}

TEST_P(GLContextTest, CompileErrorCarriesLog) {
    try {
        Program bad({{GL_FRAGMENT_SHADER, "#version 450 core\nvoid main() { nope; }", "bad.frag"}});
        FAIL() << "expected ShaderError";
    } catch (const ShaderError& e) {
        EXPECT_EQ(e.stage(), static_cast<GLenum>(GL_FRAGMENT_SHADER));
        EXPECT_NE(e.log().find("0:2("), std::string::npos) << e.log();
        EXPECT_NE(std::string(e.what()).find("bad.frag"), std::string::npos) << e.what();
    }
}

TEST_P(GLContextTest, GpuMemoryAccounting) {
    const std::int64_t before = gpuBytesAllocated();
    {
        Texture2D t({16, 16}, GL_RGBA32F);
        EXPECT_EQ(gpuBytesAllocated() - before, 16 * 16 * 16);
        Buffer b(GL_SHADER_STORAGE_BUFFER);
        b.setData(1000, nullptr, GL_DYNAMIC_DRAW);
        EXPECT_EQ(gpuBytesAllocated() - before, 4096 + 1000);
        b.setData(10, nullptr, GL_DYNAMIC_DRAW);
        EXPECT_EQ(gpuBytesAllocated() - before, 4096 + 10);
        Texture2D moved = std::move(t);
        EXPECT_EQ(t.id(), 0u);
        EXPECT_NE(moved.id(), 0u);
        EXPECT_EQ(gpuBytesAllocated() - before, 4096 + 10);
        Texture3D v({4, 4, 4}, GL_R16, GL_RED, GL_UNSIGNED_SHORT, nullptr);
        EXPECT_EQ(gpuBytesAllocated() - before, 4096 + 10 + 128);
    }
    EXPECT_EQ(gpuBytesAllocated(), before);
}

// A render target without depth (EntryExitPoints' exit points) holds its color texture only,
// stays depth-less through a resize, clears and draws, and says so when asked for depth.
TEST_P(GLContextTest, RenderTargetWithoutDepth) {
    const std::int64_t before = gpuBytesAllocated();
    {
        RenderTarget withDepth({8, 4}, GL_RGBA16, 1);
        EXPECT_TRUE(withDepth.hasDepth());
        EXPECT_EQ(gpuBytesAllocated() - before, 8 * 4 * (8 + 4));
        EXPECT_TRUE(withDepth.resize({16, 2}));
        EXPECT_TRUE(withDepth.hasDepth());
        EXPECT_EQ(withDepth.depth().size(), glm::ivec2(16, 2));
        EXPECT_EQ(gpuBytesAllocated() - before, 16 * 2 * (8 + 4));
    }
    RenderTarget t({8, 4}, GL_RGBA16, 1, RenderTarget::Depth::None);
    EXPECT_FALSE(t.hasDepth());
    EXPECT_EQ(gpuBytesAllocated() - before, 8 * 4 * 8);
    EXPECT_TRUE(t.resize({16, 2}));
    EXPECT_FALSE(t.hasDepth());
    EXPECT_EQ(gpuBytesAllocated() - before, 16 * 2 * 8);
    try {
        (void)t.depth();
        FAIL() << "expected Error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no depth texture"), std::string::npos) << e.what();
    }
    t.clear({0.0f, 0.25f, 0.5f, 1.0f});
    auto cleared = t.color().readFloats(4);
    // 16-bit normalized: 0.25 and 0.5 come back as the nearest of k / 65535.
    for (std::size_t i = 0; i < cleared.size(); i += 4) {
        ASSERT_EQ(cleared[i], 0.0f);
        ASSERT_NEAR(cleared[i + 1], 0.25f, 0.5f / 65535.0f);
        ASSERT_NEAR(cleared[i + 2], 0.5f, 0.5f / 65535.0f);
        ASSERT_EQ(cleared[i + 3], 1.0f);
    }
    Program prog({{GL_VERTEX_SHADER, kFullscreenVert, "fullscreen.vert"},
                  {GL_FRAGMENT_SHADER, kSolidFrag, "solid.frag"}});
    prog.setUniform("uColor", glm::vec4(1.0f, 0.0f, 1.0f, 1.0f));
    t.activate();
    VertexArray vao;
    vao.bind();
    prog.use();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    RenderTarget::deactivate();
    expectAllTexels(t.color().readFloats(4), {1.0f, 0.0f, 1.0f, 1.0f});
}

INSTANTIATE_TEST_SUITE_P(GL, GLContextTest,
                         ::testing::Values(GLBackend::OSMesa, GLBackend::EGL),
                         [](const ::testing::TestParamInfo<GLBackend>& i) {
                             return std::string(glBackendName(i.param));
                         });

TEST(GLBackendTest, ParsesNames) {
    EXPECT_EQ(parseGLBackend("osmesa"), GLBackend::OSMesa);
    EXPECT_EQ(parseGLBackend("egl"), GLBackend::EGL);
    EXPECT_STREQ(glBackendName(GLBackend::EGL), "egl");
    try {
        parseGLBackend("vulkan");
        FAIL() << "expected invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "unknown GL backend 'vulkan' (allowed: osmesa, egl)");
    }
}

// Both backends in one process: one after the other, then both alive and switched.
TEST(GLBackendTest, BothBackendsInOneProcess) {
    std::vector<float> cleared, drawn;
    for (GLBackend b : {GLBackend::OSMesa, GLBackend::EGL, GLBackend::OSMesa}) {
        auto ctx = GLContext::create(b);
        clearAndDraw(cleared, drawn);
        expectAllTexels(drawn, {0.1f, 0.2f, 0.3f, -4.5f});
        EXPECT_EQ(ctx->checkErrors(), "");
    }
    auto osmesa = GLContext::create(GLBackend::OSMesa);
    auto egl = GLContext::create(GLBackend::EGL);
    for (GLContext* c : {osmesa.get(), egl.get(), osmesa.get()}) {
        c->makeCurrent();
        clearAndDraw(cleared, drawn);
        expectAllTexels(cleared, {0.25f, 0.5f, 0.75f, 1.0f});
        expectAllTexels(drawn, {0.1f, 0.2f, 0.3f, -4.5f});
        EXPECT_EQ(c->checkErrors(), "") << glBackendName(c->backend());
    }
}
