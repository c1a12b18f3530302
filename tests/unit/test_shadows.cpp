// The light frame shared by the shadow techniques (core/lightframe.h) and the exact shadows of
// the CPU reference (core/reference/referenceshadows.h) against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "core/lightframe.h"
#include "core/reference/referencefield.h"
#include "core/reference/referenceshadows.h"
#include "core/reference/referenceview.h"
#include "core/transferfunction.h"
#include "core/volume.h"

namespace lucent {
namespace {

std::shared_ptr<Volume> constantVolume(glm::ivec3 dims) {
    auto v = std::make_shared<Volume>(dims, VoxelType::UInt8);
    std::fill_n(v->as<std::uint8_t>(), v->voxelCount(), std::uint8_t(7));
    return v;
}

TransferFunction constantTF(double a) {
    return transferFunctionFromString("0 1 1 1 " + std::to_string(a) + "; 1 1 1 1 " +
                                      std::to_string(a));
}

Light directional(glm::vec3 d) {
    Light l;
    l.type = Light::Type::Directional;
    l.position = d;
    return l;
}

Light point(glm::vec3 p) {
    Light l;
    l.position = p;
    return l;
}

void expectRoundTrip(const LightFrame& f, glm::dvec2 uv, double s) {
    glm::dvec3 o, d;
    f.ray(uv, o, d);
    EXPECT_NEAR(glm::length(d), 1.0, 1e-12);
    glm::dvec3 uvd;
    ASSERT_TRUE(f.project(o + s * d, uvd)) << uv.x << " " << uv.y;
    EXPECT_NEAR(uvd.x, uv.x, 1e-9);
    EXPECT_NEAR(uvd.y, uv.y, 1e-9);
    EXPECT_NEAR(uvd.z, s, 1e-9);
}

TEST(LightFrameTest, ProjectionsFollowTheLight) {
    glm::dmat4 t = referenceTextureToWorld(*constantVolume({16, 16, 16}));
    EXPECT_EQ(makeLightFrame(directional({0, 0, 1}), t).projection,
              LightFrame::Projection::Orthographic);
    EXPECT_EQ(makeLightFrame(point({0, 0, 5}), t).projection, LightFrame::Projection::Perspective);
    // Inside the volume and just outside its bounding sphere (radius sqrt 3).
    EXPECT_EQ(makeLightFrame(point({0.2f, 0, 0}), t).projection,
              LightFrame::Projection::Omnidirectional);
    EXPECT_EQ(makeLightFrame(point({0, 0, 1.8f}), t).projection,
              LightFrame::Projection::Omnidirectional);
    // A zero direction does not give NaN.
    LightFrame z = makeLightFrame(directional({0, 0, 0}), t);
    EXPECT_TRUE(std::isfinite(z.right.x) && std::isfinite(z.up.y) && std::isfinite(z.forward.z));
}

TEST(LightFrameTest, RaysAndProjectionsAreInverse) {
    glm::dmat4 t = referenceTextureToWorld(*constantVolume({16, 24, 8}));
    for (const Light& l : {directional({0.3f, -1, 2}), directional({0, 1, 0}), point({3, 4, 5}),
                           point({0, -6, 0}), point({0.1f, 0.2f, -0.3f})}) {
        LightFrame f = makeLightFrame(l, t);
        for (glm::dvec2 uv : {glm::dvec2(0.5, 0.5), glm::dvec2(0.1, 0.9), glm::dvec2(0.77, 0.23),
                              glm::dvec2(0.02, 0.4)})
            expectRoundTrip(f, uv, 1.7);
    }
}

// The matrix the Raycaster steps along its rays (LIGHT_AFFINE) is the orthographic projection.
TEST(LightFrameTest, OrthographicProjectionMatrixEqualsProject) {
    glm::dmat4 t = referenceTextureToWorld(*constantVolume({16, 24, 8}));
    for (const Light& l : {directional({0.3f, -1, 2}), directional({0, 1, 0}), directional({-2, 0.5f, -1})}) {
        LightFrame f = makeLightFrame(l, t);
        ASSERT_EQ(f.projection, LightFrame::Projection::Orthographic);
        const glm::dmat4 m = f.orthographicProjection();
        for (glm::dvec3 x : {glm::dvec3(0.0), glm::dvec3(0.3, -0.2, 0.9), glm::dvec3(-1.1, 0.7, 0.25)}) {
            glm::dvec3 expected;
            f.project(x, expected);
            const glm::dvec4 got = m * glm::dvec4(x, 1.0);
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], expected[k], 1e-12) << k;
            EXPECT_EQ(got.w, 1.0);
        }
    }
}

TEST(LightFrameTest, TheWholeVolumeIsInsideTheMap) {
    glm::dmat4 t = referenceTextureToWorld(*constantVolume({16, 24, 8}));
    for (const Light& l : {directional({0.3f, -1, 2}), point({3, 4, 5}), point({0, 0, 0}),
                           point({2.0f, 0, 0})}) {
        LightFrame f = makeLightFrame(l, t);
        for (int i = 0; i < 27; ++i) {
            glm::dvec3 p(i % 3 * 0.5, i / 3 % 3 * 0.5, i / 9 * 0.5);
            glm::dvec3 uvd;
            EXPECT_TRUE(f.project(glm::dvec3(t * glm::dvec4(p, 1.0)), uvd)) << i;
            EXPECT_GE(uvd.z, 0.0);
        }
    }
}

TEST(LightFrameTest, OctahedralMapCoversTheSphere) {
    for (glm::dvec3 n : {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::dvec3(1, 0, 0),
                         glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0.3, -0.4, -0.866),
                         glm::dvec3(-0.6, 0.6, 0.52)}) {
        n = glm::normalize(n);
        glm::dvec3 back = octahedralDecode(octahedralEncode(n));
        EXPECT_NEAR(glm::length(back - n), 0.0, 1e-12) << n.x << " " << n.y << " " << n.z;
    }
}

/// The visibility at the centre of a constant medium with a directional light along +x:
/// the shadow ray crosses half the volume less the bias.
TEST(ReferenceShadowsTest, AlphaIsBeerLambertInAConstantMedium) {
    auto vol = constantVolume({20, 10, 10});
    ReferenceField field(*vol);
    const double a = 0.0625;  // exact in the float keys of the transfer function
    TransferFunction tf = constantTF(a);
    glm::dmat4 t = referenceTextureToWorld(*vol);
    ReferenceShadowLight light = referenceShadowLight(directional({1, 0, 0}), t);
    for (double bias : {0.0, 1.0, 2.5}) {
        ReferenceShadows s{ReferenceShadowMode::Alpha, 0.5, bias, 4.0};
        double vis = referenceVisibility(field, tf, light, s, {0.5, 0.5, 0.5});
        EXPECT_NEAR(vis, std::pow(1.0 - a, 10.0 - bias), 1e-12) << bias;
    }
    // A point light at distance 3 voxels inside: the ray ends at the light (the light's
    // float position limits the agreement to about 1e-8).
    glm::dvec3 lp(t * glm::dvec4(0.5 + 3.0 / 20.0, 0.5, 0.5, 1.0));
    ReferenceShadowLight pl = referenceShadowLight(point(glm::vec3(lp)), t);
    ReferenceShadows s{ReferenceShadowMode::Alpha, 0.5, 1.0, 4.0};
    EXPECT_NEAR(referenceVisibility(field, tf, pl, s, {0.5, 0.5, 0.5}), std::pow(1.0 - a, 2.0), 1e-7);
    // Closer than the bias: fully lit.
    s.bias = 4.0;
    EXPECT_EQ(referenceVisibility(field, tf, pl, s, {0.5, 0.5, 0.5}), 1.0);
}

TEST(ReferenceShadowsTest, OpaqueBlocksAtTheThreshold) {
    auto vol = constantVolume({16, 16, 16});
    ReferenceField field(*vol);
    glm::dmat4 t = referenceTextureToWorld(*vol);
    ReferenceShadowLight light = referenceShadowLight(directional({0, 1, 1}), t);
    ReferenceShadows s{ReferenceShadowMode::Opaque, 0.3, 1.0, 4.0};
    EXPECT_EQ(referenceVisibility(field, constantTF(0.3), light, s, {0.5, 0.5, 0.5}), 0.0);
    EXPECT_EQ(referenceVisibility(field, constantTF(0.29), light, s, {0.5, 0.5, 0.5}), 1.0);
    // A sample on the face the light enters through is lit: its shadow ray starts outside.
    EXPECT_EQ(referenceVisibility(field, constantTF(0.9), light, s, {0.5, 0.99, 0.99}), 1.0);
}

TEST(ReferenceShadowsTest, ExtremesStayFinite) {
    auto vol = constantVolume({8, 8, 8});
    ReferenceField field(*vol);
    glm::dmat4 t = referenceTextureToWorld(*vol);
    ReferenceShadows s{ReferenceShadowMode::Alpha, 0.5, 0.0, 16.0};
    // Fully opaque, fully transparent, a light on the sample, a light exactly along an axis
    // and at a grazing angle to a face.
    for (double a : {0.0, 1.0, 0.999999})
        for (const Light& l : {point(glm::vec3(t * glm::dvec4(0.5, 0.5, 0.5, 1.0))),
                               directional({0, 0, 1}), directional({1, 1e-7f, 0})}) {
            double vis = referenceVisibility(field, constantTF(a), referenceShadowLight(l, t), s,
                                             {0.5, 0.5, 0.5});
            EXPECT_TRUE(std::isfinite(vis));
            EXPECT_GE(vis, 0.0);
            EXPECT_LE(vis, 1.0);
        }
    EXPECT_EQ(referenceVisibility(field, constantTF(1.0), referenceShadowLight(directional({0, 0, 1}), t),
                                  s, {0.5, 0.5, 0.5}),
              0.0);
}

}  // namespace
}  // namespace lucent
