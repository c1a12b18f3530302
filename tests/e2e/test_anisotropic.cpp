// The anisotropic plugin (modules/anisotropic): the CPU reference of Kajiya-Kay strand lighting
// against closed forms, and the AnisotropicRaycaster, loaded at run time like any plugin,
// against that reference and against the built-in Raycaster.
#include <gtest/gtest.h>

#include <cmath>

#include "core/image/imageio.h"
#include "core/plugin.h"
#include "modules/anisotropic/kajiyakay.h"
#include "tests/e2e/cli.h"
#include "tests/e2e/testscene.h"

using namespace lucent;
using namespace lucent::test;
using namespace lucent::anisotropic;

namespace {

/// The plugin, loaded once per process from the build tree's plugin folder. Never unloaded:
/// processors created from it hold its code.
struct LoadedPlugin {
    ProcessorRegistry registry;
    PluginManager manager{registry};
    PluginRecord record;
    LoadedPlugin() {
        record = manager.load(std::filesystem::path(LUCENT_BINARY_DIR "/modules") /
                              "lucent-anisotropic.so");
    }
};

LoadedPlugin& plugin() {
    static LoadedPlugin p;
    return p;
}

void set(Processor& p, const std::string& id, const std::string& value) {
    Property* prop = p.property(id);
    ASSERT_NE(prop, nullptr) << id;
    prop->fromString(value);
}

/// A Scene (built-in Raycaster included) plus an AnisotropicRaycaster on the same volume,
/// transfer function and entry/exit points, its camera linked to theirs, and its own grab.
struct AnisotropicScene : Scene {
    Processor* an = nullptr;
    ImageGrab* anGrab = nullptr;

    explicit AnisotropicScene(std::unique_ptr<Processor> src) : Scene(std::move(src)) {
        LoadedPlugin& p = plugin();
        EXPECT_TRUE(p.record.loaded) << p.record.error;
        for (const auto& dir : p.record.shaderPaths) shaders.addSearchPath(dir);
        an = &net->addProcessor(p.registry.create("AnisotropicRaycaster"), "anisotropic");
        anGrab = &add<ImageGrab>(*net, "anGrab");
        net->connect(*source->outport("volume"), *an->inport("volume"));
        net->connect(tf->tf, *an->inport("tf"));
        net->connect(eep->entry, *an->inport("entry"));
        net->connect(eep->exit, *an->inport("exit"));
        net->connect(*an->outport("image"), anGrab->in);
        net->link(eep->camera, *an->property("camera"));
    }
    /// Sets a property on both raycasters.
    void setBoth(const std::string& id, const std::string& value) {
        set(*an, id, value);
        set(*rc, id, value);
    }
};

/// Values rise along +z: every estimator gives a gradient along z, whatever the rounding.
std::unique_ptr<VolumeFeed> rampZ(int n) {
    auto feed = std::make_unique<VolumeFeed>();
    feed->volume = std::make_shared<Volume>(glm::ivec3(n), VoxelType::UInt8);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) feed->volume->setVoxel(i, j, k, (k + 0.5) / n * 255.0);
    return feed;
}

/// An opaque iso-layer of constant color (1, 0.5, 0.25) facing +z: every sample that
/// contributes is shaded with N = (0, 0, 1), so the centre pixel is exactly one shaded color.
void opaqueLayer(AnisotropicScene& s) {
    s.tf->keys.fromString("0 1 0.5 0.25 1; 0.6 1 0.5 0.25 1; 0.6001 1 0.5 0.25 0; 1 1 0.5 0.25 0");
    s.setBoth("ertThreshold", "1");
}

constexpr double kDegrees = 3.14159265358979323846 / 180.0;

}  // namespace

// ---- CPU reference against closed forms -------------------------------------------------

TEST(AnisotropicReferenceTest, PerpendicularStrandGivesFullDiffuseAndSpecular) {
    // T ⟂ L and T ⟂ V: sin(T,L) = sin(T,V) = 1, (T.L)(T.V) = 0, so diffuse = kd c Id and
    // specular = ks Is for every exponent.
    KajiyaKayMaterial m{0.3, 0.7, 0.4, 37.0};
    Light light;
    light.ambient = {0.2f, 0.2f, 0.2f};
    light.diffuse = {0.5f, 0.25f, 1.0f};
    light.specular = {0.3f, 0.6f, 0.9f};
    const glm::dvec3 c(1.0, 0.5, 0.25), t(1, 0, 0), l(0, 0.6, 0.8), v(0, -0.8, 0.6);
    KajiyaKayFactors f = kajiyaKayFactors(t, l, v, m.shininess);
    EXPECT_DOUBLE_EQ(f.diffuse, 1.0);
    EXPECT_DOUBLE_EQ(f.specular, 1.0);
    glm::dvec3 got = kajiyaKay(m, light, c, t, l, v);
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(got[i], m.ka * c[i] * light.ambient[i] + m.kd * c[i] * light.diffuse[i] +
                                m.ks * light.specular[i], 1e-15) << i;
    // Attenuation scales the lit part only.
    glm::dvec3 half = kajiyaKay(m, light, c, t, l, v, 0.5);
    EXPECT_NEAR(half.g, m.ka * c.g * light.ambient.g +
                            0.5 * (m.kd * c.g * light.diffuse.g + m.ks * light.specular.g),
                1e-15);
}

TEST(AnisotropicReferenceTest, StrandAlongTheLightHasNoDiffuse) {
    const glm::dvec3 t(0, 0, 1), l(0, 0, 1);
    // T ∥ L: sin(T,L) = 0. The highlight is the mirror direction V = -T only: the cone of
    // mirror directions collapses to -T.
    EXPECT_DOUBLE_EQ(kajiyaKayFactors(t, l, {1, 0, 0}, 20).diffuse, 0.0);
    EXPECT_DOUBLE_EQ(kajiyaKayFactors(t, l, {1, 0, 0}, 20).specular, 0.0);
    EXPECT_DOUBLE_EQ(kajiyaKayFactors(t, l, {0, 0, -1}, 20).specular, 1.0);
    // Behind the cone the cosine is negative: clamped to 0 before the power.
    EXPECT_DOUBLE_EQ(kajiyaKayFactors(t, l, {0, 0, 1}, 3).specular, 0.0);
    // x^0 = 1, also for x = 0.
    EXPECT_DOUBLE_EQ(kajiyaKayFactors(t, l, {1, 0, 0}, 0).specular, 1.0);
    // The general case: theta_L = 60 deg, theta_V = 45 deg from T:
    // cos(pi - 60 - 45 deg) = -cos(105 deg).
    glm::dvec3 l60(std::sin(60 * kDegrees), 0, std::cos(60 * kDegrees));
    glm::dvec3 v45(0, std::sin(45 * kDegrees), std::cos(45 * kDegrees));
    KajiyaKayFactors f = kajiyaKayFactors(t, l60, v45, 2);
    EXPECT_NEAR(f.diffuse, std::sin(60 * kDegrees), 1e-15);
    EXPECT_NEAR(f.specular, std::pow(-std::cos(105 * kDegrees), 2), 1e-15);
    // Dot products rounded beyond 1 must not produce NaN.
    f = kajiyaKayFactors(t, t * (1.0 + 1e-15), -t, 20);
    EXPECT_TRUE(std::isfinite(f.diffuse) && std::isfinite(f.specular));
}

TEST(AnisotropicReferenceTest, FiberTangentsAndTheirFallback) {
    const glm::dvec3 n = glm::normalize(glm::dvec3(0, 1, 1));
    // Axis: A projected onto the tangent plane, normalized.
    glm::dvec3 t = fiberTangent(FiberSource::Axis, {0, 0, 2}, n);
    EXPECT_NEAR(glm::length(t - glm::normalize(glm::dvec3(0, -1, 1))), 0.0, 1e-15);
    // Gradient tangent: N x A, perpendicular to both.
    t = fiberTangent(FiberSource::GradientTangent, {0, 0, 1}, n);
    EXPECT_NEAR(glm::length(t - glm::dvec3(1, 0, 0)), 0.0, 1e-15);
    // A ∥ N and A = 0 degenerate to the fixed tangent: unit length and perpendicular to N.
    for (FiberSource src : {FiberSource::Axis, FiberSource::GradientTangent})
        for (glm::dvec3 a : {n, -3.0 * n, glm::dvec3(0.0)}) {
            t = fiberTangent(src, a, n);
            EXPECT_NEAR(glm::length(t), 1.0, 1e-15);
            EXPECT_NEAR(glm::dot(t, n), 0.0, 1e-15);
            EXPECT_EQ(t, anyTangent(n));
        }
    EXPECT_EQ(anyTangent({0, 0, 1}), glm::dvec3(0, 1, 0));  // z x x
}

TEST(AnisotropicReferenceTest, BlendInterpolatesBlinnPhongAndKajiyaKay) {
    KajiyaKayMaterial m{0.5, 0.8, 0.6, 12.0};
    Light light;
    light.type = Light::Type::Point;
    light.position = {2.0f, 1.0f, 3.0f};
    light.attenuation = {1.0f, 0.2f, 0.05f};
    const glm::dvec3 c(0.9, 0.6, 0.3), x(0.1, -0.2, 0.3), v = glm::normalize(glm::dvec3(1, 1, 2));
    const glm::dvec3 n = glm::normalize(glm::dvec3(0.2, 0.3, 1.0)), axis(1, 0, 0);
    ReferencePhong phong{true, true, true, m.ka, m.kd, m.ks, m.shininess, light};
    glm::dvec3 bp = referenceBlinnPhong(phong, c, &n, x, v);
    glm::dvec3 l = glm::normalize(glm::dvec3(light.position) - x);
    glm::dvec3 kk = kajiyaKay(m, light, c, fiberTangent(FiberSource::Axis, axis, n), l, v,
                              referenceAttenuation(light, x));
    auto shade = [&](double b) {
        return anisotropicShade(m, light, c, &n, x, v, FiberSource::Axis, axis, b);
    };
    EXPECT_EQ(shade(0.0), bp);
    EXPECT_EQ(shade(1.0), kk);
    EXPECT_NEAR(glm::length(shade(0.25) - (0.75 * bp + 0.25 * kk)), 0.0, 1e-15);
    // Zero gradient: the ambient term only, whatever the blend.
    glm::dvec3 amb = anisotropicShade(m, light, c, nullptr, x, v, FiberSource::Axis, axis, 1.0);
    EXPECT_NEAR(glm::length(amb - m.ka * c * glm::dvec3(light.ambient)), 0.0, 1e-15);
}

// ---- The plugin on the GPU --------------------------------------------------------------

TEST(AnisotropicRaycasterTest, PluginLoadsAndRegistersTheProcessor) {
    LoadedPlugin& p = plugin();
    ASSERT_TRUE(p.record.loaded) << p.record.error;
    EXPECT_EQ(p.record.name, "anisotropic");
    const ProcessorFactory* f = p.registry.find("AnisotropicRaycaster");
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->info.category, "Rendering");
    EXPECT_NE(f->origin.find("lucent-anisotropic.so"), std::string::npos);
    EXPECT_FALSE(p.record.shaderPaths.empty());
    // The ids it shares with the Raycaster.
    auto an = p.registry.create("AnisotropicRaycaster");
    for (const char* id : {"samplingRate", "ertThreshold", "background", "camera", "light", "ka",
                           "kd", "ks", "shininess", "gradient", "gradientSource", "fiberSource",
                           "fiberAxis", "blend"})
        EXPECT_NE(an->property(id), nullptr) << id;
    for (const char* port : {"volume", "entry", "exit", "tf"})
        EXPECT_NE(an->inport(port), nullptr) << port;
    EXPECT_NE(an->outport("image"), nullptr);
}

// fiberAxis = x on a layer facing the camera, lit along the view: T.L = T.V = 0, so the pixel
// is ka c Ia + kd c Id + ks Is exactly, for every estimator and both fiber sources.
TEST(AnisotropicRaycasterTest, HeadOnStrandLightingIsExactForEveryGradientMethod) {
    AnisotropicScene s(rampZ(32));
    s.net->setImageSize({17, 17});
    s.eep->camera.fromString("eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=2.5");
    opaqueLayer(s);
    set(*s.an, "light", "type=directional;position=0 0 1;ambient=0.2 0.2 0.2;"
                        "diffuse=0.5 0.5 0.5;specular=0.3 0.3 0.3");
    set(*s.an, "blend", "1");
    const glm::vec3 expected(0.2f + 0.5f + 0.3f, 0.1f + 0.25f + 0.3f, 0.05f + 0.125f + 0.3f);
    KajiyaKayMaterial m;
    const Light light = lightFromString("type=directional;position=0 0 1;ambient=0.2 0.2 0.2;"
                                        "diffuse=0.5 0.5 0.5;specular=0.3 0.3 0.3");
    const glm::dvec3 n(0, 0, 1), c(1, 0.5, 0.25);
    glm::dvec3 cpu = anisotropicShade(m, light, c, &n, {0, 0, 0}, n, FiberSource::Axis, {1, 0, 0}, 1);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(cpu[i], expected[i], 1e-7);
    struct Config {
        const char* source;
        const char* axis;
    };
    // gradientTangent with A = y: T = N x y = -x, the same strand.
    for (Config cfg : {Config{"axis", "1 0 0"}, Config{"gradientTangent", "0 1 0"}}) {
        set(*s.an, "fiberSource", cfg.source);
        set(*s.an, "fiberAxis", cfg.axis);
        for (const char* method : {"forward", "backward", "central", "sobel", "filteredSobel"}) {
            set(*s.an, "gradient", method);
            s.run();
            ASSERT_FALSE(s.anGrab->image.pixels.empty()) << "the render failed";
            for (int ch = 0; ch < 3; ++ch)
                EXPECT_NEAR(s.anGrab->image.at(8, 8, ch), expected[ch], 2e-5)
                    << cfg.source << " " << method << " channel " << ch;
            EXPECT_NEAR(s.anGrab->image.at(8, 8, 3), 1.0f, 1e-6);
        }
    }
}

// A tilted light and a tilted view: T.L and T.V are non-zero, the Kajiya-Kay value is
// non-trivial, and the GPU matches the CPU formula, pure and blended with Blinn-Phong, and
// with a fiber axis along the normal (the fallback tangent).
TEST(AnisotropicRaycasterTest, TiltedLightAndViewMatchTheCpuFormula) {
    AnisotropicScene s(rampZ(32));
    s.net->setImageSize({17, 17});
    // Orthographic, 30 degrees off the z axis towards -x: V = (-sin 30, 0, cos 30).
    const double a = 30.0 * kDegrees;
    const glm::dvec3 v(-std::sin(a), 0.0, std::cos(a));
    s.eep->camera.fromString("eye=" + std::to_string(5 * v.x) + " 0 " + std::to_string(5 * v.z) +
                             ";center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=2.5");
    // The same V as the GPU gets: normalize(eye - center) of the float camera.
    const Camera cam = s.eep->camera.get();
    const glm::dvec3 vCam = glm::normalize(glm::dvec3(cam.eye) - glm::dvec3(cam.center));
    opaqueLayer(s);
    const std::string lightText = "type=directional;position=0.6 0 0.8;ambient=0.2 0.2 0.2;"
                                  "diffuse=0.5 0.5 0.5;specular=0.4 0.4 0.4";
    set(*s.an, "light", lightText);
    set(*s.an, "shininess", "10");
    set(*s.an, "ka", "0.9");
    set(*s.an, "kd", "0.8");
    set(*s.an, "ks", "0.7");
    const Light light = lightFromString(lightText);
    const KajiyaKayMaterial m{0.9f, 0.8f, 0.7f, 10.0};  // the float properties' values
    const glm::dvec3 n(0, 0, 1), c(1, 0.5, 0.25);

    struct Config {
        const char* source;
        glm::dvec3 axis;
        double blend;
    };
    for (Config cfg : {Config{"axis", {1, 0, 0}, 1.0}, Config{"axis", {1, 0, 0}, 0.5},
                       Config{"gradientTangent", {0, 1, 0}, 0.75},
                       Config{"axis", {0, 0, 1}, 1.0},  // A ∥ N: T = anyTangent(N) = y
                       Config{"axis", {0.6, 0.3, 0.2}, 1.0}}) {
        set(*s.an, "fiberSource", cfg.source);
        set(*s.an, "fiberAxis", std::to_string(cfg.axis.x) + " " + std::to_string(cfg.axis.y) +
                                    " " + std::to_string(cfg.axis.z));
        set(*s.an, "blend", std::to_string(cfg.blend));
        const FiberSource src =
            std::string(cfg.source) == "axis" ? FiberSource::Axis : FiberSource::GradientTangent;
        glm::dvec3 cpu = anisotropicShade(m, light, c, &n, {0, 0, 0}, vCam, src, cfg.axis, cfg.blend);
        s.run();
        for (int ch = 0; ch < 3; ++ch)
            EXPECT_NEAR(s.anGrab->image.at(8, 8, ch), cpu[ch], 2e-5)
                << cfg.source << " blend " << cfg.blend << " channel " << ch;
    }
    // The first configuration is far from the head-on value: T.L = 0.6, T.V = -0.5, so
    // diffuse is 0.8 of its maximum and the highlight cos = 0.8 cos30 + 0.6 sin30 = 0.9928.
    KajiyaKayFactors f = kajiyaKayFactors({1, 0, 0}, {0.6, 0, 0.8}, v, 10);
    EXPECT_NEAR(f.diffuse, 0.8, 1e-12);
    EXPECT_NEAR(f.specular, std::pow(0.8 * std::cos(a) + 0.6 * std::sin(a), 10), 1e-12);
}

TEST(AnisotropicRaycasterTest, ZeroGradientsShadeAmbientOnlyWithoutNaN) {
    AnisotropicScene s(constantVolume(16, 128));
    s.net->setImageSize({9, 9});
    s.eep->camera.fromString("eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=2.5");
    s.tf->keys.fromString("0 1 1 1 0.1; 1 1 1 1 0.1");
    set(*s.an, "ertThreshold", "1");
    set(*s.an, "blend", "1");
    set(*s.an, "shininess", "0");
    set(*s.an, "light", "ambient=0.25 0.5 1");
    const double alpha = 1.0 - std::pow(0.9, 16.0);
    for (const char* source : {"axis", "gradientTangent"})
        for (const char* axis : {"1 0 0", "0 0 0"})
            for (const char* method : {"central", "sobel"}) {
                set(*s.an, "fiberSource", source);
                set(*s.an, "fiberAxis", axis);
                set(*s.an, "gradient", method);
                s.run();
                EXPECT_NEAR(s.anGrab->image.at(4, 4, 0), alpha * 0.25, 2e-5) << source << method;
                EXPECT_NEAR(s.anGrab->image.at(4, 4, 2), alpha * 1.0, 2e-5) << source << method;
                for (float x : s.anGrab->image.pixels) ASSERT_TRUE(std::isfinite(x));
            }
}

// blend = 0 is the built-in Raycaster's Blinn-Phong image, with the same properties, on a
// curved surface under a point light with attenuation and a perspective camera.
TEST(AnisotropicRaycasterTest, BlendZeroEqualsTheRaycasterWithPhong) {
    AnisotropicScene s(generatedVolume("torus", 48));
    s.net->setImageSize({64, 64});
    s.eep->camera.fromString("eye=1.5 -3.5 2.5;center=0 0 0;up=0 0 1;fovy=35");
    s.tf->keys.fromString("0 0 0 0 0; 0.45 0 0 0 0; 0.55 0.9 0.6 0.3 0.7; 1 1 0.8 0.5 1");
    set(*s.rc, "shading", "phong");
    s.setBoth("samplingRate", "1.5");
    s.setBoth("ertThreshold", "0.95");
    s.setBoth("background", "0.1 0.1 0.15 1");
    s.setBoth("ka", "0.4");
    s.setBoth("kd", "0.9");
    s.setBoth("ks", "0.6");
    s.setBoth("shininess", "30");
    s.setBoth("light", "type=point;position=2 -2 3;ambient=0.3 0.3 0.3;diffuse=0.8 0.8 0.8;"
                       "specular=0.6 0.6 0.6;attenuation=1 0.05 0.01");
    set(*s.an, "fiberSource", "gradientTangent");
    set(*s.an, "fiberAxis", "0 0 1");
    auto rmse = [](const Image& a, const Image& b) {
        double sq = 0.0;
        for (std::size_t i = 0; i < a.pixels.size(); ++i) sq += std::pow(a.pixels[i] - b.pixels[i], 2.0);
        return std::sqrt(sq / double(a.pixels.size()));
    };
    for (const char* method : {"central", "sobel"})
        for (const char* gsrc : {"data", "alpha"}) {
            s.setBoth("gradient", method);
            s.setBoth("gradientSource", gsrc);
            set(*s.an, "blend", "0");
            s.run();
            ASSERT_EQ(s.anGrab->image.pixels.size(), s.grab->image.pixels.size());
            EXPECT_LT(rmse(s.anGrab->image, s.grab->image), 1e-5) << method << " " << gsrc;
            // The strands really change the image (the shader hook is live).
            set(*s.an, "blend", "1");
            s.run();
            EXPECT_GT(rmse(s.anGrab->image, s.grab->image), 0.01) << method << " " << gsrc;
            for (float x : s.anGrab->image.pixels) ASSERT_TRUE(std::isfinite(x));
        }
}

// networks/anisotropic.xml through the CLI, which finds the plugin in the build tree by itself.
TEST(AnisotropicNetworkTest, RendersStrandHighlightsThatBlinnPhongLacks) {
    auto dir = freshDir("anisotropic");
    auto r = runLucent("run " + network("anisotropic.xml") + " --output " + quoted(dir) +
                       " --size 128x128");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
    Image strands = readImage(dir / "anisotropic.png");
    r = runLucent("run " + network("anisotropic.xml") + " --output " + quoted(dir) +
                  " --size 128x128 --set raycaster.blend=0");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    Image phong = readImage(dir / "anisotropic.png");
    std::filesystem::remove_all(dir);
    ASSERT_EQ(strands.width, 128);
    // The background of the network, exactly (8-bit), in a corner.
    EXPECT_NEAR(strands.at(0, 0, 0), 0.08f, 0.5f / 255);
    EXPECT_NEAR(strands.at(0, 0, 2), 0.12f, 0.5f / 255);
    // The torus covers the centre of its near side with a warm color (red above blue), and
    // the strand lighting changes the image visibly.
    EXPECT_GT(strands.at(64, 40, 0), strands.at(64, 40, 2) + 0.1f);
    double sq = 0.0;
    for (std::size_t i = 0; i < strands.pixels.size(); ++i)
        sq += std::pow(strands.pixels[i] - phong.pixels[i], 2.0);
    EXPECT_GT(std::sqrt(sq / double(strands.pixels.size())), 0.02);
}
