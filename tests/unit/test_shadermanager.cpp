// ShaderManager: include resolution, defines, caching and error mapping, checked by
// rendering and by exact error locations.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "core/gl/glbuffer.h"
#include "core/gl/glcontext.h"
#include "core/gl/glframebuffer.h"
#include "core/gl/gltexture.h"
#include "core/gl/shadermanager.h"

using namespace lucent;
namespace fs = std::filesystem;

namespace {

const fs::path kShaders = fs::path(LUCENT_SOURCE_DIR) / "tests/data/shaders";

class ShaderManagerTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { ctx_ = GLContext::create(GLBackend::OSMesa); }
    static void TearDownTestSuite() { ctx_.reset(); }
    void TearDown() override { EXPECT_EQ(ctx_->checkErrors(), ""); }

    // First texel of a 2x2 RGBA32F target after drawing a fullscreen triangle.
    static glm::vec4 render(Program& prog) {
        Texture2D color({2, 2}, GL_RGBA32F);
        Framebuffer fbo;
        fbo.attachColor(0, color);
        fbo.checkComplete();
        fbo.bind({2, 2});
        glClearColor(-1, -1, -1, -1);
        glClear(GL_COLOR_BUFFER_BIT);
        VertexArray vao;
        vao.bind();
        prog.use();
        glDrawArrays(GL_TRIANGLES, 0, 3);
        Framebuffer::unbind();
        std::vector<float> px = color.readFloats(4);
        return {px[0], px[1], px[2], px[3]};
    }

    // The ShaderError message of building spec, or "" if it built.
    static std::string errorOf(ShaderManager& sm, const ProgramSpec& spec) {
        try {
            sm.program(spec);
        } catch (const ShaderError& e) {
            return e.what();
        }
        return "";
    }

    static std::unique_ptr<GLContext> ctx_;
    ShaderManager sm_{{kShaders}};
};

std::unique_ptr<GLContext> ShaderManagerTest::ctx_;

ProgramSpec frag(const std::string& f, std::map<std::string, std::string> defines = {}) {
    ProgramSpec s;
    s.vertex = "fullscreen.vert";
    s.fragment = f;
    s.defines = std::move(defines);
    return s;
}

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

}  // namespace

TEST_F(ShaderManagerTest, VersionThenSortedDefinesThenSource) {
    const std::string src = sm_.preprocess("solid.frag", {{"ZED", "1"}, {"ALPHA", ""}, {"MID", "2.5"}});
    EXPECT_EQ(src.rfind("#version 450 core\n#define ALPHA\n#define MID 2.5\n#define ZED 1\n#line 1 0\n"
                        "\nuniform vec4 uColor;\n",
                        0),
              0u)
        << src;
    // Deterministic: the same input gives the same text.
    EXPECT_EQ(src, sm_.preprocess("solid.frag", {{"MID", "2.5"}, {"ZED", "1"}, {"ALPHA", ""}}));
}

TEST_F(ShaderManagerTest, NestedIncludesResolveAndRender) {
    auto prog = sm_.program(frag("nested.frag"));
    // fromA, fromB = 3 * commonValue, commonValue.
    EXPECT_EQ(render(*prog), glm::vec4(0.5f, 0.375f, 0.125f, 1.0f));
}

TEST_F(ShaderManagerTest, IncludeOnceAndSourceStringNumbers) {
    const std::string src = sm_.preprocess("nested.frag");
    // a.glsl is string 1, sub/b.glsl 2, common.glsl 3; each return restores the parent. Lines
    // carry the string as number * 100000 + line (Mesa drops the string of semantic errors).
    // Every include is wrapped in a guard named after its string number.
    EXPECT_TRUE(contains(src, "#ifndef LUCENT_INCLUDED_1\n#define LUCENT_INCLUDED_1\n#line 100001 1\n"
                              "#ifndef LUCENT_INCLUDED_2\n#define LUCENT_INCLUDED_2\n#line 200001 2\n"
                              "#ifndef LUCENT_INCLUDED_3\n#define LUCENT_INCLUDED_3\n#line 300001 3\n"))
        << src;
    EXPECT_TRUE(contains(src, "#endif\n#line 200002 2\nfloat fromB()")) << src;
    // The second include of common.glsl keeps its number, and its guard makes it empty.
    EXPECT_TRUE(contains(src, "#endif\n#line 5 0\n#ifndef LUCENT_INCLUDED_3\n#define LUCENT_INCLUDED_3\n"
                              "#line 300001 3\n")) << src;
    EXPECT_TRUE(contains(src, "#endif\n#line 6 0\nlayout(location = 0)")) << src;
    // Include-once: one definition compiled, and it renders (NestedIncludesResolveAndRender).
}

// A trailing comment after the file name, as C allows; anything else after it stays an error.
TEST_F(ShaderManagerTest, IncludeMayEndInAComment) {
    auto prog = sm_.program(frag("commentinclude.frag"));
    EXPECT_EQ(render(*prog), glm::vec4(0.125f, 0.0f, 0.0f, 1.0f));
    const std::string e = errorOf(sm_, frag("badinclude.frag"));
    EXPECT_TRUE(contains(e, (kShaders / "badinclude.frag").string() + ":2: malformed #include")) << e;
}

// An include inside a block the preprocessor drops must not hide the file from a later
// include: the guards are GLSL's own, evaluated with the block.
TEST_F(ShaderManagerTest, AnIncludeInAFalseBlockDoesNotHideTheFileFromALaterOne) {
    auto prog = sm_.program(frag("conditional.frag"));
    EXPECT_EQ(render(*prog), glm::vec4(0.125f, 0.0f, 0.0f, 1.0f));
}

TEST_F(ShaderManagerTest, SearchPathOrderDecidesShadowedIncludes) {
    ShaderManager ab({kShaders, kShaders / "searchA", kShaders / "searchB"});
    ShaderManager ba({kShaders, kShaders / "searchB", kShaders / "searchA"});
    EXPECT_EQ(render(*ab.program(frag("order.frag"))).x, 1.0f);
    EXPECT_EQ(render(*ba.program(frag("order.frag"))).x, 2.0f);
}

TEST_F(ShaderManagerTest, DefinesChangeTheOutput) {
    EXPECT_EQ(render(*sm_.program(frag("defined.frag"))).x, 0.25f);
    EXPECT_EQ(render(*sm_.program(frag("defined.frag", {{"VALUE", "0.75"}}))).x, 0.75f);
    EXPECT_EQ(render(*sm_.program(frag("defined.frag", {{"VALUE", "0.375"}, {"MODE_DOUBLE", ""}}))).x,
              0.75f);
}

TEST_F(ShaderManagerTest, CacheReturnsSameProgramForSameSpec) {
    auto a = sm_.program(frag("defined.frag", {{"VALUE", "1.0"}}));
    auto b = sm_.program(frag("defined.frag", {{"VALUE", "1.0"}}));
    auto c = sm_.program(frag("defined.frag", {{"VALUE", "2.0"}}));
    auto d = sm_.program(frag("defined.frag"));
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    EXPECT_NE(a, d);
    EXPECT_NE(c, d);
    EXPECT_EQ(sm_.cacheSize(), 3u);
    sm_.clear();
    EXPECT_EQ(sm_.cacheSize(), 0u);
    auto e = sm_.program(frag("defined.frag", {{"VALUE", "1.0"}}));
    EXPECT_NE(e->id(), 0u);
    EXPECT_EQ(render(*e).x, 1.0f);
}

TEST_F(ShaderManagerTest, ChangedIncludeBuildsNewProgram) {
    const fs::path dir = fs::path(::testing::TempDir()) / "lucent_shader_reload";
    fs::create_directories(dir / "lib");
    fs::copy_file(kShaders / "fullscreen.vert", dir / "fullscreen.vert",
                  fs::copy_options::overwrite_existing);
    {
        std::ofstream(dir / "main.frag") << "#version 450 core\n#include \"lib/v.glsl\"\n"
                                            "out vec4 c;\nvoid main() { c = vec4(V); }\n";
        std::ofstream(dir / "lib/v.glsl") << "#define V 0.5\n";
    }
    ShaderManager sm({dir});
    auto a = sm.program(frag("main.frag"));
    EXPECT_EQ(render(*a).x, 0.5f);
    EXPECT_EQ(sm.program(frag("main.frag")), a);
    std::ofstream(dir / "lib/v.glsl") << "#define V 0.625\n";
    auto b = sm.program(frag("main.frag"));
    EXPECT_NE(a, b);
    EXPECT_EQ(render(*b).x, 0.625f);
    fs::remove_all(dir);
}

TEST_F(ShaderManagerTest, MissingIncludeNamesFileAndLine) {
    const std::string e = errorOf(sm_, frag("missing.frag", {{"Q", "1"}}));
    const std::string where = (kShaders / "missing.frag").string() + ":3: ";
    EXPECT_TRUE(contains(e, where + "cannot find include \"lib/does_not_exist.glsl\"")) << e;
    EXPECT_TRUE(contains(e, "fragment 'missing.frag'")) << e;
    EXPECT_TRUE(contains(e, "defines {Q=1}")) << e;
}

TEST_F(ShaderManagerTest, SyntaxErrorInIncludeMapsToThatFile) {
    const std::string e = errorOf(sm_, frag("syntax.frag", {{"VALUE", "1.0"}}));
    const std::string where = (kShaders / "lib/broken.glsl").string() + ":4: error: ";
    EXPECT_TRUE(contains(e, where)) << e;
    EXPECT_TRUE(contains(e, "vertex 'fullscreen.vert', fragment 'syntax.frag', defines {VALUE=1.0}"))
        << e;
    EXPECT_FALSE(contains(e, "0:4(")) << e;
}

// Semantic errors (an undeclared name) in an include inside #ifdef: Mesa reports them with
// source string 0, the line still names the file.
TEST_F(ShaderManagerTest, SemanticErrorInIncludeMapsToThatFile) {
    const std::string e = errorOf(sm_, frag("semantic.frag", {{"WRAPPED", "1"}}));
    const std::string where = (kShaders / "lib/undeclared.glsl").string() + ":4: error: ";
    EXPECT_TRUE(contains(e, where)) << e;
    EXPECT_TRUE(contains(e, "notDeclaredAnywhere")) << e;
    EXPECT_FALSE(contains(e, "semantic.frag:4:")) << e;
}

TEST_F(ShaderManagerTest, ErrorInMainFileAfterIncludeHasItsLine) {
    const std::string e = errorOf(sm_, frag("mainerror.frag"));
    const std::string where = (kShaders / "mainerror.frag").string() + ":5: error: ";
    EXPECT_TRUE(contains(e, where)) << e;
    EXPECT_TRUE(contains(e, "undefinedThing")) << e;
}

// An include inside a false block: GLSL skips its #line directives but counts its lines, so
// the line of an error after the block is restored at the #endif.
TEST_F(ShaderManagerTest, ErrorAfterAnIncludeInAFalseBlockHasItsLine) {
    const std::string e = errorOf(sm_, frag("falseblockerror.frag"));
    const std::string where = (kShaders / "falseblockerror.frag").string() + ":6: error: ";
    EXPECT_TRUE(contains(e, where)) << e;
    EXPECT_TRUE(contains(e, "undefinedAfterFalseBlock")) << e;
}

TEST_F(ShaderManagerTest, IncludeCycleIsAnError) {
    const std::string e = errorOf(sm_, frag("cycle.frag"));
    EXPECT_TRUE(contains(e, (kShaders / "lib/cycle_b.glsl").string() + ":2: include cycle")) << e;
    EXPECT_TRUE(contains(e, "cycle_a.glsl -> ")) << e;
}

TEST_F(ShaderManagerTest, MissingStageFileAndBadSpec) {
    EXPECT_TRUE(contains(errorOf(sm_, frag("nope.frag")), "cannot find shader 'nope.frag'"));
    ProgramSpec onlyVertex;
    onlyVertex.vertex = "fullscreen.vert";
    EXPECT_TRUE(contains(errorOf(sm_, onlyVertex), "needs a vertex and a fragment shader"));
    EXPECT_TRUE(contains(errorOf(sm_, frag("solid.frag", {{"1BAD", ""}})), "invalid define name"));
}

TEST_F(ShaderManagerTest, ComputeShaderWithDefine) {
    ProgramSpec spec;
    spec.compute = "fill.comp";
    spec.defines = {{"FILL_Z", "0.5"}};
    auto prog = sm_.program(spec);
    Texture2D img({8, 8}, GL_RGBA32F);
    glBindImageTexture(0, img.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    prog->dispatch(1, 1);
    glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
    const std::vector<float> px = img.readFloats(4);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const float* p = &px[(y * 8 + x) * 4];
            ASSERT_EQ(glm::vec4(p[0], p[1], p[2], p[3]), glm::vec4(x, y, 0.5f, 1.0f)) << x << "," << y;
        }
}

// In a build tree: the environment's folders, then the source tree's shaders/ (an installed
// Lucent uses PREFIX/share/lucent/shaders instead; SdkTest covers that).
TEST(ShaderPathsTest, EnvironmentThenSourceTree) {
    ::setenv("LUCENT_SHADER_PATH", "/first::/second", 1);
    const auto paths = defaultShaderPaths();
    ::unsetenv("LUCENT_SHADER_PATH");
    ASSERT_EQ(paths.size(), 3u);
    EXPECT_EQ(paths[0], fs::path("/first"));
    EXPECT_EQ(paths[1], fs::path("/second"));
    EXPECT_EQ(paths[2], fs::path(LUCENT_SOURCE_DIR "/shaders"));
    EXPECT_EQ(defaultShaderPaths().size(), 1u);
}
