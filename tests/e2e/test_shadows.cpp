// Shadows (docs/shadows.md): every technique on the GPU against the exact shadows of the CPU
// reference, on a Cornell-box volume whose sphere shadows the floor and the walls.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "core/gl/glcontext.h"
#include "core/gl/gltexture.h"
#include "core/gl/shadermanager.h"
#include "core/image/metrics.h"
#include "core/io/volumeio.h"
#include "core/shadinguniforms.h"
#include "core/transferfunction.h"
#include "tests/common/referencecacheenv.h"
#include "tests/e2e/testscene.h"
#include "tests/e2e/testshaders.h"
#include "processors/deepshadowmapper.h"
#include "processors/shadowmapper.h"
#include "processors/shadowvolume.h"

using namespace lucent;
using namespace lucent::test;

namespace {

[[maybe_unused]] auto* const kEnvironment =
    ::testing::AddGlobalTestEnvironment(new test::ReferenceCacheEnvironment("e2e"));

constexpr const char* kCornellTF =
    "0 0 0 0 0; 0.15 0 0 0 0; 0.25 1 0.25 0.2 0.5; 0.5 0.25 1 0.3 0.5; 0.75 0.9 0.9 0.85 0.5; "
    "1 1 0.9 0.4 0.9";
constexpr const char* kCornellCamera = "eye=0.3 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38";
// Under the ceiling, inside the volume: the light maps take their omnidirectional frame.
constexpr const char* kBoxLight =
    "type=point;position=-0.2 0.7 0.4;ambient=0.15 0.15 0.15;diffuse=1 1 1;"
    "specular=0.3 0.3 0.3;attenuation=1 0 0";
// Above the walls' opacity (0.5), below the sphere's (0.9): only the sphere blocks the light
// in the opaque model.
constexpr const char* kThreshold = "0.7";
// From above the box: the ceiling shadows most of the inside.
constexpr const char* kSideLight =
    "type=directional;position=0.6 1 0.5;ambient=0.2 0.2 0.2;diffuse=0.9 0.9 0.9;"
    "specular=0.3 0.3 0.3;attenuation=1 0 0";

/// The Cornell volume beside its reference, Phong-shaded, with the GPU at fine settings.
struct ShadowScene : SideBySide {
    explicit ShadowScene(int n = 32, glm::ivec2 image = {48, 48})
        : SideBySide(feed(n)) {
        net->setImageSize(image);
        tf->keys.fromString(kCornellTF);
        eep->camera.fromString(kCornellCamera);
        rc->property("shading")->fromString("phong");
        rc->property("light")->fromString(kBoxLight);
        rc->property("shadowThreshold")->fromString(kThreshold);
        rc->property("shadowSamplingRate")->fromString("4");
        configureGpu();
    }
    static std::unique_ptr<VolumeFeed> feed(int n) {
        auto f = std::make_unique<VolumeFeed>();
        f->volume = generateVolume("cornell", glm::ivec3(n), VoxelType::UInt8);
        return f;
    }
    /// Sets `shadows` on both sides (and every other shared property again).
    void setShadows(const std::string& mode) {
        rc->property("shadows")->fromString(mode);
        configureGpu();
    }
    /// A shadow processor fed by the source and the TF, its light linked with the Raycaster's.
    template <class P> P& addShadowProcessor(const std::string& name, const std::string& outport) {
        P& p = add<P>(*net, name);
        net->connect(*net->processor("source")->outport("volume"), *p.inport("volume"));
        net->connect(tf->tf, *p.inport("tf"));
        net->connect(*p.outport(outport), *rc->inport(outport));
        net->link(rc->light, *p.property("light"));  // p takes the Raycaster's light
        return p;
    }
    ImageMetrics difference(const char* label) {
        run();
        ImageMetrics m = compareImages(gpu->image, cpu->image);
        std::printf("  %s: rmse %.3g, max %.3g\n", label, m.rmse, m.maxAbs);
        EXPECT_EQ(m.nanPixels, 0u) << label;
        EXPECT_EQ(compareImages(cpu->image, cpu->image).nanPixels, 0u) << label;
        return m;
    }
};

}  // namespace

/// Renders `mode` beside the exact reference and checks that the shadows are there to be
/// tested (the shadowed reference differs from the unshadowed one by more than 0.03 RMSE) and
/// that the GPU is within `fraction` of that effect.
void expectMatchesReference(ShadowScene& s, const std::string& mode, double fraction) {
    s.setShadows("none");
    s.run();
    Image unshadowed = s.cpu->image;
    s.setShadows(mode);
    ImageMetrics m = s.difference(mode.c_str());
    double effect = compareImages(unshadowed, s.cpu->image).rmse;
    std::printf("  shadow effect: rmse %.3g\n", effect);
    EXPECT_GT(effect, 0.03);
    EXPECT_LT(m.rmse, fraction * effect);
}

// Measured RMSE 2.5e-3 against an effect of 0.09.
TEST(ShadowRaysTest, AlphaRaysMatchTheExactReference) {
    ShadowScene s;
    expectMatchesReference(s, "alphaRays", 0.05);
}

// A directional light from above: the ceiling shadows the box, light falls in through its
// open front (orthographic frames for the maps). Measured RMSE 8e-4 (rays) and 1.2e-3 (shadow
// volume, 64 cells) against effects of 0.16 and 0.18.
TEST(ShadowRaysTest, DirectionalLightMatchesTheExactReference) {
    ShadowScene s;
    s.rc->property("light")->fromString(kSideLight);
    expectMatchesReference(s, "alphaRays", 0.02);
    auto& sv = s.addShadowProcessor<ShadowVolumeProcessor>("shadowVolume", "shadowVolume");
    sv.resolution.set(64);
    sv.samplingRate.set(4.0f);
    expectMatchesReference(s, "shadowVolume", 0.05);
    // The shadow map's coordinates step along the ray for a directional light (LIGHT_AFFINE),
    // against the opaque model.
    auto& mapper = s.addShadowProcessor<ShadowMapper>("mapper", "shadowMap");
    s.net->link(*s.rc->property("shadowThreshold"), mapper.threshold);
    mapper.filterSize.set(1);
    mapper.samplingRate.set(4.0f);
    mapper.resolution.set(128);
    expectMatchesReference(s, "shadowMap", 0.2);
}

// Measured 3.2e-3 against 0.07: the binary test flips where the float and double fields cross
// the threshold at slightly different points.
TEST(ShadowRaysTest, OpaqueRaysMatchTheExactReference) {
    ShadowScene s;
    expectMatchesReference(s, "opaqueRays", 0.1);
}

// Shadow maps approximate the opaque model. Measured RMSE 0.046, 0.023, 0.0088 at 16^2, 48^2
// and 128^2 with a 1-texel filter (octahedral map of the point light inside the box).
TEST(ShadowMapTest, ConvergesToTheOpaqueReference) {
    ShadowScene s;
    auto& mapper = s.addShadowProcessor<ShadowMapper>("mapper", "shadowMap");
    s.net->link(*s.rc->property("shadowThreshold"), mapper.threshold);
    mapper.filterSize.set(1);
    mapper.samplingRate.set(4.0f);
    double previous = 1.0;
    for (int res : {16, 48, 128}) {
        mapper.resolution.set(res);
        s.setShadows("shadowMap");
        ImageMetrics m = s.difference(("shadow map " + std::to_string(res)).c_str());
        EXPECT_LT(m.rmse, previous) << res;
        previous = m.rmse;
    }
    EXPECT_LT(previous, 0.02);
}

// The shadow map's percentage-closer filter on its own (tests/data/shaders/pcf.comp): at every
// query, the fraction of the (2r + 1)^2 texels around the query's texel, clamped to the map,
// whose depth is at or beyond the query's. The map is 13x11, so the filter reaches over every
// edge; its depths are 0.25, 0.5 or 0.75 at random against a query depth of 0.5, so equal
// depths count as lit. Radii 1 to 3 gather 2x2 texels at a time, 0 fetches one.
TEST(ShadowMapTest, LookupIsTheBoxFilterOfClampedTexels) {
    test::TestShaderGL g;
    ShaderManager& shaders = g.shaders;
    const glm::ivec2 mapSize(13, 11), grid(40, 36);
    std::vector<float> map(mapSize.x * mapSize.y);
    std::uint32_t state = 12345;
    for (float& d : map) {
        state = state * 1664525u + 1013904223u;
        d = 0.25f * float(1 + (state >> 16) % 3);
    }
    Texture2D depth(mapSize, GL_R32F);
    depth.setFilter(GL_NEAREST, GL_NEAREST);  // as the ShadowMapper's
    depth.upload(GL_RED, GL_FLOAT, map.data());
    Texture2D result(grid, GL_R32F);
    for (int r = 0; r <= 3; ++r) {
        ProgramSpec spec;
        spec.compute = "pcf.comp";
        spec.defines = {{"SHADOW_FILTER_RADIUS", std::to_string(r)}};
        auto program = shaders.program(spec);
        program->use();
        program->setUniform("depth", 0.5f);
        // Half a query from the texel corners: no (u, v) lands within 0.012 texels of a map
        // texel's edge, where float rounding could pick either texel.
        program->setUniform("jitter", glm::vec2(0.5f));
        depth.bind(5);
        glBindImageTexture(0, result.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
        program->dispatch((grid.x + 7) / 8, (grid.y + 7) / 8);  // beyond the image: discarded
        glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
        const std::vector<float> got = result.readFloats(1);
        int mismatches = 0;
        for (int y = 0; y < grid.y; ++y)
            for (int x = 0; x < grid.x; ++x) {
                const glm::ivec2 c = glm::clamp(
                    glm::ivec2(glm::floor((glm::vec2(x, y) + 0.5f) / glm::vec2(grid) * glm::vec2(mapSize))),
                    glm::ivec2(0), mapSize - 1);
                int lit = 0;
                for (int dy = -r; dy <= r; ++dy)
                    for (int dx = -r; dx <= r; ++dx) {
                        const glm::ivec2 t = glm::clamp(c + glm::ivec2(dx, dy), glm::ivec2(0), mapSize - 1);
                        lit += 0.5f <= map[t.y * mapSize.x + t.x] ? 1 : 0;
                    }
                const float want = float(lit) / float((2 * r + 1) * (2 * r + 1));
                const float have = got[y * grid.x + x];
                if (std::abs(have - want) > 1e-6f && ++mismatches <= 5)
                    ADD_FAILURE() << "radius " << r << " query (" << x << ", " << y << ") texel ("
                                  << c.x << ", " << c.y << "): " << have << ", expected " << want;
            }
        EXPECT_EQ(mismatches, 0) << "radius " << r;
    }
}

// An alpha shadow ray through a constant medium of opacity a per voxel leaves
// (1 - a)^L of the light after L voxels, whatever the division of the ray: whole steps of
// 2^-m voxels and a partial one at the end (SHADOW_FIXED_STEP, rates 1/4 to 4) or equal
// steps (rate 3). The heights are no whole number of steps below the face toward the
// light, so the test fails without the partial step.
TEST(ShadowRaysTest, AlphaRaysFollowBeerLambertInEveryStepDivision) {
    test::TestShaderGL g;
    ShaderManager& shaders = g.shaders;
    const int n = 16;
    std::vector<std::uint8_t> voxels(std::size_t(n * n * n), 128);
    Texture3D volumeTexture(glm::ivec3(n), GL_R8, GL_RED, GL_UNSIGNED_BYTE, voxels.data());
    TransferFunction tf;
    tf.setKeys({{0.0f, {1, 1, 1, 0.1f}}, {1.0f, {1, 1, 1, 0.1f}}});
    const glm::ivec2 grid(8, 8);
    Texture2D result(grid, GL_R32F);
    for (float rate : {0.25f, 0.5f, 1.0f, 4.0f, 3.0f}) {
        ProgramSpec spec;
        spec.compute = "shadowray.comp";
        if (auto m = fixedStepExponent(rate)) spec.defines = {{"SHADOW_FIXED_STEP", std::to_string(*m)}};
        EXPECT_EQ(spec.defines.empty(), rate == 3.0f);
        auto program = shaders.program(spec);
        program->use();
        program->setUniform("volumeDims", glm::vec3(float(n)));
        program->setUniform("volumeToTF", glm::vec2(1.0f, 0.0f));
        program->setUniform("shadowLightIsPoint", 0);
        program->setUniform("shadowLight", glm::vec3(0.0f, 0.0f, 1.0f));
        program->setUniform("shadowRate", rate);
        program->setUniform("shadowThreshold", 0.5f);
        program->setUniform("shadowBias", 0.0f);
        volumeTexture.bind(2);
        tf.texture().bind(3);
        glBindImageTexture(0, result.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
        program->dispatch(1, 1);
        glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
        const std::vector<float> got = result.readFloats(1);
        for (int k = 0; k < grid.x * grid.y; ++k) {
            const double z = 0.013 + 0.9 * double(k) / double(grid.x * grid.y);
            const double want = std::pow(0.9, (1.0 - z) * n);
            EXPECT_NEAR(got[std::size_t(k)], want, 3e-5) << "rate " << rate << ", z " << z;
        }
    }
}

// Changing only the filter re-uses the rendered map; a camera move re-runs neither.
TEST(ShadowMapTest, FilterChangesReuseTheMapAndCameraMovesDoNotRerunIt) {
    ShadowScene s(16, {16, 16});
    auto& mapper = s.addShadowProcessor<ShadowMapper>("mapper", "shadowMap");
    mapper.resolution.set(32);
    s.setShadows("shadowMap");
    auto rep = s.ev->evaluate();
    ASSERT_TRUE(rep.ok());
    EXPECT_EQ(rep.find("mapper")->stats.at("rendered"), 1.0);
    mapper.filterSize.set(5);
    rep = s.ev->evaluate();
    ASSERT_TRUE(rep.ok());
    ASSERT_TRUE(rep.find("mapper") && rep.find("mapper")->ran);
    EXPECT_EQ(rep.find("mapper")->stats.at("rendered"), 0.0);
    s.eep->camera.fromString("eye=1 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38");
    rep = s.ev->evaluate();
    ASSERT_TRUE(rep.ok());
    EXPECT_FALSE(rep.find("mapper") && rep.find("mapper")->ran);
    EXPECT_TRUE(rep.find("raycaster") && rep.find("raycaster")->ran);
}

// The shadow volume approximates the alpha model. Measured RMSE 0.051, 0.013, 0.0057 at 8, 32
// and 64 cells.
TEST(ShadowVolumeTest, ConvergesToTheAlphaReference) {
    ShadowScene s;
    auto& sv = s.addShadowProcessor<ShadowVolumeProcessor>("shadowVolume", "shadowVolume");
    sv.samplingRate.set(4.0f);
    sv.format.set("float32");
    double previous = 1.0;
    for (int res : {8, 32, 64}) {
        sv.resolution.set(res);
        s.setShadows("shadowVolume");
        ImageMetrics m = s.difference(("shadow volume " + std::to_string(res)).c_str());
        EXPECT_LT(m.rmse, previous) << res;
        previous = m.rmse;
    }
    EXPECT_LT(previous, 0.01);
}

TEST(ShadowVolumeTest, GridFollowsTheVolumeAspect) {
    EXPECT_EQ(ShadowVolumeProcessor::gridDims({256, 128, 64}, 64), glm::ivec3(64, 32, 16));
    EXPECT_EQ(ShadowVolumeProcessor::gridDims({181, 217, 181}, 100), glm::ivec3(83, 100, 83));
    EXPECT_EQ(ShadowVolumeProcessor::gridDims({512, 2, 2}, 8), glm::ivec3(8, 1, 1));
}

// A technique whose inport is empty, or shadows without shading, is a clear error.
TEST(ShadowRaysTest, MissingInputsAndUnshadedShadowsAreErrors) {
    ShadowScene s(8, {8, 8});
    s.setShadows("shadowVolume");
    auto rep = s.ev->evaluate();
    ASSERT_FALSE(rep.ok());
    EXPECT_NE(rep.errors.front().find("shadowVolume inport has no data"), std::string::npos)
        << rep.errors.front();
    s.rc->property("shading")->fromString("none");
    s.setShadows("alphaRays");
    rep = s.ev->evaluate();
    ASSERT_FALSE(rep.ok());
    EXPECT_NE(rep.errors.front().find("need shading 'phong'"), std::string::npos) << rep.errors.front();
}

// A shadow map made for another light than the one shading would shadow the wrong places.
TEST(ShadowMapTest, AMapForAnotherLightIsRefused) {
    ShadowScene s(8, {8, 8});
    auto& mapper = add<ShadowMapper>(*s.net, "mapper");
    s.net->connect(*s.net->processor("source")->outport("volume"), mapper.volume);
    s.net->connect(s.tf->tf, mapper.tf);
    s.net->connect(mapper.shadowMap, s.rc->shadowMap);
    s.setShadows("shadowMap");
    auto rep = s.ev->evaluate();
    ASSERT_FALSE(rep.ok());
    EXPECT_NE(rep.errors.front().find("link the ShadowMapper's light with the raycaster's"),
              std::string::npos)
        << rep.errors.front();
    mapper.light.setFrom(s.rc->light);
    EXPECT_TRUE(s.ev->evaluate().ok());
}

// Alpha shadow rays converge as their step shrinks. Measured RMSE 0.033, 0.0067, 0.0025 at
// 0.25, 1 and 4 samples per voxel.
TEST(ShadowRaysTest, AlphaRaysConvergeWithTheirStep) {
    ShadowScene s;
    double previous = 1.0;
    for (const char* rate : {"0.25", "1", "4"}) {
        s.rc->property("shadowSamplingRate")->fromString(rate);
        s.setShadows("alphaRays");
        ImageMetrics m = s.difference((std::string("alpha rays at ") + rate).c_str());
        EXPECT_LT(m.rmse, previous) << rate;
        previous = m.rmse;
    }
}

// The deep shadow map's lookup filter: nearest is close to bilinear against the reference
// (measured RMSE 0.0077 and 0.0080 at 128^2, bound 0.01), and switching it re-uses the
// computed map.
TEST(DeepShadowLookupTest, NearestAndBilinearBothMatchAndSwitchingReusesTheMap) {
    ShadowScene s;
    auto& dsm = s.addShadowProcessor<DeepShadowMapper>("dsm", "deepShadowMap");
    dsm.resolution.set(128);
    dsm.samplingRate.set(4.0f);
    s.setShadows("deepShadowMap");
    ImageMetrics bilinear = s.difference("deep shadow map, bilinear");
    dsm.filter.set("nearest");
    auto rep = s.ev->evaluate();
    ASSERT_TRUE(rep.ok());
    EXPECT_EQ(rep.find("dsm")->stats.at("computed"), 0.0);
    ImageMetrics nearest = compareImages(s.gpu->image, s.cpu->image);
    std::printf("  nearest: rmse %.3g\n", nearest.rmse);
    EXPECT_LT(bilinear.rmse, 0.015);
    EXPECT_LT(nearest.rmse, 0.015);
    dsm.errorBound.set(0.001f);
    rep = s.ev->evaluate();
    ASSERT_TRUE(rep.ok());
    EXPECT_EQ(rep.find("dsm")->stats.at("computed"), 1.0);
}

// A network without shadows compiles no shadow code: the linker keeps only the uniforms the
// code uses, and each technique's own uniforms exist exactly when it is chosen.
TEST(ShadowRaysTest, ShadowsOffCompileNoShadowCode) {
    auto gl = GLContext::create(GLBackend::OSMesa);
    ShaderManager shaders;
    Raycaster rc;
    rc.shading.set("phong");
    auto program = [&] {
        auto defines = rc.shaderDefines();
        // What the Raycaster adds with a shadow map's data (definesFor).
        if (rc.shadows.get() == "shadowMap") defines["SHADOW_FILTER_RADIUS"] = "1";
        return shaders.program({"fullscreen.vert", "raycaster.frag", "", defines});
    };
    EXPECT_EQ(rc.shaderDefines().count("SHADOW_MODE"), 0u);
    auto off = program();
    for (const char* u : {"shadowLight", "shadowRate", "shadowBias", "lightProjection",
                          "shadowMapDepth", "deepShadowLayers", "shadowVolumeOffset"})
        EXPECT_EQ(off->uniformLocation(u), -1) << u;
    struct Mode {
        const char* name;
        const char* own;
    };
    for (const Mode& m : {Mode{"opaqueRays", "shadowThreshold"}, Mode{"alphaRays", "shadowRate"},
                          Mode{"shadowMap", "shadowMapDepth"},
                          Mode{"deepShadowMap", "deepShadowLayers"},
                          Mode{"shadowVolume", "shadowVolumeOffset"}}) {
        rc.shadows.set(m.name);
        EXPECT_NE(program()->uniformLocation(m.own), -1) << m.name;
    }
    shaders.clear();
}
