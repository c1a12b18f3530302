// Blinn-Phong and the gradient estimators on the GPU, against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "core/gl/gltexture.h"
#include "core/image/metrics.h"
#include "core/io/volumeio.h"
#include "core/reference/gradienterror.h"
#include "core/scene.h"
#include "core/shadinguniforms.h"
#include "processors/gradientprecompute.h"
#include "tests/e2e/testscene.h"

using namespace lucent;
using namespace lucent::test;

namespace {

/// Values rise along +z: every estimator gives a gradient along z, whatever the rounding.
std::unique_ptr<VolumeFeed> rampZ(int n) {
    auto feed = std::make_unique<VolumeFeed>();
    feed->volume = std::make_shared<Volume>(glm::ivec3(n), VoxelType::UInt8);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) feed->volume->setVoxel(i, j, k, (k + 0.5) / n * 255.0);
    return feed;
}

void lookDownZ(Scene& s) {
    s.eep->camera.fromString("eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=2.5");
}

}  // namespace

// An opaque iso-layer facing the camera, lit by a directional light from the camera:
// N.L = N.H = 1, so the pixel is ka c Ia + kd c Id + ks Is exactly, for every estimator.
TEST(ShadingTest, HeadOnBlinnPhongIsExactForEveryGradientMethod) {
    Scene s(rampZ(32));
    s.net->setImageSize({17, 17});
    lookDownZ(s);
    // The color stays constant across the opacity edge: a sample that lands in the edge
    // composites the same color, so the pixel is exactly the shaded color.
    s.tf->keys.fromString("0 1 0.5 0.25 1; 0.6 1 0.5 0.25 1; 0.6001 1 0.5 0.25 0; 1 1 0.5 0.25 0");
    s.rc->ertThreshold.set(1.0f);
    s.rc->shading.set("phong");
    s.rc->light.fromString("type=directional;position=0 0 1;ambient=0.2 0.2 0.2;"
                           "diffuse=0.5 0.5 0.5;specular=0.3 0.3 0.3");
    const glm::vec3 expected(0.2f + 0.5f + 0.3f, 0.1f + 0.25f + 0.3f, 0.05f + 0.125f + 0.3f);
    for (const char* m : {"forward", "backward", "central", "sobel", "filteredSobel"}) {
        s.rc->gradient.set(m);
        s.run();
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(s.grab->image.at(8, 8, c), expected[c], 2e-5) << m << " channel " << c;
    }
    // Switching terms off compiles them out and removes exactly their share.
    s.rc->specular.set(false);
    s.run();
    EXPECT_NEAR(s.grab->image.at(8, 8, 0), 0.7f, 2e-5);
    s.rc->specular.set(true);
    s.rc->ks.set(0.0f);
    EXPECT_EQ(s.rc->shaderDefines().at("SHADE_SPECULAR"), "0");
    s.run();
    EXPECT_NEAR(s.grab->image.at(8, 8, 1), 0.35f, 2e-5);
}

TEST(ShadingTest, ZeroGradientsShadeAmbientOnlyWithoutNaN) {
    Scene s(constantVolume(16, 128));
    s.net->setImageSize({9, 9});
    lookDownZ(s);
    s.tf->keys.fromString("0 1 1 1 0.1; 1 1 1 1 0.1");
    s.rc->ertThreshold.set(1.0f);
    s.rc->shading.set("phong");
    s.rc->shininess.set(0.0f);
    s.rc->light.fromString("ambient=0.25 0.5 1");
    for (const char* m : {"central", "sobel"}) {
        s.rc->gradient.set(m);
        s.run();
        const double a = 1.0 - std::pow(0.9, 16.0);
        EXPECT_NEAR(s.grab->image.at(4, 4, 0), a * 0.25, 2e-5) << m;
        EXPECT_NEAR(s.grab->image.at(4, 4, 2), a * 1.0, 2e-5) << m;
        for (float v : s.grab->image.pixels) ASSERT_TRUE(std::isfinite(v));
    }
}

TEST(ShadingTest, UnshadedNetworksCompileNoGradientCode) {
    auto gl = GLContext::create(GLBackend::OSMesa);
    ShaderManager shaders;
    Raycaster rc;
    // Unshaded, the only feature is empty-space skipping (on by default).
    EXPECT_EQ(rc.shaderDefines(), (std::map<std::string, std::string>{{"SKIP_EMPTY", "1"}}));
    // The linker keeps only uniforms the code uses: voxelStep (gradients) and diffuseTerm
    // (shading: kd times the light's diffuse color) exist exactly when shading is on.
    auto unshaded = shaders.program({"fullscreen.vert", "raycaster.frag", "", rc.shaderDefines()});
    EXPECT_EQ(unshaded->uniformLocation("voxelStep"), -1);
    EXPECT_EQ(unshaded->uniformLocation("diffuseTerm"), -1);
    rc.shading.set("phong");
    auto shaded = shaders.program({"fullscreen.vert", "raycaster.frag", "", rc.shaderDefines()});
    EXPECT_NE(shaded->uniformLocation("voxelStep"), -1);
    EXPECT_NE(shaded->uniformLocation("diffuseTerm"), -1);
    // The samples read ka lightAmbient etc. multiplied on the CPU, not the factors.
    EXPECT_EQ(shaded->uniformLocation("lightDiffuse"), -1);
    EXPECT_EQ(shaded->uniformLocation("kd"), -1);
    rc.specular.set(false);
    auto noSpecular = shaders.program({"fullscreen.vert", "raycaster.frag", "", rc.shaderDefines()});
    EXPECT_EQ(noSpecular->uniformLocation("specularTerm"), -1);
    EXPECT_NE(shaded->uniformLocation("specularTerm"), -1);
    rc.gradient.set("precomputed");
    auto d = rc.shaderDefines();
    EXPECT_EQ(d.at("GRADIENT_PRECOMPUTED"), "1");
    EXPECT_EQ(d.count("GRADIENT_METHOD"), 0u);
    shaders.clear();
}

namespace {

/// Marschner-Lobb 24^3 at 48x48, Phong, with a GradientPrecompute "gradients" feeding the
/// raycaster's gradients inport.
struct PrecomputedScene {
    Scene s;
    GradientPrecompute& pre;
    PrecomputedScene() : s(mlSource()), pre(add<GradientPrecompute>(*s.net, "gradients")) {
        s.net->setImageSize({48, 48});
        s.net->connect(*s.source->outport("volume"), pre.volume);
        s.net->connect(pre.gradients, s.rc->gradients);
        s.tf->keys.fromString("0 0 0 0 0; 0.4 0 0 0 0; 0.5 0.9 0.7 0.3 0.8; 1 0.9 0.7 0.3 1");
        s.rc->shading.set("phong");
    }
    static std::unique_ptr<VolumeSource> mlSource() {
        auto src = std::make_unique<VolumeSource>();
        src->generator.set("marschner-lobb");
        src->size.set(24);
        return src;
    }
};

}  // namespace

// The compact formats (4 bytes per voxel: the direction scaled by the square root of the
// length, RGBA8_SNORM or, offset binary with the 8-bit value beside it, RGBA8) shade nearly
// like float32 gradients. Their 8-bit normals turn by up to half a degree, which the specular
// lobe (shininess 20, ks 1) magnifies: measured RMSE 0.019 (snorm8) and 0.020 (unorm8),
// bound 0.04 (docs/performance.md). unorm8 carries an 8-bit volume's value exactly, and a
// voxel with no gradient is exactly 128 (the decoded zero).
TEST(ShadingTest, PackedGradientsShadeLikeFloatOnes) {
    PrecomputedScene ps;
    Scene& s = ps.s;
    GradientPrecompute& pre = ps.pre;
    s.rc->gradient.set("precomputed");
    pre.method.set("central");
    pre.format.set("float32");
    s.run();
    Image reference = s.grab->image;
    const std::vector<float> exact = pre.gradients.data()->texture->readFloats(4);
    for (const char* format : {"snorm8", "unorm8"}) {
        pre.format.set(format);
        s.run();
        double sq = 0.0;
        for (std::size_t i = 0; i < reference.pixels.size(); ++i) {
            ASSERT_TRUE(std::isfinite(s.grab->image.pixels[i]));
            sq += std::pow(reference.pixels[i] - s.grab->image.pixels[i], 2.0);
        }
        double rmse = std::sqrt(sq / double(reference.pixels.size()));
        std::printf("  %s against float32: rmse %.3g\n", format, rmse);
        EXPECT_LT(rmse, 0.04) << format;
        EXPECT_GT(rmse, 0.0) << format;  // it is another encoding, really used
        const GradientVolume& g = *pre.gradients.data();
        EXPECT_TRUE(g.packed) << format;
        const bool unorm = std::string(format) == "unorm8";
        EXPECT_EQ(g.offsetBinary, unorm);
        EXPECT_EQ(g.carriesValue, unorm) << "the 8-bit volume's value, where w is free";
        if (!unorm) continue;
        EXPECT_EQ(g.texture->internalFormat(), GLenum(GL_RGBA8));
        const std::vector<float> texels = g.texture->readFloats(4);
        ASSERT_EQ(texels.size(), exact.size());
        for (std::size_t v = 0; v < texels.size(); v += 4)  // float32's w: the same value
            ASSERT_EQ(std::lround(texels[v + 3] * 255.0f), std::lround(exact[v + 3] * 255.0f)) << v / 4;
    }
    // A binary volume: its plateaus have no gradient, which unorm8 stores as 128 exactly.
    auto& src = static_cast<VolumeSource&>(*s.source);
    src.generator.set("cube-in-cube");
    pre.format.set("float32");
    s.run();
    const std::vector<float> flat = pre.gradients.data()->texture->readFloats(4);
    pre.format.set("unorm8");
    s.run();
    const std::vector<float> texels = pre.gradients.data()->texture->readFloats(4);
    ASSERT_EQ(texels.size(), flat.size());
    int zeros = 0;
    for (std::size_t v = 0; v < texels.size(); v += 4) {
        if (flat[v] != 0.0f || flat[v + 1] != 0.0f || flat[v + 2] != 0.0f) continue;
        ++zeros;
        for (int c = 0; c < 3; ++c) ASSERT_EQ(std::lround(texels[v + c] * 255.0f), 128) << v / 4;
    }
    EXPECT_GT(zeros, 0);
    for (float p : s.grab->image.pixels) ASSERT_TRUE(std::isfinite(p));
    src.voxelType.set("uint16");
    s.run();
    EXPECT_FALSE(pre.gradients.data()->carriesValue) << "8 bits do not hold a 16-bit value";
}

// The gradient texels' w is the volume's own value (float32, or float16 of an 8-bit volume):
// a shaded sample reads value and gradient with one fetch. w holds the voxels exactly
// (float32, unorm8 of an 8-bit volume) or to 2^-11 (float16: an eighth of an 8-bit step). A float volume gives the same
// image either way; an 8-bit one differs by llvmpipe's interpolation of R8 texels, coarser
// than that of float texels (measured RMSE 0.0024 on this scene). Toggling carryValue re-uses
// the texels.
TEST(ShadingTest, GradientTexelsCarryTheValueForOneFetchPerSample) {
    PrecomputedScene ps;
    Scene& s = ps.s;
    GradientPrecompute& pre = ps.pre;
    auto& src = static_cast<VolumeSource&>(*s.source);
    s.rc->gradient.set("precomputed");
    pre.method.set("central");
    auto rmseTo = [&](const Image& other) {
        double sq = 0.0;
        for (std::size_t i = 0; i < other.pixels.size(); ++i) {
            EXPECT_TRUE(std::isfinite(s.grab->image.pixels[i]));
            sq += std::pow(other.pixels[i] - s.grab->image.pixels[i], 2.0);
        }
        return std::sqrt(sq / double(other.pixels.size()));
    };
    struct Case {
        const char* voxelType;
        const char* format;
        double imageBound;  // one fetch against two
        double valueBound;  // w against the voxel's texture value
    };
    for (const Case& c : {Case{"float32", "float32", 1e-5, 1e-7}, Case{"uint8", "float32", 4e-3, 1e-7},
                          Case{"uint8", "float16", 4e-3, 5e-4}, Case{"uint8", "unorm8", 1e-6, 1e-7}}) {
        src.voxelType.set(c.voxelType);
        pre.format.set(c.format);
        pre.carryValue.set(false);
        EXPECT_EQ(s.run().find("gradients")->stats.at("computed"), 1.0) << "a new volume or format";
        EXPECT_FALSE(pre.gradients.data()->carriesValue);
        Image twoFetches = s.grab->image;
        const Texture3D* computedTexels = pre.gradients.data()->texture.get();
        pre.carryValue.set(true);
        // The same texels: only what the raycaster may read from them changed.
        EXPECT_EQ(s.run().find("gradients")->stats.at("computed"), 0.0) << c.voxelType << " " << c.format;
        EXPECT_EQ(pre.gradients.data()->texture.get(), computedTexels);
        ASSERT_TRUE(pre.gradients.data()->carriesValue) << c.voxelType << " " << c.format;
        double rmse = rmseTo(twoFetches);
        std::printf("  %s volume, %s gradients, one fetch against two: rmse %.3g\n", c.voxelType,
                    c.format, rmse);
        EXPECT_LT(rmse, c.imageBound) << c.voxelType << " " << c.format;

        const Volume& vol = *src.volume.data();
        auto texels = pre.gradients.data()->texture->readFloats(4);
        const glm::ivec3 d = vol.dims();
        const double scale = vol.type() == VoxelType::UInt8 ? 1.0 / 255.0 : 1.0;
        double worst = 0.0;
        for (int k = 0; k < d.z; ++k)
            for (int j = 0; j < d.y; ++j)
                for (int i = 0; i < d.x; ++i) {
                    std::size_t at = (std::size_t(k) * d.y + j) * d.x + i;
                    worst = std::max(worst, std::abs(texels[4 * at + 3] - vol.voxel(i, j, k) * scale));
                }
        EXPECT_LE(worst, c.valueBound) << c.voxelType << " " << c.format;
    }
    // A 16-bit volume's values need more than float16 holds: the volume is fetched too.
    src.voxelType.set("uint16");
    pre.format.set("float16");
    s.run();
    EXPECT_FALSE(pre.gradients.data()->carriesValue);
}

TEST(ShadingTest, PrecomputedGradientsMatchOnTheFlyAndAreReusedAcrossCameraMoves) {
    PrecomputedScene ps;
    Scene& s = ps.s;
    GradientPrecompute& pre = ps.pre;
    s.rc->ertThreshold.set(1.0f);
    pre.format.set("float32");
    pre.method.set("central");
    s.rc->gradient.set("central");
    auto rep = s.run();
    EXPECT_FALSE(rep.find("gradients")->ran) << "connected but unused: not evaluated";
    Image onTheFly = s.grab->image;
    s.rc->gradient.set("precomputed");
    rep = s.run();
    EXPECT_TRUE(rep.find("gradients")->ran) << "used now";
    s.rc->ks.set(0.5f);
    rep = s.run();
    EXPECT_FALSE(rep.find("gradients")->ran) << "a raycaster change must not recompute gradients";
    s.rc->ks.set(1.0f);
    rep = s.run();
    // Trilinear interpolation of per-voxel gradients is not the gradient at the sample, so the
    // images differ slightly; both are the same shading of nearly the same normals.
    double sq = 0.0;
    for (std::size_t i = 0; i < onTheFly.pixels.size(); ++i)
        sq += std::pow(onTheFly.pixels[i] - s.grab->image.pixels[i], 2.0);
    EXPECT_LT(std::sqrt(sq / double(onTheFly.pixels.size())), 0.03);

    Camera c = s.eep->camera.get();
    c.orbit(20.0f);
    s.eep->camera.set(c);
    rep = s.run();
    EXPECT_FALSE(rep.find("gradients")->ran) << "a camera move must not recompute gradients";
    s.rc->light.fromString("position=0 3 0");
    rep = s.run();
    EXPECT_FALSE(rep.find("gradients")->ran) << "nor must a light change";
    pre.method.set("sobel");
    rep = s.run();
    EXPECT_TRUE(rep.find("gradients")->ran);
}

// Mean angle between each estimator's gradient (computed on the GPU at voxel centres) and the
// analytic gradient of Marschner-Lobb: central and Sobel beat one-sided differences.
TEST(ShadingTest, GradientAngularErrorOnMarschnerLobb) {
    auto gl = GLContext::create(GLBackend::OSMesa);
    ShaderManager shaders;
    std::map<std::string, double> err;
    {
        Network net;
        auto& src = add<VolumeSource>(net, "source");
        src.generator.set("marschner-lobb");
        // 96^3 resolves Marschner-Lobb's rings with 8 voxels per period; much below that,
        // smoothing filters erase them and every estimator's direction is off.
        src.size.set(96);
        src.voxelType.set("float32");
        auto& pre = add<GradientPrecompute>(net, "gradients");
        pre.format.set("float32");
        net.connect(src.volume, pre.volume);
        Evaluator ev(net, gl.get(), &shaders);
        for (const char* m : {"forward", "backward", "central", "sobel", "filteredSobel"}) {
            pre.method.set(m);
            auto rep = ev.evaluate({&pre});
            ASSERT_TRUE(rep.ok()) << rep.errors.front();
            auto g = pre.gradients.data()->texture->readFloats(4);
            err[m] = compareWithAnalyticGradient("marschner-lobb", src.volume.data()->dims(), g, 4)
                         .meanDegrees;
        }
    }
    shaders.clear();
    for (auto& [m, e] : err) std::printf("mean angular error %-14s %.3f deg\n", m.c_str(), e);
    EXPECT_LT(err["central"], err["forward"]);
    EXPECT_LT(err["central"], err["backward"]);
    EXPECT_LT(err["sobel"], err["forward"]);
    EXPECT_LT(err["filteredSobel"], err["forward"]);
}

namespace {

std::unique_ptr<VolumeSource> sphereSource(int size) {
    auto src = std::make_unique<VolumeSource>();
    src->generator.set("sphere");
    src->size.set(size);
    return src;
}

/// The sphere's shell classified opaque from 0.5 on, Phong shaded, at 48x48.
void phongSphere(SideBySide& s) {
    s.net->setImageSize({48, 48});
    s.tf->keys.fromString("0 0 0 0 0; 0.4 0 0 0 0; 0.5 0.9 0.7 0.3 0.8; 1 0.9 0.7 0.3 1");
    s.rc->shading.set("phong");
}

}  // namespace

// lighting = distant: the light and the viewer at infinity, seen from the volume's centre.
// With a directional light and an orthographic camera that is no approximation: the image is
// the exact one. With a point light beside the volume and a perspective camera it is one:
// measured against the converged CPU reference (which lights every sample exactly) its error
// exceeds the exact shader's, within a stated bound (measured on a sphere: RMSE 0.018 against
// 0.00056; bound 0.03).
TEST(ShadingTest, DistantLightingIsExactForDistantLightAndViewerAndBoundedOtherwise) {
    SideBySide s(sphereSource(32));
    phongSphere(s);
    EXPECT_EQ(s.rc->shaderDefines().count("SHADE_DISTANT"), 0u);
    s.eep->camera.fromString("eye=1 2 4;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=2.5");
    s.rc->light.fromString("type=directional;position=1 2 3;ambient=0.2 0.2 0.2;"
                           "diffuse=0.7 0.7 0.7;specular=0.5 0.5 0.5");
    s.configureGpu();
    s.run();
    const Image exactFar = s.gpu->image;
    s.rc->lighting.set("distant");
    EXPECT_EQ(s.rc->shaderDefines().at("SHADE_DISTANT"), "1");
    s.run();
    ImageMetrics same = compareImages(s.gpu->image, exactFar);
    std::printf("  directional light, orthographic: distant against exact max %.3g\n", same.maxAbs);
    EXPECT_LT(same.maxAbs, 1e-5);

    s.eep->camera.fromString("eye=1.2 1.6 2.4;center=0 0 0;up=0 1 0;fovy=40");
    s.rc->light.fromString("type=point;position=1.6 0.4 1.4;ambient=0.2 0.2 0.2;"
                           "diffuse=0.7 0.7 0.7;specular=0.5 0.5 0.5;attenuation=0.5 0.3 0.1");
    s.rc->lighting.set("exact");
    s.configureGpu();
    s.run();
    const Image exactNear = s.gpu->image;
    const double exactError = compareImages(exactNear, s.cpu->image).rmse;
    s.rc->lighting.set("distant");
    s.run();
    const ImageMetrics distant = compareImages(s.gpu->image, s.cpu->image);
    std::printf("  point light, perspective: rmse against the reference exact %.3g, distant %.3g\n",
                exactError, distant.rmse);
    EXPECT_EQ(distant.nanPixels, 0u);
    EXPECT_GT(compareImages(s.gpu->image, exactNear).rmse, 1e-3) << "the approximation is in use";
    EXPECT_GT(distant.rmse, exactError);
    EXPECT_LT(distant.rmse, 0.03);
}

// A directional light too short to have a direction (|d| < 1e-12; the property only refuses
// exactly 0) lights every sample along its own normal, as the reference does. It is decided on
// the CPU (LIGHT_NO_DIRECTION), so that a light with a direction gets one light and half
// vector per ray without a per-sample fallback. Without the define the shader would light
// along (1, 0, 0).
TEST(ShadingTest, DirectionalLightWithoutDirectionLightsAlongTheNormal) {
    SideBySide s(sphereSource(32));
    phongSphere(s);
    s.eep->camera.fromString("eye=1.2 1.6 2.4;center=0 0 0;up=0 1 0;fovy=40");
    s.rc->light.fromString("type=directional;position=1 0 0;ambient=0.2 0.2 0.2;"
                           "diffuse=0.7 0.7 0.7;specular=0.5 0.5 0.5");
    EXPECT_EQ(s.rc->shaderDefines().count("LIGHT_NO_DIRECTION"), 0u);
    s.configureGpu();
    s.run();
    const Image alongX = s.gpu->image;
    const double alongXError = compareImages(alongX, s.cpu->image).rmse;
    s.rc->light.fromString("type=directional;position=1e-13 0 0;ambient=0.2 0.2 0.2;"
                           "diffuse=0.7 0.7 0.7;specular=0.5 0.5 0.5");
    EXPECT_EQ(s.rc->shaderDefines().count("LIGHT_NO_DIRECTION"), 1u);
    s.configureGpu();
    s.run();
    const ImageMetrics m = compareImages(s.gpu->image, s.cpu->image);
    std::printf("  no direction: rmse against the reference %.3g (along x %.3g), against along x %.3g\n",
                m.rmse, alongXError, compareImages(s.gpu->image, alongX).rmse);
    EXPECT_EQ(m.nanPixels, 0u);
    EXPECT_GT(compareImages(s.gpu->image, alongX).rmse, 0.02) << "lit along the normal, not along x";
    EXPECT_LT(m.rmse, 3.0 * alongXError + 1e-4);
}

// An integer shininess takes the specular power by squaring (SHININESS_BITS, the exponent's
// number of binary digits; its bits stay a uniform): the image is pow's but for float
// rounding, for two exponents of one program, and close to the reference. Shininesses that
// are not integers in [0, 1023] keep pow.
TEST(ShadingTest, IntegerShininessTakesTheSpecularPowerBySquaring) {
    SideBySide s(sphereSource(32));
    phongSphere(s);
    s.eep->camera.fromString("eye=1.2 1.6 2.4;center=0 0 0;up=0 1 0;fovy=40");
    s.rc->light.fromString("type=point;position=2 3 2;ambient=0.1 0.1 0.1;diffuse=0.5 0.5 0.5;"
                           "specular=0.9 0.9 0.9");
    s.rc->ks.set(1.0f);
    auto render = [&](float shininess, const char* bits) {
        s.rc->shininess.set(shininess);
        auto d = s.rc->shaderDefines();
        if (bits) {
            EXPECT_EQ(d.count("SHININESS_BITS"), 1u) << shininess;
            if (d.count("SHININESS_BITS")) EXPECT_EQ(d.at("SHININESS_BITS"), bits) << shininess;
        } else {
            EXPECT_EQ(d.count("SHININESS_BITS"), 0u) << shininess;
        }
        s.configureGpu();
        s.run();
        return s.gpu->image;
    };
    for (float n : {25.0f, 22.0f}) {
        const Image squared = render(n, "5");
        const Image pow = render(std::nextafter(n, 100.0f), nullptr);
        ImageMetrics m = compareImages(squared, pow);
        EXPECT_LT(m.maxAbs, 1e-3) << n;
        EXPECT_LT(compareImages(squared, s.cpu->image).rmse, 0.02) << n;
    }
    EXPECT_GT(compareImages(render(25.0f, "5"), render(22.0f, "5")).rmse, 1e-3)
        << "the bits are the exponent's";
    for (auto [n, bits] : std::initializer_list<std::pair<float, const char*>>{
             {0.0f, "0"}, {1.0f, "1"}, {2.0f, "2"}, {1000.0f, "10"}, {1023.0f, "10"},
             {1024.0f, nullptr}, {2.5f, nullptr}, {-1.0f, nullptr}, {NAN, nullptr}}) {
        std::map<std::string, std::string> d;
        addShininessDefine(d, n);
        if (bits) EXPECT_EQ(d.count("SHININESS_BITS") ? d.at("SHININESS_BITS") : "-", bits) << n;
        else EXPECT_EQ(d.count("SHININESS_BITS"), 0u) << n;
    }
    s.rc->shininess.set(25.0f);
    s.rc->ks.set(0.0f);  // no specular term: no exponent
    EXPECT_EQ(s.rc->shaderDefines().count("SHININESS_BITS"), 0u);
}

// Which point lights sit on no sample (LIGHT_OFF_SAMPLES: every sample's light and half
// vectors then come from its position before its fetch, lib/shading.glsl): those outside
// the volume's box by more than a thousandth of it. A light inside, on a face or within the
// margin takes the path that lights a sample on the light along its normal
// (StabilityTest.LightInsideTheVolumeAndOnASample renders it).
TEST(ShadingTest, OnlyPointLightsOutsideTheBoxSitOnNoSample) {
    // A box of unequal sides, so that its texture space is no scaled copy of the world's.
    const glm::mat4 toWorld = volumeTextureToWorld(*generateVolume("sphere", {16, 24, 8}));
    auto light = [](const char* type, glm::vec3 worldPosition) {
        Light l;
        l.type = std::string(type) == "point" ? Light::Type::Point : Light::Type::Directional;
        l.position = worldPosition;
        return l;
    };
    auto world = [&](glm::vec3 t) { return glm::vec3(toWorld * glm::vec4(t, 1.0f)); };
    EXPECT_TRUE(lightOffSamples(light("point", {2.0f, 3.0f, 2.0f}), toWorld));
    EXPECT_TRUE(lightOffSamples(light("point", world({0.5f, 0.5f, 1.01f})), toWorld));
    EXPECT_TRUE(lightOffSamples(light("point", world({-0.01f, 0.5f, 0.5f})), toWorld));
    EXPECT_FALSE(lightOffSamples(light("point", world({0.5f, 0.5f, 0.5f})), toWorld));
    EXPECT_FALSE(lightOffSamples(light("point", world({0.5f, 0.5f, 1.0f})), toWorld)) << "on a face";
    EXPECT_FALSE(lightOffSamples(light("point", world({0.5f, 0.5f, 1.0005f})), toWorld))
        << "within the margin";
    EXPECT_FALSE(lightOffSamples(light("directional", {2.0f, 3.0f, 2.0f}), toWorld));
    EXPECT_FALSE(lightOffSamples(light("point", {2.0f, 3.0f, 2.0f}), glm::mat4(0.0f))) << "singular";
    EXPECT_FALSE(lightOffSamples(light("point", {NAN, 3.0f, 2.0f}), toWorld));
}

namespace {
/// A Raycaster that can take every sample's half vector after its normal, as where the light
/// may sit on a sample (maySit: LIGHT_OFF_SAMPLES 0), and tells the define its shader got.
class LightDefineProbe : public Raycaster {
public:
    explicit LightDefineProbe(bool maySit) : maySit_(maySit) {}
    std::map<std::string, std::string> shaderDefines() const override {
        auto d = Raycaster::shaderDefines();
        if (maySit_ && d.count("SHADING")) d["LIGHT_OFF_SAMPLES"] = "0";
        return d;
    }
    /// LIGHT_OFF_SAMPLES of the program for the current inputs ("" where not defined).
    std::string lightOffSamplesDefine() const {
        const auto d = definesFor(gatherInputs());
        return d.count("LIGHT_OFF_SAMPLES") ? d.at("LIGHT_OFF_SAMPLES") : "";
    }

private:
    bool maySit_;
};
}  // namespace

// With the light outside the box the Raycaster compiles LIGHT_OFF_SAMPLES in, and the half
// vectors computed before the fetch give the pixels of the path that takes them after the
// normal, to the bit: point lights near and far, attenuated or not, perspective and
// orthographic, and a light opposite the viewer (V + L near 0 for the samples in line).
TEST(ShadingTest, HalfVectorsBeforeTheFetchKeepThePixels) {
    const char* lights[] = {
        "type=point;position=2 3 2;ambient=0.2 0.2 0.2;diffuse=0.7 0.7 0.7;specular=0.5 0.5 0.5;attenuation=1 0 0",
        "type=point;position=0.2 -1.3 0.1;ambient=0.2 0.2 0.2;diffuse=0.7 0.7 0.7;specular=0.6 0.6 0.6;attenuation=1 0.3 0.2",
        "type=point;position=-1.2 -1.6 -2.4;ambient=0.2 0.2 0.2;diffuse=0.7 0.7 0.7;specular=0.6 0.6 0.6;attenuation=1 0 0"};
    const char* cameras[] = {"eye=1.2 1.6 2.4;center=0 0 0;up=0 1 0;fovy=40",
                             "eye=2 1 2.5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=1.6"};
    for (const char* light : lights) {
        for (const char* camera : cameras) {
            Image images[2];
            for (int k = 0; k < 2; ++k) {
                auto probe = std::make_unique<LightDefineProbe>(k == 1);
                LightDefineProbe* rc = probe.get();
                SideBySide s(sphereSource(32), std::move(probe));
                phongSphere(s);
                s.rc->shininess.set(20.0f);
                s.rc->light.fromString(light);
                s.eep->camera.fromString(camera);
                s.configureGpu();
                s.run();
                images[k] = s.gpu->image;
                EXPECT_EQ(rc->lightOffSamplesDefine(), k == 0 ? "1" : "0") << light;
            }
            EXPECT_EQ(compareImages(images[0], images[1]).maxAbs, 0.0) << light << ", " << camera;
            EXPECT_GT(compareImages(images[0], Image(images[0].width, images[0].height)).rmse, 0.01);
        }
    }
}

// A point light of attenuation (1, 0, 0) divides by 1 at every sample, so the Raycaster
// compiles the attenuation out (LIGHT_UNATTENUATED): the same pixels bit for bit as with an
// attenuation the define does not cover but that is 1 in float at these distances
// (1 + 1e-30 d^2), and a real attenuation still darkens the image.
TEST(ShadingTest, UnattenuatedPointLightCompilesTheAttenuationOut) {
    SideBySide s(sphereSource(32));
    phongSphere(s);
    s.eep->camera.fromString("eye=1.2 1.6 2.4;center=0 0 0;up=0 1 0;fovy=40");
    const std::string light = "type=point;position=2 3 2;ambient=0.2 0.2 0.2;diffuse=0.7 0.7 0.7;"
                              "specular=0.5 0.5 0.5;attenuation=";
    s.rc->light.fromString(light + "1 0 0");
    EXPECT_EQ(s.rc->shaderDefines().count("LIGHT_UNATTENUATED"), 1u);
    s.configureGpu();
    s.run();
    const Image compiledOut = s.gpu->image;
    EXPECT_LT(compareImages(compiledOut, s.cpu->image).rmse, 0.02);
    s.rc->light.fromString(light + "1 0 1e-30");
    EXPECT_EQ(s.rc->shaderDefines().count("LIGHT_UNATTENUATED"), 0u);
    s.configureGpu();
    s.run();
    EXPECT_EQ(compareImages(s.gpu->image, compiledOut).maxAbs, 0.0);
    s.rc->light.fromString(light + "1 0 0.5");
    s.configureGpu();
    s.run();
    EXPECT_GT(compareImages(s.gpu->image, compiledOut).rmse, 0.01) << "attenuated";
    // Directional lights are never attenuated: no define for them.
    s.rc->light.fromString("type=directional;position=2 3 2;attenuation=1 0 0");
    EXPECT_EQ(s.rc->shaderDefines().count("LIGHT_UNATTENUATED"), 0u);
}
