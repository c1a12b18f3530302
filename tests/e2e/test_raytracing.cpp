// The RayTracer against the plain Raycaster and the CPU reference's double-precision ray
// tracing (docs/raytracing.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/image/metrics.h"
#include "core/io/volumeio.h"
#include "testscene.h"

namespace lucent::test {
namespace {

constexpr const char* kSphereTF =
    "0 0 0 0 0; 0.3 0 0 0 0; 0.45 0.9 0.5 0.3 0.6; 0.7 0.3 0.5 1 0.8; 1 1 1 1 0.95";
constexpr const char* kLight =
    "type=point;position=2 3 3;ambient=0.3 0.3 0.3;diffuse=0.8 0.8 0.8;specular=0.4 0.4 0.4;"
    "attenuation=1 0 0";

void phong(Raycaster& rc) {
    rc.shading.set("phong");
    rc.ks.set(0.4f);
    rc.light.fromString(kLight);
    rc.background.fromString("0.1 0.1 0.15 1");
}

void expectFinite(const Image& img) {
    for (float v : img.pixels) ASSERT_TRUE(std::isfinite(v));
}

ImageMetrics expectClose(const Image& a, const Image& b, double bound, const char* what) {
    ImageMetrics m = compareImages(a, b);
    EXPECT_EQ(m.nanPixels, 0u) << what;
    std::printf("  %s: rmse %.3g, max %.3g\n", what, m.rmse, m.maxAbs);
    EXPECT_LT(m.rmse, bound) << what << " max " << m.maxAbs;
    return m;
}

/// Renders the same scene with a Raycaster and a RayTracer of identical settings.
struct RaycasterAndTracer {
    Scene plain;
    Scene traced;
    explicit RaycasterAndTracer(const char* name)
        : plain(generatedVolume(name, 32)), traced(generatedVolume(name, 32)) {
        traced.useRayTracer();
        for (Scene* s : {&plain, &traced}) {
            s->net->setImageSize({64, 64});
            s->tf->keys.fromString(kSphereTF);
            s->eep->camera.fromString("eye=1.5 2 3.5;center=0 0 0;up=0 1 0;fovy=35");
            phong(*s->rc);
        }
    }
    RayTracer& rt() { return dynamic_cast<RayTracer&>(*traced.rc); }
};

/// Entry and exit points that coincide in every pixel: rays that graze the box (entry =
/// exit, likelier with 16-bit points) at `point`.
class GrazingPoints : public Processor {
    LUCENT_PROCESSOR(GrazingPoints, "GrazingPoints", "Test", "entry = exit everywhere")
public:
    GrazingPoints() {
        addPort(entry);
        addPort(exit);
    }
    void process(ProcessContext& ctx) override {
        for (Outport<RenderTarget>* port : {&entry, &exit}) {
            auto t = std::make_shared<RenderTarget>(ctx.imageSize, EntryExitPoints::kFormat, 1,
                                                    RenderTarget::Depth::None);
            t->clear(glm::vec4(point, 1.0f));
            port->setData(t);
        }
    }
    Outport<RenderTarget> entry{"entry"};
    Outport<RenderTarget> exit{"exit"};
    glm::vec3 point{0.5f, 0.5f, 0.25f};
};

}  // namespace

// A ray whose entry and exit points coincide has no length: no sample and no view vector
// (normalize(0) is NaN, and a NaN color times a zero opacity is still NaN). Both the
// Raycaster and the RayTracer's primary pass show the background there. The point lies in
// the sphere's opaque shell, where the gradient is not zero, so without the guard the
// RayTracer would shade a sample with a NaN view vector.
TEST(RayTracer, GrazingRaysWithEntryAtExitShowTheBackground) {
    for (bool traced : {false, true}) {
        Scene s(generatedVolume("sphere", 32));
        if (traced) s.useRayTracer();
        s.net->setImageSize({16, 16});
        s.tf->keys.fromString(kSphereTF);
        phong(*s.rc);
        s.net->disconnect(s.eep->entry, s.rc->entry);
        s.net->disconnect(s.eep->exit, s.rc->exit);
        auto& points = add<GrazingPoints>(*s.net, "grazing");
        s.net->connect(points.entry, s.rc->entry);
        s.net->connect(points.exit, s.rc->exit);
        s.run();
        const Image& img = s.grab->image;
        ASSERT_EQ(img.pixels.size(), std::size_t(16 * 16 * 4));
        for (std::size_t i = 0; i < img.pixels.size(); i += 4) {
            const float expected[4] = {0.1f, 0.1f, 0.15f, 1.0f};  // phong()'s background
            for (int c = 0; c < 4; ++c)
                ASSERT_NEAR(img.pixels[i + c], expected[c], 1e-6)
                    << (traced ? "RayTracer" : "Raycaster") << " pixel " << i / 4 << " channel " << c;
        }
        // Nothing contributed, so no depth either. (On llvmpipe this is what tells the guard
        // apart: its arithmetic turns the NaN times the zero opacity into 0.)
        for (float d : s.rc->image.data()->depth().readFloats(1))
            ASSERT_EQ(d, 1.0f) << (traced ? "RayTracer" : "Raycaster");
    }
}

// Depth 0 runs the Raycaster's shader with the ray-tracing frame around it; r = t = 0 at
// depth 2 finds hits but gives them no weight. The acceptance bound is 1/255; measured 0 and
// about 1e-7 (llvmpipe), since only the view vector's rounding differs.
TEST(RayTracer, DepthZeroAndZeroWeightsEqualTheRaycaster) {
    RaycasterAndTracer s("sphere");
    s.plain.run();
    s.rt().rt.depth.set(0);
    s.traced.run();
    ImageMetrics m = expectClose(s.traced.grab->image, s.plain.grab->image, 1.0 / 255.0, "depth 0");
    EXPECT_LT(m.maxAbs, 1e-4);
    // lighting = distant: the primary rays see the distant viewer too (not their own direction).
    const Image exact = s.plain.grab->image;
    s.plain.rc->lighting.set("distant");
    s.rt().lighting.set("distant");
    s.plain.run();
    s.traced.run();
    EXPECT_GT(compareImages(s.plain.grab->image, exact).maxAbs, 1e-3) << "the approximation is in use";
    m = expectClose(s.traced.grab->image, s.plain.grab->image, 1.0 / 255.0, "depth 0, distant");
    EXPECT_LT(m.maxAbs, 1e-4);
    s.plain.rc->lighting.set("exact");
    s.rt().lighting.set("exact");
    s.plain.run();
    s.rt().rt.depth.set(2);
    s.rt().rt.reflectivity.set(0.0f);
    s.rt().rt.transmissivity.set(0.0f);
    EvaluationReport rep = s.traced.run();
    expectClose(s.traced.grab->image, s.plain.grab->image, 1.0 / 255.0, "depth 2, r = t = 0");
    // No secondary ray has weight: their passes are left out. The one pass looks for hits,
    // so its steps divide the rays evenly: no whole steps this frame (fixedStep 0).
    EXPECT_EQ(rep.find("raycaster")->stats.at("passes"), 1.0);
    EXPECT_EQ(rep.find("raycaster")->stats.at("fixedStep"), 0.0);
}

// n_outside = n_inside: the refracted ray goes straight on, so t = 1 re-casts the rest of
// each ray from its hit. Only the sample positions behind the hit move (by less than a
// step): measured RMSE 1e-3 (max 0.013) against the depth-0 image at rate 8; bound 2e-3.
TEST(RayTracer, EqualIndicesRefractStraightThrough) {
    RaycasterAndTracer s("sphere");
    s.plain.rc->samplingRate.set(8.0f);
    s.rt().samplingRate.set(8.0f);
    s.plain.run();
    s.rt().rt.depth.set(1);
    s.rt().rt.reflectivity.set(0.0f);
    s.rt().rt.transmissivity.set(1.0f);
    s.rt().rt.indexOutside.set(1.3f);
    s.rt().rt.indexInside.set(1.3f);
    EvaluationReport rep = s.traced.run();
    EXPECT_EQ(rep.find("raycaster")->stats.at("passes"), 2.0);
    // The refracted rays look for no hit: whole steps at rate 8.
    EXPECT_EQ(rep.find("raycaster")->stats.at("fixedStep"), 1.0);
    expectClose(s.traced.grab->image, s.plain.grab->image, 2e-3, "n1 = n2");
    Image straight = s.traced.grab->image;
    // Against that, real glass bends the rays: the image changes.
    s.rt().rt.indexInside.set(1.6f);
    s.traced.run();
    ImageMetrics bent = compareImages(s.traced.grab->image, s.plain.grab->image);
    EXPECT_GT(bent.rmse, 3e-3);  // measured 6e-3
    // An index region over the sphere's inside values gives it the outside's index back:
    // the rays go straight again, to the same image as without the region and equal indices.
    s.rt().rt.indexRegions.set("0.35 1 1.3");
    s.traced.run();
    ImageMetrics regions = compareImages(s.traced.grab->image, straight);
    EXPECT_LT(regions.rmse, 1e-6) << "max " << regions.maxAbs;
}

TEST(RayTracer, IndexRegionsAreCheckedWithTheirPlace) {
    EXPECT_TRUE(parseIndexRegions("").empty());
    auto r = parseIndexRegions(" 0.2 0.5 1.33 ; 0.5 1 1.5 ;");
    ASSERT_EQ(r.size(), 2u);
    EXPECT_FLOAT_EQ(r[1].n, 1.5f);
    auto message = [](const std::string& text) {
        try {
            parseIndexRegions(text);
        } catch (const ValueError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message("0.2 0.5"), "region 1 '0.2 0.5': expected three numbers 'lo hi n'");
    EXPECT_EQ(message("0 1 1.5; 0.6 0.4 1.2"),
              "region 2 ' 0.6 0.4 1.2': needs 0 <= lo < hi <= 1 (transfer-function coordinates)");
    EXPECT_EQ(message("0 1 -1"), "region 1 '0 1 -1': the refraction index must be in (0, 100]");
    EXPECT_EQ(message("0 1 nan"), "region 1 '0 1 nan': expected three numbers 'lo hi n'");
    RayTracer rt;
    EXPECT_THROW(rt.rt.indexRegions.fromString("0 1 1.5 extra"), ValueError);
    EXPECT_EQ(rt.rt.indexRegions.get(), "");  // a refused value leaves the old one
}

// A mirror sphere (opacity hit) reflecting a sky gradient, depth 1 and 2, against the
// reference's converged hits and analytic normals. Measured RMSE 1.3e-3 and 1.7e-3 (max
// 0.014 and 0.056, at the silhouette where a reflected ray grazes the surface); bound 5e-3.
TEST(RayTracer, MirrorSphereMatchesTheReference) {
    SideBySide s(generatedVolume("sphere", 32), std::make_unique<RayTracer>());
    s.net->setImageSize({48, 48});
    s.tf->keys.fromString(kSphereTF);
    s.eep->camera.fromString("eye=1.5 2 3.5;center=0 0 0;up=0 1 0;fovy=35");
    phong(*s.rc);
    RayTracer& rt = s.rayTracer();
    rt.rt.hitThreshold.set(0.5f);
    rt.rt.reflectivity.set(0.6f);
    rt.rt.environment.set("gradient");
    for (int depth : {1, 2}) {
        rt.rt.depth.set(depth);
        s.configureGpu();
        s.run();
        expectFinite(s.cpu->image);
        expectClose(s.gpu->image, s.cpu->image, 5e-3, depth == 1 ? "mirror depth 1" : "mirror depth 2");
    }
}

// The glass sphere of networks/raytrace-cornell.xml (iso hit, n 1 / 1.5, r 0.1, t 0.9) at
// depth 3, normals by central differences on both sides. Refraction is chaotic where the
// normals turn fast at the sphere's rim: a few rays take another path, but the
// image agrees to measured RMSE 0.012 (max 0.35); bound 0.03.
TEST(RayTracer, GlassSphereMatchesTheReference) {
    SideBySide s(generatedVolume("glass-cornell", 48), std::make_unique<RayTracer>());
    s.net->setImageSize({48, 48});
    s.tf->keys.fromString(
        "0 1 0.25 0.2 0.5; 0.15 1 0.25 0.2 0.5; 0.2 0.25 1 0.3 0.5; 0.3 0.25 1 0.3 0.5; "
        "0.35 0.9 0.9 0.85 0.5; 0.45 0.9 0.9 0.85 0.5; 0.5 0 0 0 0; 0.7 0 0 0 0; "
        "0.8 0.85 0.95 1 0.01; 1 0.85 0.95 1 0.01");
    s.eep->camera.fromString("eye=0.3 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38");
    phong(*s.rc);
    RayTracer& rt = s.rayTracer();
    rt.rt.hit.set("iso");
    rt.rt.isoValue.set(0.8f);
    rt.rt.reflectivity.set(0.1f);
    rt.rt.transmissivity.set(0.9f);
    rt.rt.depth.set(3);
    s.configureGpu();
    s.ref->referenceGradient.set("central");
    s.run();
    expectFinite(s.cpu->image);
    expectClose(s.gpu->image, s.cpu->image, 0.03, "glass depth 3");
    // The same glass as a transfer-function region of index 1.5 (the sphere's values from the
    // iso value up to and with 1) instead of indexInside: the same image on both sides. (A
    // region starting below the iso value would hold the hit's outside point too, and the
    // entry would not bend.)
    Image gpu = s.gpu->image, cpu = s.cpu->image;
    rt.rt.indexInside.set(1.0f);
    rt.rt.indexRegions.set("0.8 1 1.5");
    s.configureGpu();
    s.ref->referenceGradient.set("central");
    s.run();
    expectClose(s.gpu->image, gpu, 1e-6, "glass as a region, GPU");
    expectClose(s.cpu->image, cpu, 1e-9, "glass as a region, reference");
}

}  // namespace lucent::test
