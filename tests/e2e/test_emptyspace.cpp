// Empty-space skipping (core/emptyspace.h, the Raycaster's emptySpaceSkipping): bricks are
// jumped over only where every sample would be transparent, on the same sample grid, so the
// image is the same bit for bit, with fewer samples taken.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <tuple>

#include "core/emptyspace.h"
#include "core/error.h"
#include "core/gl/shadermanager.h"
#include "core/gl/glcontext.h"
#include "core/gl/glbuffer.h"
#include "core/image/metrics.h"
#include "core/io/volumeio.h"
#include "core/reference/referencefield.h"
#include "core/scene.h"
#include "core/shadowdata.h"
#include "core/transferfunction.h"
#include "processors/deepshadowmapper.h"
#include "processors/shadowmapper.h"
#include "processors/shadowvolume.h"
#include "tests/e2e/testscene.h"
#include "tests/e2e/testshaders.h"

namespace lucent::test {
namespace {

/// Runs the compute shader `name` of tests/data/shaders (16 invocations a group, uniforms
/// volumeDims and count, the points at SSBO 1, its output at SSBO 2) over `points` with the
/// occupancy of `cache` bound, and returns the `outFloats` floats it wrote.
std::vector<float> runPointShader(ShaderManager& shaders, const char* name, const OccupancyCache& cache,
                                  glm::vec3 dims, const std::vector<glm::vec4>& points, std::size_t outFloats) {
    ProgramSpec spec;
    spec.compute = name;
    auto program = shaders.program(spec);
    program->use();
    program->setUniform("volumeDims", dims);
    program->setUniform("count", int(points.size()));
    cache.bind(*program);
    return test::runOverBuffers<float>(*program, points, outFloats, GLuint((points.size() + 15) / 16));
}

/// A 46^3 binary volume, opaque (255) on voxels 12-31 along every axis: a block whose faces
/// lie on faces of 4^3 bricks (bricks 3-7), in a volume that ends in a partial brick.
std::shared_ptr<Volume> blockOnBrickFaces() {
    auto v = std::make_shared<Volume>(glm::ivec3(46), VoxelType::UInt8);
    std::fill_n(v->as<std::uint8_t>(), v->voxelCount(), std::uint8_t(0));
    for (int z = 12; z < 32; ++z)
        for (int y = 12; y < 32; ++y)
            for (int x = 12; x < 32; ++x) v->setVoxel(x, y, z, 255);
    return v;
}

/// Renders with skipping off and on (emptySpaceMode `mode`); expects identical pixels and
/// returns the two sample counts.
std::pair<double, double> compareSkipping(Scene& s, const char* mode = "bricks") {
    s.rc->countSamples.set(true);
    s.rc->emptySpaceSkipping.set(false);
    EvaluationReport off = s.run();
    Image plain = s.grab->image;
    s.rc->emptySpaceSkipping.set(true);
    s.rc->emptySpaceMode.set(mode);
    EvaluationReport on = s.run();
    ImageMetrics m = compareImages(s.grab->image, plain);
    EXPECT_EQ(m.maxAbs, 0.0) << mode << ": rmse " << m.rmse;
    return {off.find("raycaster")->stats.at("samples"), on.find("raycaster")->stats.at("samples")};
}

/// Whether the Raycaster, run again, skips at the rays' ends only (emptySpaceMode).
bool skippedEndsOnly(Scene& s) {
    s.rc->invalidate(InvalidationLevel::InvalidResult);
    EvaluationReport r = s.run();
    return r.find("raycaster")->stats.at("skipEndsOnly") != 0.0;
}

/// Samples with skipping off, at every brick and at the ends only (each with the same
/// pixels), and whether auto then skips at the ends only.
struct ModeSamples {
    double off, bricks, ends;
    bool autoEndsOnly;
};
ModeSamples compareModes(Scene& s) {
    ModeSamples m{};
    std::tie(m.off, m.bricks) = compareSkipping(s, "bricks");
    m.ends = compareSkipping(s, "ends").second;
    std::printf("  samples %.0f -> %.0f (every brick), %.0f (ends)\n", m.off, m.bricks, m.ends);
    s.rc->emptySpaceMode.set("auto");
    m.autoEndsOnly = skippedEndsOnly(s);
    return m;
}

}  // namespace

// A torus in mostly empty space, Phong with shadow rays: the same image, and far fewer
// samples (measured: a third).
TEST(EmptySpaceSkipping, SameImageFewerSamples) {
    Scene s(generatedVolume("torus", 48));
    s.net->setImageSize({64, 64});
    s.tf->keys.fromString("0 0 0 0 0; 0.4 0 0 0 0; 0.6 1 0.7 0.4 0.6; 1 1 1 1 0.9");
    s.eep->camera.fromString("eye=1.2 2.2 3;center=0 0 0;up=0 1 0;fovy=35");
    s.rc->shading.set("phong");
    s.rc->shadows.set("alphaRays");
    auto [off, on] = compareSkipping(s, "bricks");
    // Skipping at the ends only also samples the empty bricks between the torus's sides
    // (few at 12^3 bricks): at least as many samples as at every brick, far fewer than none.
    auto [off1, ends] = compareSkipping(s, "ends");
    std::printf("  samples %.0f -> %.0f (every brick), %.0f (ends)\n", off, on, ends);
    EXPECT_EQ(off1, off);
    EXPECT_LT(on, 0.6 * off);
    EXPECT_GE(ends, on);
    EXPECT_LT(ends, 0.6 * off);
    // A transfer function that is opaque everywhere leaves nothing to skip.
    s.tf->keys.fromString("0 1 1 1 0.2; 1 1 1 1 0.2");
    for (const char* mode : {"bricks", "ends"}) {
        auto [off2, on2] = compareSkipping(s, mode);
        EXPECT_EQ(on2, off2) << mode;
    }
    s.rc->emptySpaceMode.set("auto");
    EXPECT_TRUE(skippedEndsOnly(s));  // nothing empty inside
}

// Without shadows, the loop without brick jumps takes two samples an iteration
// (raycaster.frag SAMPLE_PAIRS); the one that jumps at every sample (bricks) takes one. With
// a transfer function opaque everywhere there is nothing to jump, so both take the same
// samples: the same pixels to the bit and the same count, shaded and unshaded. A constant
// opacity stops every ray at the same sample from its entry: the 42nd (the second of a pair)
// for 0.99 at rate 2, the 27th (the first) for 0.95; at rate 1.5 (no whole steps) the rays'
// steps differ and stop them at either. A faint one lets them run to their ends, odd and
// even. Fails where a ray that stops at a pair's first sample composites or counts the
// second, where one that stops at the second counts one sample short, and where the last
// pair's second sample past the range is composited.
TEST(EmptySpaceSkipping, SamplePairsTakeWhatOneSampleAnIterationTakes) {
    Scene s(generatedVolume("torus", 48));
    s.net->setImageSize({64, 64});
    s.eep->camera.fromString("eye=1.2 2.2 3;center=0 0 0;up=0 1 0;fovy=35");
    struct Case {
        const char* keys;
        float ert, rate;
    };
    for (const char* shading : {"phong", "none"}) {
        s.rc->shading.set(shading);
        for (Case c : {Case{"0 1 1 1 0.2; 1 1 1 1 0.2", 0.99f, 2.0f}, Case{"0 1 1 1 0.2; 1 1 1 1 0.2", 0.95f, 2.0f},
                       Case{"0 1 1 1 0.2; 1 1 1 1 0.2", 0.99f, 1.5f},
                       Case{"0 1 0.8 0.6 0.01; 1 1 1 1 0.05", 0.99f, 2.0f}}) {
            s.tf->keys.fromString(c.keys);
            s.rc->ertThreshold.set(c.ert);
            s.rc->samplingRate.set(c.rate);
            auto [off, bricks] = compareSkipping(s, "bricks");
            EXPECT_GT(off, 0.0);
            EXPECT_EQ(bricks, off) << shading << ", " << c.keys << ", ert " << c.ert << ", rate " << c.rate;
        }
    }
}

// A compact object (a sphere) seen from inside and outside the volume, perspective and
// orthographic: skipping at the ends only jumps the air on both sides, the same pixels.
TEST(EmptySpaceSkipping, EndsOnlyKeepsThePixelsFromEveryCamera) {
    Scene s(generatedVolume("sphere", 40));
    s.net->setImageSize({48, 48});
    // Visible from the value 0.6 on (radius 0.27): the corner bricks are empty.
    s.tf->keys.fromString("0 0 0 0 0; 0.6 0 0 0 0; 0.8 1 0.6 0.3 0.5; 1 1 1 1 0.9");
    s.rc->shading.set("phong");
    for (const char* camera : {"eye=1.3 1.9 2.7;center=0 0 0;up=0 1 0;fovy=35;projection=perspective",
                               "eye=0.85 0.85 0.85;center=0 0 0;up=0 1 0;fovy=60",
                               "eye=2 1 2.5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=1.6"}) {
        s.eep->camera.fromString(camera);
        auto [off, ends] = compareSkipping(s, "ends");
        auto [off1, bricks] = compareSkipping(s, "bricks");
        EXPECT_LT(ends, 0.5 * off) << camera;
        EXPECT_GT(ends, 0.0) << camera;
        // Only grazing rays leave the sphere's staircase of bricks and enter it again: ends
        // samples those few empty bricks too (measured 3-4 % more samples with 4^3 bricks).
        EXPECT_GE(ends, bricks) << camera;
        EXPECT_LT(ends, 1.1 * bricks) << camera;
    }
    // Opaque shadow rays skip at their ends too: the same pixels.
    s.rc->shadows.set("opaqueRays");
    s.rc->shadowThreshold.set(0.3f);
    auto [off2, ends2] = compareSkipping(s, "ends");
    EXPECT_LT(ends2, off2);
    s.rc->emptySpaceMode.set("auto");
    EXPECT_TRUE(skippedEndsOnly(s));
}

// The pass leaves out the pixels whose rays meet no occupied brick (skipEmptyPixels,
// ScreenCover and occupiedCover): the same image and depth, to the bit, as the pass over the
// box's whole rectangle, frame after frame while the camera moves (the pixels the last frame
// drew and this one leaves out come back as the background), with fewer pixels drawn (a
// view's second frame draws only its own; its first also the last view's). One view puts
// the eye inside the volume, where the box has no rectangle and every pixel is drawn. The
// pass over the rectangle takes the views in another order, so that its first frame, the
// corner view, must clear what the cover of the view before drew beyond its rectangle.
TEST(EmptySpaceSkipping, SkippedPixelsKeepTheImage) {
    Scene s(generatedVolume("sphere", 40));
    s.net->setImageSize({128, 96});
    // Visible from the value 0.6 on (radius 0.27 of the box): the box's corners are empty.
    s.tf->keys.fromString("0 0 0 0 0; 0.6 0 0 0 0; 0.8 1 0.6 0.3 0.5; 1 1 1 1 0.9");
    s.rc->shading.set("phong");
    // Every view names its projection: a camera string keeps the keys it leaves out.
    const std::vector<const char*> views{
        "eye=1.3 1.9 2.7;center=0 0 0;up=0 1 0;fovy=35;projection=perspective",
        "eye=0 0 4;center=0.45 0.3 0;up=0 1 0;fovy=30;projection=perspective",   // the sphere near a corner
        "eye=-2.5 0.4 1.5;center=0 0 0;up=0 1 0;fovy=40;projection=perspective",
        "eye=2 1 2.5;center=0 0 0;up=0 1 0;projection=orthographic;orthoHeight=1.6",
        "eye=0.35 0.3 0.3;center=0 0 0;up=0 1 0;fovy=70;projection=perspective",  // inside the volume, outside the sphere
        "eye=1.3 1.9 2.7;center=0 0 0;up=0 1 0;fovy=35;projection=perspective"};
    struct Frame {
        Image image;
        std::vector<float> depth;
        double pixels = 0.0;
    };
    // Frame k of each run is view k; the run without the cover starts at view 1.
    const auto frames = [&](bool skipPixels, std::size_t from) {
        s.rc->skipEmptyPixels.set(skipPixels);
        std::vector<Frame> out(views.size());
        for (std::size_t j = 0; j < views.size(); ++j) {
            const std::size_t k = (from + j) % views.size();
            s.eep->camera.fromString(views[k]);
            s.run();
            Frame f{s.grab->image, s.rc->image.data()->depth().readFloats(1), 0.0};
            // The view again: now only its own pixels are drawn.
            s.rc->invalidate(InvalidationLevel::InvalidResult);
            f.pixels = s.run().find("raycaster")->stats.at("pixels");
            out[k] = f;
        }
        return out;
    };
    const std::vector<Frame> skipped = frames(true, 0), all = frames(false, 1);
    for (std::size_t k = 0; k < views.size(); ++k) {
        EXPECT_TRUE(skipped[k].image.pixels == all[k].image.pixels) << views[k];
        EXPECT_TRUE(skipped[k].depth == all[k].depth) << views[k];
        if (k == 4) {
            EXPECT_EQ(skipped[k].pixels, 128.0 * 96.0) << "inside: every pixel";
        } else {
            EXPECT_LT(skipped[k].pixels, 0.9 * all[k].pixels) << views[k];
        }
    }
}

// A volume whose size is not a multiple of the brick size ends in partial bricks, which a
// jump may cross beyond the ray's last sample: 46 voxels end in a brick of 2 (4^3 bricks;
// of 6 with 8^3). A block of whole bricks (voxels 12-31: 4^3 bricks 3-7, occupied with their
// neighbours 2 and 8 through the aprons) has no empty brick between occupied ones along any
// ray, so both modes take exactly the same samples, and count them alike.
TEST(EmptySpaceSkipping, PartialBricksAtTheFarEdgeAreCountedOnce) {
    static_assert(46 % kDefaultBrickSize != 0, "the volume must end in a partial brick");
    auto feed = std::make_unique<VolumeFeed>();
    feed->volume = blockOnBrickFaces();
    Scene s(std::move(feed));
    s.net->setImageSize({48, 48});
    s.tf->keys.fromString("0 0 0 0 0; 0.3 0 0 0 0; 0.6 1 0.8 0.6 0.05; 1 1 1 1 0.05");
    s.rc->ertThreshold.set(1.0f);  // every ray runs to the far edge
    for (const char* camera : {"eye=-1.3 -1.9 -2.7;center=0 0 0;up=0 1 0;fovy=35",
                               "eye=1.3 1.9 2.7;center=0 0 0;up=0 1 0;fovy=35;projection=perspective"}) {
        s.eep->camera.fromString(camera);
        auto [off, bricks] = compareSkipping(s, "bricks");
        auto [off1, ends] = compareSkipping(s, "ends");
        EXPECT_EQ(bricks, ends) << camera;
        EXPECT_LT(ends, 0.7 * off) << camera;
    }
}

// The Cornell box is empty inside its walls: skipping at the ends only would sample that
// air, so auto skips at every brick. Both keep the pixels.
TEST(EmptySpaceSkipping, AutoSkipsEveryBrickWhereTheInsideIsEmpty) {
    Scene s(generatedVolume("cornell", 48));
    s.net->setImageSize({48, 48});
    s.tf->keys.fromString("0 0 0 0 0; 0.2 0 0 0 0; 0.25 1 0.2 0.2 0.6; 1 0.9 0.9 0.9 0.8");
    // Through the right wall: the air inside lies between it and the sphere or left wall.
    s.eep->camera.fromString("eye=2.2 0.1 0.6;center=0 0 0;up=0 1 0;fovy=35");
    const ModeSamples m = compareModes(s);
    EXPECT_GT(m.ends, 1.5 * m.bricks);
    EXPECT_EQ(m.ends, m.off);  // these rays enter and leave through walls: nothing at the ends
    EXPECT_FALSE(m.autoEndsOnly);
}

// A hollow sphere (its band of values opaque, the core inside transparent) whose empty core
// is 12.5 % of the bricks between the rows' first and last occupied ones: under
// kEndsOnlyInteriorEmpty (0.2, where the MRI's frames crossed over: performance.md), so auto
// skips at the ends only and samples the core, with the same pixels.
TEST(EmptySpaceSkipping, AutoSkipsAtTheEndsOnlyWhereLittleIsEmptyInside) {
    Scene s(generatedVolume("sphere", 64));
    s.net->setImageSize({48, 48});
    s.tf->keys.fromString("0 0 0 0 0; 0.1 0 0 0 0; 0.15 1 0.8 0.6 0.5; 0.5 1 0.8 0.6 0.5; 0.55 0 0 0 0; 1 0 0 0 0");
    s.eep->camera.fromString("eye=1.3 1.9 2.7;center=0 0 0;up=0 1 0;fovy=35;projection=perspective");
    const ModeSamples m = compareModes(s);
    EXPECT_GT(m.ends, m.bricks);  // the core's samples
    EXPECT_LT(m.ends, m.off);
    EXPECT_TRUE(m.autoEndsOnly);
    s.rc->invalidate(InvalidationLevel::InvalidResult);
    const double inside = s.run().find("raycaster")->stats.at("interiorEmpty");
    EXPECT_GT(inside, 0.1);
    EXPECT_LT(inside, kEndsOnlyInteriorEmpty);
}

// The ray tracer's iso hit may lie where the transfer function is transparent: bricks that
// reach the iso value are kept, and the image does not change.
TEST(EmptySpaceSkipping, KeepsTheRayTracersIsoSurface) {
    Scene s(generatedVolume("sphere", 64));  // its ramp spans 26 voxels: bricks between 0.5 and 0.9
    RayTracer& rt = s.useRayTracer();
    s.net->setImageSize({48, 48});
    // Transparent glass between s = 0.5 and 1, seen only through its refraction.
    s.tf->keys.fromString("0 0 0 0 0; 0.2 0 0 0 0; 0.25 1 0.5 0.2 0.5; 0.3 0 0 0 0; 1 0 0 0 0");
    s.eep->camera.fromString("eye=1.5 2 3.5;center=0 0 0;up=0 1 0;fovy=35");
    rt.shading.set("phong");
    rt.rt.hit.set("iso");
    rt.rt.isoValue.set(0.7f);
    rt.rt.reflectivity.set(0.3f);
    rt.rt.transmissivity.set(0.7f);
    rt.rt.depth.set(2);
    rt.rt.environment.set("gradient");
    auto [off, on] = compareSkipping(s);
    // At the ends only: the passes that look for hits still test every brick (the shader
    // refuses SKIP_ENDS with RAY_SPAWN); the last generation skips at its rays' ends.
    auto [off1, ends] = compareSkipping(s, "ends");
    std::printf("  samples %.0f -> %.0f (every brick), %.0f (ends)\n", off, on, ends);
    EXPECT_LT(on, off);
    EXPECT_LT(ends, off);
    EXPECT_TRUE(skippedEndsOnly(s));  // the last generation's passes
    // Without secondary rays only the hit-seeking primary pass runs: no pass skipped at the
    // ends only.
    rt.rt.reflectivity.set(0.0f);
    rt.rt.transmissivity.set(0.0f);
    EXPECT_FALSE(skippedEndsOnly(s));
}

// The light caches skip the same way: a shadow map (first hits, bisected after the march)
// and a shadow volume (alpha shadow rays) of a torus in empty space are the same texels bit
// for bit with skipping on, at every brick and at the rays' ends only, for a point and a
// directional light.
TEST(EmptySpaceSkipping, LightCachesAreTheSameTexels) {
    auto gl = GLContext::create(GLBackend::OSMesa);
    ShaderManager shaders;
    {
        Network net;
        Processor& src = net.addProcessor(generatedVolume("torus", 48), "source");
        auto& tf = add<TransferFunctionSource>(net, "tf");
        tf.keys.fromString("0 0 0 0 0; 0.4 0 0 0 0; 0.6 1 0.7 0.4 0.6; 1 1 1 1 0.9");
        auto& mapper = add<ShadowMapper>(net, "mapper");
        auto& sv = add<ShadowVolumeProcessor>(net, "sv");
        for (Processor* p : {static_cast<Processor*>(&mapper), static_cast<Processor*>(&sv)}) {
            net.connect(*src.outport("volume"), *p->inport("volume"));
            net.connect(tf.tf, *p->inport("tf"));
        }
        mapper.resolution.set(96);
        mapper.threshold.set(0.3f);
        sv.resolution.set(40);
        Evaluator ev(net, gl.get(), &shaders);
        for (const char* light : {"type=point;position=2 3 2", "type=directional;position=0.3 1 0.2"}) {
            mapper.light.fromString(light);
            sv.light.fromString(light);
            // Skipping off, on at every brick, on at the rays' ends only.
            std::vector<float> depth[3], transmittance[3];
            for (int skip = 0; skip < 3; ++skip) {
                mapper.emptySpaceSkipping.set(skip > 0);
                sv.emptySpaceSkipping.set(skip > 0);
                mapper.emptySpaceMode.set(skip == 2 ? "ends" : "bricks");
                sv.emptySpaceMode.set(skip == 2 ? "ends" : "bricks");
                auto rep = ev.evaluate({&mapper, &sv});
                ASSERT_TRUE(rep.ok()) << rep.errors.front();
                depth[skip] = mapper.shadowMap.data()->depth->readFloats(1);
                transmittance[skip] = sv.shadowVolume.data()->transmittance->readFloats(1);
            }
            EXPECT_EQ(depth[1], depth[0]) << light;
            EXPECT_EQ(depth[2], depth[0]) << light;
            EXPECT_EQ(transmittance[1], transmittance[0]) << light;
            EXPECT_EQ(transmittance[2], transmittance[0]) << light;
            // Not vacuous: the map has hits and misses, the volume shadow and light.
            auto hits = std::count_if(depth[0].begin(), depth[0].end(),
                                      [](float d) { return d < ShadowMap::kNoOccluder; });
            EXPECT_GT(hits, 100) << light;
            EXPECT_LT(hits, long(depth[0].size()) - 100) << light;
            EXPECT_LT(*std::min_element(transmittance[0].begin(), transmittance[0].end()), 0.5f);
            EXPECT_EQ(*std::max_element(transmittance[0].begin(), transmittance[0].end()), 1.0f);
        }
    }
    shaders.clear();
}

// The DeepShadowMapper's rays jump the empty bricks before the first occupied one and take
// only the last sample of that transparent run: the same control points bit for bit, for a
// point and a directional light, whole steps and even ones, a bound and bound 0, with layers
// to spare and too few (overflowing texels). On the torus the first sample after a jump is
// nearly always still transparent; a binary block whose faces lie on brick faces, at rates of
// 1/2 and 1/4, is opaque at the first sample after many jumps, where the fit needs the
// jumped run's last sample (leaving it out, or taking the one a step before, fails).
TEST(EmptySpaceSkipping, DeepShadowMapsAreTheSamePoints) {
    auto gl = GLContext::create(GLBackend::OSMesa);
    ShaderManager shaders;
    const std::shared_ptr<Volume> block = blockOnBrickFaces();
    int overflowed = 0;
    for (int volume = 0; volume < 2; ++volume) {
        Network net;
        std::unique_ptr<Processor> made;
        if (volume == 0) {
            made = generatedVolume("torus", 48);
        } else {
            auto feed = std::make_unique<VolumeFeed>();
            feed->volume = block;
            made = std::move(feed);
        }
        Processor& src = net.addProcessor(std::move(made), "source");
        auto& tf = add<TransferFunctionSource>(net, "tf");
        tf.keys.fromString(volume == 0 ? "0 0 0 0 0; 0.4 0 0 0 0; 0.6 1 0.7 0.4 0.6; 1 1 1 1 0.9"
                                       : "0 0 0 0 0; 0.3 0 0 0 0; 0.35 1 1 1 0.5; 1 1 1 1 0.5");
        auto& dsm = add<DeepShadowMapper>(net, "dsm");
        net.connect(*src.outport("volume"), dsm.volume);
        net.connect(tf.tf, dsm.tf);
        dsm.resolution.set(40);
        Evaluator ev(net, gl.get(), &shaders);
        const std::vector<float> rates = volume == 0 ? std::vector<float>{1.0f, 1.5f}
                                                     : std::vector<float>{0.5f, 0.25f};
        for (const char* light : {"type=point;position=2 3 2", "type=directional;position=0.3 1 0.2"})
            for (float rate : rates)
                for (float bound : {0.01f, 0.0f})
                    for (int layers : {16, 3}) {
                        dsm.light.fromString(light);
                        dsm.samplingRate.set(rate);
                        dsm.errorBound.set(bound);
                        dsm.layers.set(layers);
                        std::vector<float> points[2];
                        double overflow[2] = {0, 0}, samples[2] = {0, 0};
                        for (int skip = 0; skip < 2; ++skip) {
                            dsm.emptySpaceSkipping.set(skip == 1);
                            auto rep = ev.evaluate({&dsm});
                            ASSERT_TRUE(rep.ok()) << rep.errors.front();
                            EXPECT_EQ(rep.find("dsm")->stats.at("computed"), 1.0);
                            points[skip] = dsm.deepShadowMap.data()->points->readFloats(2);
                            overflow[skip] = rep.find("dsm")->stats.at("overflowTexels");
                            samples[skip] = rep.find("dsm")->stats.at("samples");
                        }
                        const std::string what = std::string(volume == 0 ? "torus, " : "block, ") +
                                                 light + ", rate " + std::to_string(rate) +
                                                 ", bound " + std::to_string(bound) + ", layers " +
                                                 std::to_string(layers);
                        EXPECT_EQ(points[1], points[0]) << what;
                        EXPECT_EQ(overflow[1], overflow[0]) << what;
                        overflowed += overflow[0] > 0;
                        // The air before the object is jumped (measured: a third of the
                        // samples are left on the torus).
                        EXPECT_LT(samples[1], 0.8 * samples[0]) << what;
                        // Not vacuous: some texels are shadowed (T < 1/2 at the last layer).
                        int shadowed = 0;
                        for (std::size_t k = 1; k < points[0].size(); k += 2) shadowed += points[0][k] < 0.5f;
                        EXPECT_GT(shadowed, 100) << what;
                    }
    }
    EXPECT_GT(overflowed, 0);
    shaders.clear();
}

// Brick ranges hold every voxel a trilinear sample in the brick reads; occupancy follows
// the lookup table's texels.
TEST(EmptySpaceSkipping, BrickRangesAndOccupancy) {
    Volume v(glm::ivec3(20, 10, 10), VoxelType::UInt8);
    std::fill_n(v.as<std::uint8_t>(), v.voxelCount(), std::uint8_t(0));
    v.setVoxel(8, 3, 3, 255);  // the first voxel of brick x = 1, in brick 0's apron
    BrickRanges r = computeBrickRanges(v, 8);
    EXPECT_EQ(r.bricks, glm::ivec3(3, 2, 2));
    EXPECT_FLOAT_EQ(r.range[0].y, 1.0f);  // brick (0,0,0) reads voxel 8 through its apron
    EXPECT_FLOAT_EQ(r.range[1].y, 1.0f);  // brick (1,0,0) holds it
    EXPECT_FLOAT_EQ(r.range[2].y, 0.0f);  // brick (2,0,0) starts at voxel 16: too far
    TransferFunction tf;
    tf.setKeys({{0.0f, {0, 0, 0, 0}}, {0.5f, {0, 0, 0, 0}}, {1.0f, {1, 1, 1, 1}}});
    auto occ = brickOccupancy(r, tf);
    EXPECT_EQ(occ[0], 1);
    EXPECT_EQ(occ[1], 1);
    EXPECT_EQ(occ[2], 0);
    // An iso value keeps the bricks that reach it, transparent or not.
    TransferFunction clear;
    clear.setKeys({{0.0f, {0, 0, 0, 0}}, {1.0f, {0, 0, 0, 0}}});
    EXPECT_EQ(brickOccupancy(r, clear)[0], 0);
    EXPECT_EQ(brickOccupancy(r, clear, 0.7)[0], 1);
    EXPECT_EQ(brickOccupancy(r, clear, 0.7)[2], 0);
}

// A point on the volume's far face (p dims = dims) or a rounding error beyond it reads the
// last voxel through the edge clamp, so it belongs to the last voxel's brick and sub-brick:
// with 6 voxels along x, 4^3 bricks and 2^3 sub-bricks, x = 1 once fell into a sub-brick past
// the volume (no bit: "empty") while its sample read the opaque voxel x = 5.
TEST(EmptySpaceSkipping, PointsOnTheFarFaceBelongToTheLastVoxel) {
    test::TestShaderGL g;
    ShaderManager& shaders = g.shaders;
    auto volume = std::make_shared<Volume>(glm::ivec3(6), VoxelType::UInt8);
    for (int z = 0; z < 6; ++z)
        for (int y = 0; y < 6; ++y)
            for (int x = 0; x < 6; ++x) volume->setVoxel(x, y, z, x == 5 ? 255 : 0);
    TransferFunction tf;
    tf.setKeys({{0.0f, {1, 1, 1, 0}}, {0.5f, {1, 1, 1, 0}}, {0.6f, {1, 1, 1, 1}}, {1.0f, {1, 1, 1, 1}}});
    OccupancyCache cache;
    cache.update(volume, tf);
    struct Query {
        glm::vec3 p;
        float empty;
    };
    const std::vector<Query> queries{
        {{1.0f, 0.5f, 0.5f}, 0.0f},          // on the far face: voxel 5
        {{1.0000001f, 0.5f, 0.5f}, 0.0f},    // a rounding error beyond it
        {{1.0f, 1.0f, 1.0f}, 0.0f},          // the far corner
        {{11.0f / 12.0f, 0.5f, 0.5f}, 0.0f}, // voxel 5's centre
        {{0.75f, 0.5f, 0.5f}, 0.0f},         // voxel 4: the sub-brick of voxels 4-5
        {{0.1f, 0.5f, 0.5f}, 1.0f},          // brick 0, its apron voxel 4 transparent
        {{0.55f, 1.0f, 1.0f}, 1.0f},         // voxel 3, on the far faces of y and z
        {{-1e-7f, 0.5f, 0.5f}, 1.0f},        // before the near face: voxel 0
    };
    std::vector<glm::vec4> points;
    for (const Query& q : queries) points.push_back(glm::vec4(q.p, 0.0f));
    const std::vector<float> got = runPointShader(shaders, "emptyregion.comp", cache, glm::vec3(6.0f), points,
                                                  points.size());
    for (std::size_t k = 0; k < queries.size(); ++k)
        EXPECT_EQ(got[k], queries[k].empty) << "point " << k << " (" << queries[k].p.x << ", "
                                            << queries[k].p.y << ", " << queries[k].p.z << ")";
}

// emptyOctant, which every jump of the Raycaster's takes, says a point is empty exactly where
// its brick or its sub-brick is, for every octant, and the box it gives holds the point and
// no occupied brick (a cube in the octant) or no occupied sub-brick (a sub-brick): random
// points in a 26 x 23 x 21 volume (partial bricks at the far edges) with a few opaque voxels,
// checked against the CPU's occupancy of 4^3 bricks and 2^3 sub-bricks. It fails with the
// cube on the wrong side of its brick, which no image shows (the jump is then one brick).
TEST(EmptySpaceSkipping, OctantBoxesAreEmpty) {
    test::TestShaderGL g;
    ShaderManager& shaders = g.shaders;
    const glm::ivec3 dims(26, 23, 21);
    auto volume = std::make_shared<Volume>(dims, VoxelType::UInt8);
    std::fill_n(volume->as<std::uint8_t>(), volume->voxelCount(), std::uint8_t(0));
    for (glm::ivec3 v : {glm::ivec3(3, 4, 5), glm::ivec3(17, 9, 2), glm::ivec3(12, 20, 15), glm::ivec3(25, 0, 20),
                         glm::ivec3(9, 9, 9), glm::ivec3(10, 9, 9)})
        volume->setVoxel(v.x, v.y, v.z, 255);
    TransferFunction tf;
    tf.setKeys({{0.0f, {1, 1, 1, 0}}, {0.5f, {1, 1, 1, 0}}, {0.6f, {1, 1, 1, 1}}, {1.0f, {1, 1, 1, 1}}});
    OccupancyCache cache(kDefaultBrickSize, true);
    cache.update(volume, tf);
    ASSERT_TRUE(cache.octants() && cache.ready());
    const BrickRanges bricks = computeBrickRanges(*volume, 4), subs = computeBrickRanges(*volume, 2);
    const std::vector<std::uint8_t> occupied = brickOccupancy(bricks, tf), subOccupied = brickOccupancy(subs, tf);
    const auto occupiedAt = [](const BrickRanges& r, const std::vector<std::uint8_t>& o, glm::ivec3 c) {
        return o[(std::size_t(c.z) * std::size_t(r.bricks.y) + std::size_t(c.y)) * std::size_t(r.bricks.x) +
                 std::size_t(c.x)] != 0;
    };
    // Any occupied cell of `r` (cells of `size` voxels) overlapping the open box (lo, hi)?
    const auto boxHitsOccupied = [&](const BrickRanges& r, const std::vector<std::uint8_t>& o, int size,
                                     glm::vec3 lo, glm::vec3 hi) {
        const glm::vec3 cl = lo * glm::vec3(dims) / float(size), ch = hi * glm::vec3(dims) / float(size);
        const glm::ivec3 a = glm::max(glm::ivec3(glm::floor(cl + 1e-3f)), glm::ivec3(0));
        const glm::ivec3 b = glm::min(glm::ivec3(glm::ceil(ch - 1e-3f)), r.bricks);
        for (int z = a.z; z < b.z; ++z)
            for (int y = a.y; y < b.y; ++y)
                for (int x = a.x; x < b.x; ++x)
                    if (occupiedAt(r, o, {x, y, z})) return true;
        return false;
    };
    std::vector<glm::vec4> points;
    std::uint32_t seed = 12345;
    const auto next = [&] { seed = seed * 1664525u + 1013904223u; return float(seed >> 8) / float(1 << 24); };
    for (int k = 0; k < 400; ++k) points.push_back(glm::vec4(next(), next(), next(), float(k % 8)));
    // On the far faces (where the last brick's second sub-brick lies past the last voxel along
    // x: 26 voxels in bricks of 4), a rounding error beyond them and before the near faces:
    // the last (first) voxel's brick and sub-brick, for every octant.
    // Voxel (25, 0, 20) is occupied: its sub-brick is the first of its brick along x.
    for (glm::vec3 p : {glm::vec3(1.0f, 0.0f, 0.99f), glm::vec3(1.0000001f, 1e-7f, 0.999f),
                        glm::vec3(1.0f, 0.5f, 0.5f), glm::vec3(1.0000001f, 0.97f, 0.03f), glm::vec3(1.0f),
                        glm::vec3(0.99f, 1.0f, 1.0f), glm::vec3(-1e-7f, 0.5f, 1.0f), glm::vec3(0.0f)})
        for (int octant = 0; octant < 8; ++octant) points.push_back(glm::vec4(p, float(octant)));
    // Two vec4 per point: (empty, lo) and (hi, 0).
    const std::vector<float> raw =
        runPointShader(shaders, "emptyoctant.comp", cache, glm::vec3(dims), points, 8 * points.size());
    std::vector<glm::vec4> got(2 * points.size());
    for (std::size_t k = 0; k < got.size(); ++k)
        got[k] = glm::vec4(raw[4 * k], raw[4 * k + 1], raw[4 * k + 2], raw[4 * k + 3]);
    int empties = 0, cubes = 0;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const glm::vec3 p(points[k]);
        const glm::ivec3 voxel = glm::clamp(glm::ivec3(glm::floor(p * glm::vec3(dims))), glm::ivec3(0), dims - 1);
        const bool brickEmpty = !occupiedAt(bricks, occupied, voxel / 4);
        const bool subEmpty = !occupiedAt(subs, subOccupied, voxel / 2);
        const bool empty = got[2 * k].x != 0.0f;
        const glm::vec3 lo(got[2 * k].y, got[2 * k].z, got[2 * k].w), hi(got[2 * k + 1]);
        EXPECT_EQ(empty, brickEmpty || subEmpty) << "point " << k;
        if (!empty) continue;
        ++empties;
        EXPECT_TRUE(glm::all(glm::lessThanEqual(lo, p + 1e-6f)) && glm::all(glm::lessThanEqual(p, hi + 1e-6f)))
            << "point " << k << " outside its box";
        if (brickEmpty) {
            ++cubes;
            EXPECT_FALSE(boxHitsOccupied(bricks, occupied, 4, lo, hi)) << "point " << k << " octant " << points[k].w;
        } else {
            EXPECT_FALSE(boxHitsOccupied(subs, subOccupied, 2, lo, hi)) << "point " << k << " octant " << points[k].w;
        }
    }
    EXPECT_GT(empties, 300);
    EXPECT_GT(cubes, 250);
}

// The brick jumps' slab test on a ray prepared once (BoxRay: 1/d per axis) gives the general
// test's exit and entry but for rounding, whatever the signs of d, and an axis along which
// the ray does not move (0, -0, NaN) limits neither. A short jump would only cost iterations,
// which no image or sample count shows: this compares the parameters themselves.
TEST(EmptySpaceSkipping, BoxRayJumpsAsTheGeneralSlabTest) {
    test::TestShaderGL g;
    ShaderManager& shaders = g.shaders;
    struct Case {
        glm::vec4 o, d, lo, hi;
    };
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const glm::vec4 lo(0.4f, 0.4f, 0.4f, 0), hi(0.6f, 0.6f, 0.6f, 0);
    const std::vector<Case> cases{
        {{0.1f, 0.2f, 0.3f, 0}, {1.0f, 0.5f, 0.25f, 0}, lo, hi},      // exit 0.5, entry 0.4
        {{0.9f, 0.8f, 0.7f, 0}, {-1.0f, -0.5f, -0.25f, 0}, lo, hi},   // the mirror image
        {{0.1f, 0.5f, 0.5f, 0}, {1.0f, 0.0f, 0.0f, 0}, lo, hi},       // along x only
        {{0.9f, 0.5f, 0.5f, 0}, {-1.0f, -0.0f, 0.0f, 0}, lo, hi},     // -0
        {{0.1f, 0.5f, 0.5f, 0}, {1.0f, nan, 0.0f, 0}, lo, hi},        // NaN
        {{0.5f, 0.5f, 0.5f, 0}, {0.0f, 0.0f, 0.0f, 0}, lo, hi},       // not moving: +-1e30
        {{0.45f, 0.5f, 0.55f, 0}, {0.3f, -0.7f, 0.2f, 0}, lo, hi},    // from inside
        {{0.4f, 0.5f, 0.5f, 0}, {0.0f, 1e-3f, 0.0f, 0}, lo, hi},      // on a face, grazing
    };
    ProgramSpec spec;
    spec.compute = "boxray.comp";
    auto program = shaders.program(spec);
    program->use();
    program->setUniform("count", int(cases.size()));
    const std::vector<glm::vec4> got = test::runOverBuffers<glm::vec4>(*program, cases, cases.size(), 1);
    const auto close = [](float a, float b) {
        return a == b || std::abs(a - b) <= 1e-6f * std::max(std::abs(a), std::abs(b));
    };
    for (std::size_t k = 0; k < cases.size(); ++k) {
        EXPECT_TRUE(close(got[k].z, got[k].x)) << "case " << k << ": exit " << got[k].z << " against " << got[k].x;
        EXPECT_TRUE(close(got[k].w, got[k].y)) << "case " << k << ": entry " << got[k].w << " against " << got[k].y;
    }
    EXPECT_NEAR(got[0].x, 0.5f, 1e-6f);
    EXPECT_NEAR(got[0].y, 0.4f, 1e-6f);
    EXPECT_NEAR(got[1].z, 0.5f, 1e-6f);
    EXPECT_NEAR(got[2].z, 0.5f, 1e-6f);
    EXPECT_NEAR(got[4].w, 0.3f, 1e-6f);
    EXPECT_EQ(got[5].z, 1e30f);
    EXPECT_EQ(got[5].w, -1e30f);
}

// The ranges (read one axis at a time) are the min and max over each brick and its apron
// read voxel by voxel, for float voxels with NaNs (read as 0, as the texture holds them) and
// odd sizes with partial bricks.
TEST(EmptySpaceSkipping, BrickRangesAreTheMinAndMaxOverTheApron) {
    Volume v(glm::ivec3(13, 7, 10), VoxelType::Float32);
    std::uint32_t state = 3;
    for (std::size_t k = 0; k < v.voxelCount(); ++k) {
        state = state * 1664525u + 1013904223u;
        v.as<float>()[k] = (state >> 28) == 0 ? NAN : float(state >> 8) / float(1 << 24) * 3.0f - 1.0f;
    }
    const ReferenceField field(v);
    for (int b : {1, 2, 3, 4, 8}) {
        const BrickRanges r = computeBrickRanges(v, b);
        EXPECT_EQ(r.bricks, (v.dims() + b - 1) / b);
        for (int bz = 0; bz < r.bricks.z; ++bz)
            for (int by = 0; by < r.bricks.y; ++by)
                for (int bx = 0; bx < r.bricks.x; ++bx) {
                    double lo = INFINITY, hi = -INFINITY;
                    for (int k = bz * b - 1; k <= bz * b + b; ++k)
                        for (int j = by * b - 1; j <= by * b + b; ++j)
                            for (int i = bx * b - 1; i <= bx * b + b; ++i) {
                                const double x = field.voxel(i, j, k);  // clamped indices
                                lo = std::min(lo, x);
                                hi = std::max(hi, x);
                            }
                    const glm::vec2 want(float(volumeValueToTF(v, lo)), float(volumeValueToTF(v, hi)));
                    const std::size_t idx =
                        (std::size_t(bz) * std::size_t(r.bricks.y) + std::size_t(by)) * std::size_t(r.bricks.x) +
                        std::size_t(bx);
                    ASSERT_EQ(r.range[idx], want) << "brick size " << b << " at " << bx << " " << by << " " << bz;
                }
    }
}

// Bricks of twice the edge from the sub-bricks' ranges are the bricks computed from the
// voxels (odd sizes: partial bricks at the far edges); each brick's sub-brick bits follow the
// sub-bricks' occupancy.
TEST(EmptySpaceSkipping, SubBricksCoarsenToBricksAndPackIntoBits) {
    Volume v(glm::ivec3(11, 6, 9), VoxelType::UInt8);
    std::uint32_t state = 7;
    for (std::size_t k = 0; k < v.voxelCount(); ++k) {
        state = state * 1664525u + 1013904223u;
        v.as<std::uint8_t>()[k] = std::uint8_t(state >> 24);
    }
    const BrickRanges fine = computeBrickRanges(v, 2);
    const BrickRanges coarse = coarsenBrickRanges(fine);
    const BrickRanges direct = computeBrickRanges(v, 4);
    EXPECT_EQ(coarse.brickSize, 4);
    EXPECT_EQ(coarse.bricks, direct.bricks);
    ASSERT_EQ(coarse.range.size(), direct.range.size());
    for (std::size_t k = 0; k < direct.range.size(); ++k) EXPECT_EQ(coarse.range[k], direct.range[k]) << k;

    const glm::ivec3 sub(3, 2, 1), bricks(2, 1, 1);
    // Sub-bricks (x, y): (0,0) (2,0) (1,1) occupied; (2, *) lie in brick 1, whose x = 1 half
    // is past the far edge.
    std::vector<std::uint8_t> occ{1, 0, 1, 0, 1, 0};
    EXPECT_EQ(subBrickMasks(occ, sub, bricks), (std::vector<std::uint8_t>{1u | (1u << 3), 1u}));
    EXPECT_THROW(subBrickMasks(occ, sub, {1, 1, 1}), Error);
    EXPECT_THROW(subBrickMasks({1, 0}, sub, bricks), Error);
}

// The empty bricks between a row's first and last occupied one, over the rows along x, y, z.
TEST(EmptySpaceSkipping, InteriorEmptyFraction) {
    // x: 1 0 0 1 is a span of 4 with 2 empty; along y and z each occupied brick is a span of
    // 1; the empty columns have no span.
    EXPECT_DOUBLE_EQ(interiorEmptyFraction({1, 0, 0, 1}, {4, 1, 1}), 2.0 / 8.0);
    EXPECT_DOUBLE_EQ(interiorEmptyFraction({0, 1, 1, 0}, {4, 1, 1}), 0.0);
    EXPECT_DOUBLE_EQ(interiorEmptyFraction({0, 0, 0, 0}, {2, 2, 1}), 0.0);
    // 2 x 2 x 1 with one empty corner: no row has an empty brick between occupied ones.
    EXPECT_DOUBLE_EQ(interiorEmptyFraction({1, 1, 1, 0}, {2, 2, 1}), 0.0);
    try {
        interiorEmptyFraction({1, 0}, {2, 2, 1});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("2 bricks for a grid of 2x2x1"), std::string::npos)
            << e.what();
    }
}

// Each empty brick holds its Chebyshev distance to the nearest occupied one (the brick at the
// centre of a box of (2d - 1)^3 empty bricks that the shaders jump over at once), capped at 255.
TEST(EmptySpaceSkipping, EmptyDistanceIsTheChebyshevDistanceToTheNearestOccupiedBrick) {
    const glm::ivec3 g(11, 7, 5);
    std::vector<std::uint8_t> occupied(std::size_t(g.x * g.y * g.z), 0);
    auto at = [&](int x, int y, int z) { return (std::size_t(z) * g.y + y) * g.x + x; };
    occupied[at(1, 1, 1)] = 1;
    occupied[at(9, 5, 3)] = 1;
    occupied[at(6, 0, 4)] = 1;
    std::vector<std::uint8_t> d = emptyDistance(occupied, g);
    for (int z = 0; z < g.z; ++z)
        for (int y = 0; y < g.y; ++y)
            for (int x = 0; x < g.x; ++x) {
                int best = 1 << 20;
                for (int k = 0; k < int(occupied.size()); ++k) {
                    if (!occupied[std::size_t(k)]) continue;
                    int ox = k % g.x, oy = (k / g.x) % g.y, oz = k / (g.x * g.y);
                    best = std::min(best, std::max({std::abs(x - ox), std::abs(y - oy), std::abs(z - oz)}));
                }
                EXPECT_EQ(int(d[at(x, y, z)]), best) << x << " " << y << " " << z;
            }
    EXPECT_EQ(d[at(1, 1, 1)], 0);
    EXPECT_EQ(d[at(4, 4, 4)], 3);  // (1, 1, 1) is 3 away, (6, 0, 4) 4 and (9, 5, 3) 5
    // Nothing occupied: every brick as far as the cap; and the cap on a long row.
    EXPECT_EQ(emptyDistance({0, 0, 0}, {3, 1, 1}), (std::vector<std::uint8_t>{255, 255, 255}));
    std::vector<std::uint8_t> row(300, 0);
    row[0] = 1;
    std::vector<std::uint8_t> r = emptyDistance(row, {300, 1, 1});
    EXPECT_EQ(r[1], 1);
    EXPECT_EQ(r[254], 254);
    EXPECT_EQ(r[255], 255);
    EXPECT_EQ(r[299], 255);
    EXPECT_THROW(emptyDistance({1, 0}, {2, 2, 1}), Error);
}

// Each empty brick holds per octant the edge of the largest cube of empty bricks that has it
// in its corner and reaches into the octant (bricks beyond the grid empty), capped at 255:
// brute force on a grid with a few occupied bricks, every brick and every octant.
TEST(EmptySpaceSkipping, OctantDistanceIsTheLargestEmptyCubeInTheOctant) {
    const glm::ivec3 g(9, 7, 6);
    std::vector<std::uint8_t> occupied(std::size_t(g.x * g.y * g.z), 0);
    auto at = [&](int x, int y, int z) { return (std::size_t(z) * g.y + y) * g.x + x; };
    occupied[at(1, 1, 1)] = 1;
    occupied[at(7, 5, 3)] = 1;
    occupied[at(4, 0, 5)] = 1;
    occupied[at(2, 6, 0)] = 1;
    auto occupiedAt = [&](int x, int y, int z) {
        return x >= 0 && y >= 0 && z >= 0 && x < g.x && y < g.y && z < g.z && occupied[at(x, y, z)] != 0;
    };
    const std::vector<std::uint8_t> d = octantDistances(occupied, g);
    ASSERT_EQ(d.size(), 8 * occupied.size());
    for (int z = 0; z < g.z; ++z)
        for (int y = 0; y < g.y; ++y)
            for (int x = 0; x < g.x; ++x)
                for (int octant = 0; octant < 8; ++octant) {
                    const int sx = octant & 1, sy = (octant >> 1) & 1, sz = octant >> 2;
                    const glm::ivec3 step(sx ? -1 : 1, sy ? -1 : 1, sz ? -1 : 1);
                    // The largest edge e whose cube {c + step * j, j in [0, e)^3} is empty.
                    int edge = 0;
                    for (bool empty = true; empty && edge < 255;) {
                        const int e = edge + 1;  // does the cube of edge e stay empty?
                        for (int k = 0; k < e && empty; ++k)
                            for (int j = 0; j < e && empty; ++j)
                                for (int i = 0; i < e && empty; ++i)
                                    empty = !occupiedAt(x + step.x * i, y + step.y * j, z + step.z * k);
                        if (empty) edge = e;
                        if (edge > 20) edge = 255;  // beyond every occupied brick: the cap
                    }
                    const std::size_t byte = 8 * at(x, y, z) + std::size_t(4 * sx + sy + 2 * sz);
                    EXPECT_EQ(int(d[byte]), edge) << x << " " << y << " " << z << " octant " << octant;
                }
    // The octants differ: (2, 2, 2) has the occupied (1, 1, 1) right behind it.
    EXPECT_EQ(d[8 * at(2, 2, 2) + 4 + 1 + 2], 1);  // toward -x -y -z
    EXPECT_GT(d[8 * at(2, 2, 2)], 1);               // toward +x +y +z
    EXPECT_THROW(octantDistances({1, 0}, {2, 2, 1}), Error);
}

// The octant texture: an empty brick's bytes are 127 + its distances (capped at 128), an
// occupied brick's are its sub-brick bits, low four in channels x and y of both texels, high
// four in z and w.
TEST(EmptySpaceSkipping, OctantTexelsHoldDistancesOrSubBrickBits) {
    const glm::ivec3 g(3, 1, 1);
    const std::vector<std::uint8_t> occupied{1, 0, 0};
    const std::vector<std::uint8_t> masks{0xa5, 0xff, 0xff};
    const std::vector<std::uint8_t> d = octantDistances(occupied, g);
    const std::vector<std::uint8_t> t = octantTexels(d, masks);
    ASSERT_EQ(t.size(), 24u);
    for (int j = 0; j < 8; ++j) EXPECT_EQ(int(t[std::size_t(j)]), (j & 2) ? 0xa : 0x5) << j;
    // Brick 1 looks toward +x at brick 2 and beyond the grid (empty: 255, capped at 128), and
    // toward -x at the occupied brick 0 (1).
    EXPECT_EQ(int(t[8 + 0]), 127 + 128);
    EXPECT_EQ(int(t[8 + 4]), 127 + 1);
    EXPECT_EQ(int(t[16 + 4]), 127 + 2);
    EXPECT_THROW(octantTexels(d, {1, 2}), Error);
}

}  // namespace lucent::test
