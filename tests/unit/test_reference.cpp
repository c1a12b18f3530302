// The CPU reference renderer against closed forms (docs/shading-model.md, docs/reference.md):
// Beer-Lambert, the background, degenerate rays, the camera inside the volume, gradients,
// Blinn-Phong and attenuation, thread independence, and the on-disk cache.
#include <gtest/gtest.h>

#include "tests/common/referencecacheenv.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "core/colorbleedingcluster.h"
#include "core/error.h"
#include "core/io/volumeio.h"
#include "core/reference/referencecache.h"
#include "core/reference/referencefield.h"
#include "core/reference/referencehash.h"
#include "core/reference/referencerenderer.h"
#include "core/reference/referenceshading.h"
#include "core/reference/referenceview.h"
#include "core/transferfunction.h"
#include "core/volume.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

[[maybe_unused]] auto* const kEnvironment =
    ::testing::AddGlobalTestEnvironment(new test::ReferenceCacheEnvironment("unit"));

std::shared_ptr<Volume> constantVolume(int n, std::uint8_t value) {
    auto v = std::make_shared<Volume>(glm::ivec3(n), VoxelType::UInt8);
    std::fill_n(v->as<std::uint8_t>(), v->voxelCount(), value);
    return v;
}

/// Float voxels with value a x + b y + c z (voxel indices): a linear field.
std::shared_ptr<Volume> rampVolume(glm::ivec3 dims, glm::dvec3 slope) {
    auto v = std::make_shared<Volume>(dims, VoxelType::Float32);
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) v->setVoxel(i, j, k, slope.x * i + slope.y * j + slope.z * k);
    return v;
}

Camera orthoCamera(float height = 2.5f) {
    return cameraFromString("eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=" +
                            std::to_string(height));
}

void expectAllFinite(const Image& img) {
    for (std::size_t i = 0; i < img.pixels.size(); ++i)
        ASSERT_TRUE(std::isfinite(img.pixels[i])) << "channel " << i;
}

const TransferFunction kFog = transferFunctionFromString("0 1 1 1 0.1; 1 1 1 1 0.1");

// A constant medium of opacity a per voxel: A = 1 - (1 - a)^L after L voxels, for any rate
// (opacity correction makes the product of the n steps exact).
TEST(ReferenceRenderer, ConstantMediumFollowsBeerLambert) {
    auto vol = constantVolume(16, 128);
    const double a = double(0.1f);
    const double expected = 1.0 - std::pow(1.0 - a, 16.0);
    for (double rate : {0.5, 1.0, 2.0, 7.0, 32.0, 100.0}) {
        ReferenceScene s{.volume = *vol, .tf = kFog, .camera = orthoCamera(), .size = {33, 33}};
        s.samplingRate = rate;
        glm::dvec4 c = renderReferencePixel(s, 16, 16);
        EXPECT_NEAR(c.r, expected, 1e-12) << "rate " << rate;
        EXPECT_EQ(c.a, 1.0);
        // Over a transparent background the alpha is the medium's own.
        s.background = {0.0, 0.0, 0.0, 0.0};
        EXPECT_NEAR(renderReferencePixel(s, 16, 16).a, expected, 1e-12) << "rate " << rate;
    }
}

TEST(ReferenceRenderer, EmptyTransferFunctionGivesTheBackgroundExactly) {
    auto vol = constantVolume(8, 200);
    TransferFunction empty = transferFunctionFromString("0 1 1 1 0; 1 1 1 1 0");
    ReferenceScene s{.volume = *vol, .tf = empty, .size = {12, 10}};
    s.background = glm::dvec4(glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
    Image img = renderReference(s);
    ASSERT_EQ(img.width, 12);
    ASSERT_EQ(img.height, 10);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 12; ++x) {
            ASSERT_EQ(img.at(x, y, 0), 0.25f);
            ASSERT_EQ(img.at(x, y, 1), 0.5f);
            ASSERT_EQ(img.at(x, y, 2), 0.75f);
            ASSERT_EQ(img.at(x, y, 3), 1.0f);
        }
    // A half-transparent background is premultiplied: C = b B, A = b.
    s.background = {0.5, 1.0, 0.25, 0.5};
    glm::dvec4 c = renderReferencePixel(s, 3, 3);
    EXPECT_EQ(c, glm::dvec4(0.25, 0.5, 0.125, 0.5));
}

// Orthographic rays exactly parallel to the faces, some of them grazing the box's faces and
// edges (6 px over 4 world units put pixel centres at x, y = +-1), at extreme rates and with
// shading: nothing may be NaN or Inf.
TEST(ReferenceRenderer, RaysAlongFacesAndEdgesStayFinite) {
    auto vol = generateVolume("sphere", glm::ivec3(8), VoxelType::UInt8);
    auto cube = constantVolume(4, 255);
    TransferFunction tf = transferFunctionFromString("0 0 0 0 0; 0.4 1 0.5 0 0.8; 1 1 1 1 1");
    const char* cameras[] = {
        "eye=0 0 5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=4",
        "eye=5 0 0;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=4",
        "eye=5 5 0;center=0 0 0;up=0 0 1;projection=orthographic;orthoHeight=4",
        "eye=1 1 5;center=1 1 0;up=0 1 0;fovy=30",
        "eye=3 3 3;center=0 0 0;up=0 1 0;fovy=60",
    };
    for (const Volume* v : {vol.get(), cube.get()})
        for (const char* cam : cameras)
            for (double rate : {1e-3, 1.0, 64.0})
                for (auto shading : {ReferenceShadingMode::None, ReferenceShadingMode::Phong}) {
                    ReferenceScene s{.volume = *v, .tf = tf, .camera = cameraFromString(cam), .size = {6, 6}};
                    s.samplingRate = rate;
                    s.shading = shading;
                    SCOPED_TRACE(std::string(cam) + " rate " + std::to_string(rate));
                    expectAllFinite(renderReference(s));
                }
    // The sample cap (2^20 per ray) at an absurd rate: one grazing ray.
    auto fog = constantVolume(4, 100);
    ReferenceScene huge{.volume = *fog, .tf = tf, .camera = cameraFromString(cameras[0]), .size = {1, 1}};
    huge.camera.orthoHeight = 2.0f;
    huge.samplingRate = 1e12;
    huge.shading = ReferenceShadingMode::Phong;
    glm::dvec4 c = renderReferencePixel(huge, 0, 0);
    EXPECT_GT(c.r, 0.0);
    expectAllFinite(renderReference(huge));
    // Slab clipping of rays with zero direction components.
    double s0, s1;
    EXPECT_TRUE(clipToUnitBox({0.0, 0.5, -1.0}, {0.0, 0.0, 1.0}, s0, s1));  // in the x = 0 face
    EXPECT_EQ(s0, 1.0);
    EXPECT_EQ(s1, 2.0);
    EXPECT_TRUE(clipToUnitBox({1.0, 1.0, -1.0}, {0.0, 0.0, 1.0}, s0, s1));  // along an edge
    EXPECT_FALSE(clipToUnitBox({1.5, 0.5, -1.0}, {0.0, 0.0, 1.0}, s0, s1));
    EXPECT_FALSE(clipToUnitBox({0.5, 0.5, 0.5}, {0.0, 0.0, 0.0}, s0, s1));
    EXPECT_EQ(referenceSampleCount(0.0, 32.0), 1);
    EXPECT_EQ(referenceSampleCount(1e9, 1e9), std::int64_t(1) << 20);
}

// From the centre of the volume, the centre ray crosses half of it, starting at the near
// plane (at 1e-4 of the far plane, which is 1.01 r beyond the centre): L = 8 (1 - near).
TEST(ReferenceRenderer, CameraInsideTheVolumeStartsRaysAtTheNearPlane) {
    auto vol = constantVolume(16, 128);
    ReferenceScene s{.volume = *vol, .tf = kFog,
                     .camera = cameraFromString("eye=0 0 0;center=0 0 -1;up=0 1 0;fovy=40"),
                     .size = {33, 33}};
    s.samplingRate = 8.0;
    double nearPlane = 1.01 * std::sqrt(3.0) * 1e-4;
    double expected = 1.0 - std::pow(1.0 - double(0.1f), 8.0 * (1.0 - nearPlane));
    EXPECT_NEAR(renderReferencePixel(s, 16, 16).r, expected, 1e-9);
    expectAllFinite(renderReference(s));
}

// A constant volume has a zero gradient everywhere: Phong leaves the ambient term,
// C = ka Ia (1 - (1 - a)^L) for a white medium.
TEST(ReferenceRenderer, ZeroGradientGetsAmbientOnly) {
    auto vol = constantVolume(16, 128);
    ReferenceScene s{.volume = *vol, .tf = kFog, .camera = orthoCamera(), .size = {33, 33}};
    s.shading = ReferenceShadingMode::Phong;
    s.phong.ka = 0.5;
    s.phong.light.ambient = glm::vec3(0.25f);
    s.samplingRate = 4.0;
    glm::dvec4 c = renderReferencePixel(s, 16, 16);
    double medium = 1.0 - std::pow(1.0 - double(0.1f), 16.0);
    EXPECT_NEAR(c.r, 0.5 * 0.25 * medium, 1e-12);
    EXPECT_NEAR(c.a, 1.0, 0.0);
    s.phong.ambient = false;
    EXPECT_EQ(renderReferencePixel(s, 16, 16).r, 0.0);
    expectAllFinite(renderReference(s));
}

TEST(ReferenceRenderer, ExtremeShininessStaysFinite) {
    auto vol = generateVolume("sphere", glm::ivec3(16), VoxelType::UInt8);
    TransferFunction tf = transferFunctionFromString("0 0 0 0 0; 0.45 0 0 0 0; 0.55 1 0.8 0.6 1; 1 1 1 1 1");
    for (double shininess : {0.0, 1e-3, 1.0, 1000.0}) {
        ReferenceScene s{.volume = *vol, .tf = tf, .size = {16, 16}};
        s.camera = cameraFromString("eye=0 0 3;center=0 0 0;up=0 1 0;fovy=40");
        s.shading = ReferenceShadingMode::Phong;
        s.phong.shininess = shininess;
        s.samplingRate = 4.0;
        expectAllFinite(renderReference(s));
    }
    // x^0 = 1 even where N . H <= 0: the specular term is ks Is everywhere.
    ReferencePhong m;
    m.ambient = m.diffuse = false;
    m.shininess = 0.0;
    m.light.type = Light::Type::Directional;
    m.light.position = {0.0f, 0.0f, -1.0f};  // behind the surface: N . L = -1, N . H = 0
    glm::dvec3 n(0.0, 0.0, 1.0);
    glm::dvec3 c = referenceBlinnPhong(m, glm::dvec3(1.0), &n, glm::dvec3(0.0), glm::dvec3(0.0, 0.0, 1.0));
    EXPECT_EQ(c, glm::dvec3(double(0.5f)));
    ReferenceScene bad{.volume = *vol, .tf = tf, .size = {4, 4}};
    bad.phong.shininess = -1.0;
    EXPECT_THROW(renderReference(bad), ValueError);
}

TEST(ReferenceRenderer, InvalidSettingsAreRefused) {
    auto vol = constantVolume(4, 1);
    for (double rate : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        ReferenceScene s{.volume = *vol, .tf = kFog, .size = {4, 4}};
        s.samplingRate = rate;
        EXPECT_THROW(renderReference(s), ValueError) << rate;
    }
    ReferenceScene s{.volume = *vol, .tf = kFog, .size = {0, 4}};
    EXPECT_THROW(renderReference(s), ValueError);
}

// Central differences of a trilinear field are exact for a linear one, and the alpha
// gradient of a TF with a(s) = s equals the data gradient (chain rule with slope 1).
TEST(ReferenceGradient, CentralDifferencesAreExactOnALinearRamp) {
    glm::ivec3 dims(8, 10, 12);
    glm::dvec3 slope(2.0, -3.0, 0.5);
    auto vol = rampVolume(dims, slope);
    ReferenceField field(*vol);
    ASSERT_FALSE(field.hasAnalyticGradient());
    glm::dvec2 r = vol->dataRange();
    glm::dvec3 exact = slope / (r.y - r.x);  // ds per voxel
    TransferFunction alphaIsS = transferFunctionFromString("0 1 1 1 0; 1 1 1 1 1");
    for (glm::dvec3 t : {glm::dvec3(0.5), glm::dvec3(0.3, 0.45, 0.6), glm::dvec3(0.21, 0.7, 0.33)}) {
        glm::dvec3 g = referenceGradient(field, alphaIsS, ReferenceGradientSource::Data, t);
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(g[a], exact[a], 1e-12) << a;
        glm::dvec3 ga = referenceGradient(field, alphaIsS, ReferenceGradientSource::Alpha, t);
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(ga[a], exact[a], 1e-12) << a;
    }
    // Trilinear reconstruction reproduces the linear field between voxel centres.
    glm::dvec3 t(0.3, 0.45, 0.6);
    glm::dvec3 u = t * glm::dvec3(dims) - 0.5;
    EXPECT_NEAR(field.value(t), glm::dot(slope, u), 1e-12);
}

// On a smooth procedural volume the analytic gradient (the field's own) and central
// differences of the sampled data agree closely away from the flat regions.
TEST(ReferenceGradient, AnalyticAgreesWithCentralOnTheSphere) {
    auto vol = generateVolume("sphere", glm::ivec3(48), VoxelType::Float32);
    ReferenceField field(*vol);
    ASSERT_TRUE(field.hasAnalyticGradient());
    TransferFunction tf = transferFunctionFromString("0 0 0 0 0; 1 1 1 1 1");
    for (glm::dvec3 dir : {glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 1), glm::dvec3(1, -1, 0.5)}) {
        glm::dvec3 t = 0.5 + 0.3 * glm::normalize(dir);  // the 0.5 iso surface
        glm::dvec3 ga = referenceGradient(field, tf, ReferenceGradientSource::Data, t);
        glm::dvec3 gc = referenceCentralGradient(field, tf, ReferenceGradientSource::Data, t);
        double cosAngle = glm::dot(ga, gc) / (glm::length(ga) * glm::length(gc));
        EXPECT_GT(cosAngle, std::cos(1.0 * 3.14159265358979 / 180.0)) << dir.x << dir.y << dir.z;
        EXPECT_NEAR(glm::length(ga), glm::length(gc), 0.02 * glm::length(ga));
    }
    // Central mode ignores the analytic gradient.
    glm::dvec3 t(0.7, 0.6, 0.45);
    EXPECT_EQ(referenceGradient(field, tf, ReferenceGradientSource::Data, t, ReferenceGradientMode::Central),
              referenceCentralGradient(field, tf, ReferenceGradientSource::Data, t));
    // Piecewise-constant shapes have no analytic gradient worth the name.
    EXPECT_FALSE(ReferenceField(*generateVolume("cube-in-cube", glm::ivec3(4))).hasAnalyticGradient());
    // Alpha slope: the segment starting at the last key <= s; 0 beyond the keys.
    TransferFunction ramp = transferFunctionFromString("0.2 0 0 0 0; 0.6 1 1 1 0.8; 1 1 1 1 0.8");
    EXPECT_NEAR(referenceAlphaSlope(ramp, 0.4), 2.0, 1e-6);
    EXPECT_EQ(referenceAlphaSlope(ramp, 0.1), 0.0);
    EXPECT_EQ(referenceAlphaSlope(ramp, 0.8), 0.0);
    EXPECT_EQ(referenceAlphaSlope(ramp, 1.5), 0.0);
}

TEST(ReferenceGradient, NonFiniteAndInt16MinVoxelsReadAsTheGpuSeesThem) {
    auto f = std::make_shared<Volume>(glm::ivec3(3, 1, 1), VoxelType::Float32);
    f->as<float>()[0] = std::numeric_limits<float>::quiet_NaN();
    f->as<float>()[1] = std::numeric_limits<float>::infinity();
    f->as<float>()[2] = 2.0f;
    ReferenceField ff(*f);
    EXPECT_EQ(ff.voxel(0, 0, 0), 0.0);
    EXPECT_EQ(ff.voxel(1, 0, 0), 0.0);
    EXPECT_EQ(ff.voxel(2, 0, 0), 2.0);
    EXPECT_EQ(ff.voxel(5, -3, 9), 2.0);  // clamped to the edge
    auto s = std::make_shared<Volume>(glm::ivec3(1), VoxelType::Int16);
    s->as<std::int16_t>()[0] = -32768;
    EXPECT_EQ(ReferenceField(*s).voxel(0, 0, 0), -32767.0);
    TransferFunction tf = transferFunctionFromString("0 1 0 0 0.5; 1 0 1 0 0.5");
    ReferenceScene scene{.volume = *f, .tf = tf, .size = {8, 8}};
    scene.shading = ReferenceShadingMode::Phong;
    expectAllFinite(renderReference(scene));
}

// An opaque medium whose data rises along +z, seen head-on along -z and lit from the camera
// side: the first sample is all there is (a' = 1), N = L = H = +z, so
// C = ka c Ia + att (kd c Id + ks Is), att = 1 / (k_c + k_l d + k_q d^2) with d the distance
// from the first sample (world z = 1 - 1/n) to the light at z = 3.
TEST(ReferenceShading, OpaqueSlabLitHeadOnMatchesTheClosedForm) {
    auto vol = rampVolume(glm::ivec3(8), {0.0, 0.0, 1.0});
    TransferFunction tf = transferFunctionFromString("0 0.8 0.6 0.4 1; 1 0.8 0.6 0.4 1");
    glm::dvec3 c(double(0.8f), double(0.6f), double(0.4f));
    for (auto type : {Light::Type::Point, Light::Type::Directional}) {
        ReferenceScene s{.volume = *vol, .tf = tf, .camera = orthoCamera(), .size = {33, 33}};
        s.shading = ReferenceShadingMode::Phong;
        s.phong.ka = 0.5;
        s.phong.kd = 0.7;
        s.phong.ks = 0.9;
        s.phong.shininess = 20.0;
        s.samplingRate = 4.0;
        s.phong.light.type = type;
        s.phong.light.position = type == Light::Type::Point ? glm::vec3(0.0f, 0.0f, 3.0f) : glm::vec3(0.0f, 0.0f, 2.0f);
        s.phong.light.attenuation = {1.0f, 0.5f, 0.25f};
        glm::dvec3 ia(s.phong.light.ambient), id(s.phong.light.diffuse), is(s.phong.light.specular);
        double n = 8.0 * 4.0;
        double d = 3.0 - (1.0 - 1.0 / n);
        double att = type == Light::Type::Point ? 1.0 / (1.0 + 0.5 * d + 0.25 * d * d) : 1.0;
        glm::dvec3 expected = 0.5 * c * ia + att * (0.7 * c * id + 0.9 * is);
        glm::dvec4 got = renderReferencePixel(s, 16, 16);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], expected[k], 1e-12) << k;
        EXPECT_EQ(got.a, 1.0);
        // Each term switches off on its own.
        s.phong.specular = false;
        glm::dvec3 noSpec = 0.5 * c * ia + att * (0.7 * c * id);
        EXPECT_NEAR(renderReferencePixel(s, 16, 16).g, noSpec.g, 1e-12);
        s.phong.diffuse = false;
        EXPECT_NEAR(renderReferencePixel(s, 16, 16).g, 0.5 * c.g * ia.g, 1e-12);
    }
}

TEST(ReferenceShading, AttenuationAtAKnownDistance) {
    Light l;
    l.position = {3.0f, 4.0f, 0.0f};  // d = 5 from the origin
    l.attenuation = {0.5f, 0.25f, 0.125f};
    EXPECT_DOUBLE_EQ(referenceAttenuation(l, glm::dvec3(0.0)), 1.0 / (0.5 + 0.25 * 5.0 + 0.125 * 25.0));
    l.attenuation = {0.0f, 0.0f, 1.0f};
    EXPECT_DOUBLE_EQ(referenceAttenuation(l, glm::dvec3(0.0)), 1.0 / 25.0);
    // A hand-built light with all-zero coefficients at the sample stays finite.
    l.attenuation = glm::vec3(0.0f);
    EXPECT_TRUE(std::isfinite(referenceAttenuation(l, glm::dvec3(3.0, 4.0, 0.0))));
    l.type = Light::Type::Directional;
    EXPECT_EQ(referenceAttenuation(l, glm::dvec3(0.0)), 1.0);
    // A point light at the sample shines along N.
    ReferencePhong m;
    m.light.position = {0.0f, 0.0f, 0.0f};
    glm::dvec3 n(0.0, 1.0, 0.0);
    glm::dvec3 c = referenceBlinnPhong(m, glm::dvec3(1.0), &n, glm::dvec3(0.0), n);
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(c[k]));
    // Zero gradients have no normal.
    glm::dvec3 out;
    EXPECT_FALSE(referenceNormal(glm::dmat3(1.0), glm::dvec3(8.0), glm::dvec3(1e-7, 0.0, 0.0), n, out));
    ASSERT_TRUE(referenceNormal(glm::dmat3(1.0), glm::dvec3(8.0), glm::dvec3(0.0, 0.0, 0.5), {0.0, 0.0, -1.0}, out));
    EXPECT_EQ(out, glm::dvec3(0.0, 0.0, -1.0));  // -g, already facing the viewer
    ASSERT_TRUE(referenceNormal(glm::dmat3(1.0), glm::dvec3(8.0), glm::dvec3(0.0, 0.0, 0.5), {0.0, 0.0, 1.0}, out));
    EXPECT_EQ(out, glm::dvec3(0.0, 0.0, 1.0));  // turned towards the viewer
}

TEST(ReferenceRenderer, ThreadCountDoesNotChangeABit) {
    auto vol = generateVolume("marschner-lobb", glm::ivec3(20), VoxelType::UInt8);
    TransferFunction tf = transferFunctionFromString("0 0 0 0 0; 0.45 0 0 0 0; 0.55 1 0.8 0.6 0.9; 1 1 1 1 1");
    ReferenceScene s{.volume = *vol, .tf = tf, .size = {24, 20}};
    s.camera = cameraFromString("eye=2 1.5 3;center=0 0 0;up=0 1 0;fovy=35");
    s.shading = ReferenceShadingMode::Phong;
    s.samplingRate = 4.0;
    s.threads = 1;
    Image one = renderReference(s);
    for (int threads : {2, 3, 7}) {
        s.threads = threads;
        int calls = 0;
        double last = -1.0;
        Image many = renderReference(s, [&](double f) {
            ++calls;
            EXPECT_GE(f, last);
            last = f;
        });
        EXPECT_EQ(one.pixels, many.pixels) << threads << " threads";
        EXPECT_GE(calls, 1);
        EXPECT_EQ(last, 1.0);
    }
    expectAllFinite(one);
}

TEST(ReferenceCache, HitReturnsIdenticalPixelsAndCorruptFilesAreIgnored) {
    auto vol = generateVolume("sphere", glm::ivec3(12), VoxelType::UInt8);
    TransferFunction tf = transferFunctionFromString("0 0 0 0 0; 1 1 0.5 0.2 0.6");
    ReferenceScene s{.volume = *vol, .tf = tf, .size = {16, 12}};
    s.samplingRate = 4.0;
    s.threads = 2;

    ReferenceResult first = renderReferenceCached(s);
    EXPECT_FALSE(first.cacheHit);
    EXPECT_TRUE(first.cacheWarning.empty()) << first.cacheWarning;
    ASSERT_TRUE(fs::exists(first.cacheFile));
    EXPECT_EQ(first.cacheFile.parent_path(), fs::path(std::getenv("LUCENT_CACHE_DIR")) / "reference");
    ReferenceResult second = renderReferenceCached(s);
    EXPECT_TRUE(second.cacheHit);
    EXPECT_EQ(second.image.pixels, first.image.pixels);
    EXPECT_EQ(second.image.pixels, renderReference(s).pixels);

    // The thread count is not part of the key; every parameter and the voxels are.
    s.threads = 1;
    EXPECT_TRUE(renderReferenceCached(s).cacheHit);
    std::string key = referenceCacheKey(s);
    s.samplingRate = 5.0;
    EXPECT_NE(referenceCacheKey(s), key);
    s.samplingRate = 4.0;
    s.phong.light.position.x += 1.0f;
    EXPECT_EQ(referenceCacheKey(s), key);  // unshaded: the light does not matter
    s.shading = ReferenceShadingMode::Phong;
    std::string shadedKey = referenceCacheKey(s);
    s.phong.light.position.x -= 1.0f;
    EXPECT_NE(referenceCacheKey(s), shadedKey);
    s.shading = ReferenceShadingMode::None;
    vol->as<std::uint8_t>()[100] ^= 1;
    EXPECT_NE(referenceCacheKey(s), key);
    vol->as<std::uint8_t>()[100] ^= 1;
    EXPECT_EQ(referenceCacheKey(s), key);

    auto corrupt = [&](auto&& edit) {
        std::string bytes;
        {
            std::ifstream in(first.cacheFile, std::ios::binary);
            bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        }
        edit(bytes);
        std::ofstream(first.cacheFile, std::ios::binary | std::ios::trunc) << bytes;
        ReferenceResult r = renderReferenceCached(s);
        EXPECT_FALSE(r.cacheHit);
        EXPECT_EQ(r.image.pixels, first.image.pixels);
        EXPECT_TRUE(renderReferenceCached(s).cacheHit);  // rewritten
    };
    corrupt([](std::string& b) { b.resize(b.size() / 2); });                 // truncated
    corrupt([](std::string& b) { b[0] = 'X'; });                             // magic
    corrupt([](std::string& b) { b[40] ^= 0x20; });                          // key text
    corrupt([](std::string& b) {                                             // a NaN pixel
        float nan = std::numeric_limits<float>::quiet_NaN();
        std::memcpy(b.data() + b.size() - 4, &nan, 4);
    });
    corrupt([](std::string& b) { b.clear(); });                              // empty

    // A reference cached where the cache used to be, at the top of LUCENT_CACHE_DIR, is found
    // and moved into reference/.
    const fs::path legacy = first.cacheFile.parent_path().parent_path() / first.cacheFile.filename();
    fs::rename(first.cacheFile, legacy);
    ReferenceResult moved = renderReferenceCached(s);
    EXPECT_TRUE(moved.cacheHit);
    EXPECT_EQ(moved.cacheFile, first.cacheFile);
    EXPECT_EQ(moved.image.pixels, first.image.pixels);
    EXPECT_TRUE(fs::exists(first.cacheFile));
    EXPECT_FALSE(fs::exists(legacy));

    ::setenv("LUCENT_NO_REFERENCE_CACHE", "1", 1);
    ReferenceResult off = renderReferenceCached(s);
    ::unsetenv("LUCENT_NO_REFERENCE_CACHE");
    EXPECT_FALSE(off.cacheHit);
    EXPECT_TRUE(off.cacheFile.empty());
    EXPECT_EQ(off.image.pixels, first.image.pixels);
}

TEST(ReferenceCache, FolderFromTheEnvironment) {
    std::string saved = std::getenv("LUCENT_CACHE_DIR");
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    std::string savedXdg = xdg ? xdg : "";
    // Every cache has its folder under the one root: LUCENT_CACHE_DIR is the root.
    EXPECT_EQ(referenceCacheDirectory(), fs::path(saved) / "reference");
    EXPECT_EQ(localHistogramCacheDirectory(), fs::path(saved) / "colorbleeding");
    ::unsetenv("LUCENT_CACHE_DIR");
    ::setenv("XDG_CACHE_HOME", "/tmp/xdg", 1);
    EXPECT_EQ(referenceCacheDirectory(), fs::path("/tmp/xdg/lucent/reference"));
    EXPECT_EQ(localHistogramCacheDirectory(), fs::path("/tmp/xdg/lucent/colorbleeding"));
    ::unsetenv("XDG_CACHE_HOME");
    if (const char* home = std::getenv("HOME")) {
        EXPECT_EQ(referenceCacheDirectory(), fs::path(home) / ".cache/lucent/reference");
    }
    ::setenv("LUCENT_CACHE_DIR", saved.c_str(), 1);
    if (xdg) ::setenv("XDG_CACHE_HOME", savedXdg.c_str(), 1);
    // The hash spreads single-bit changes.
    std::string a(100, 'a'), b = a;
    b[57] = 'b';
    EXPECT_NE(hashString(a), hashString(b));
    EXPECT_EQ(hashToHex(0x0123456789abcdefull), "0123456789abcdef");
}

}  // namespace
}  // namespace lucent
