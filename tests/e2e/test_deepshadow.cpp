// Deep shadow maps (docs/deepshadowmaps.md): the DeepShadowMapper's error bound, texel by
// texel, against the transmittance it sampled and against a double-precision recomputation
// of the same rays; its overflow count against the CPU mirror (core/deepshadow.h); the
// Raycaster's deep shadows against the exact shadows of the reference; degenerate maps and
// lights; and what a camera or light change re-runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/deepshadow.h"
#include "core/image/metrics.h"
#include "core/io/volumeio.h"
#include "core/reference/referencefield.h"
#include "core/scene.h"
#include "processors/deepshadowmapper.h"
#include "tests/e2e/testscene.h"

using namespace lucent;
using namespace lucent::test;

namespace {

using Points = std::vector<DeepShadowPoint>;

// The scene of tests/e2e/test_shadows.cpp.
constexpr const char* kCornellTF =
    "0 0 0 0 0; 0.15 0 0 0 0; 0.25 1 0.25 0.2 0.5; 0.5 0.25 1 0.3 0.5; 0.75 0.9 0.9 0.85 0.5; "
    "1 1 0.9 0.4 0.9";
constexpr const char* kCornellCamera = "eye=0.3 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38";
constexpr const char* kSideLight =
    "type=directional;position=0.6 1 0.5;ambient=0.2 0.2 0.2;diffuse=0.9 0.9 0.9;"
    "specular=0.3 0.3 0.3;attenuation=1 0 0";
// A point light at the centre of the box: the omnidirectional frame.
constexpr const char* kInsideLight =
    "type=point;position=0 0.1 0;ambient=0.2 0.2 0.2;diffuse=0.9 0.9 0.9;"
    "specular=0.3 0.3 0.3;attenuation=1 0 0";

// Float rounding of the GPU's compression and of the stored depths, on top of the bound.
// Measured: at most 7e-9 over the bound, for every bound and layer count below.
constexpr double kFloatTolerance = 2e-5;

std::shared_ptr<Volume> cornell(int n = 32) {
    return generateVolume("cornell", glm::ivec3(n), VoxelType::UInt8);
}

/// VolumeFeed -> DeepShadowMapper <- TransferFunction, evaluated on its own.
struct MapperRig {
    std::unique_ptr<GLContext> gl = GLContext::create(GLBackend::OSMesa);
    ShaderManager shaders;
    std::unique_ptr<Network> net = std::make_unique<Network>();
    VolumeFeed* source;
    TransferFunctionSource* tf;
    DeepShadowMapper* dsm;
    std::unique_ptr<Evaluator> ev;

    explicit MapperRig(std::shared_ptr<Volume> volume) {
        source = &add<VolumeFeed>(*net, "source");
        source->volume = std::move(volume);
        tf = &add<TransferFunctionSource>(*net, "tf");
        dsm = &add<DeepShadowMapper>(*net, "dsm");
        net->connect(source->out, dsm->volume);
        net->connect(tf->tf, dsm->tf);
        tf->keys.fromString(kCornellTF);
        dsm->light.fromString(kSideLight);
        dsm->captureSamples = true;
        ev = std::make_unique<Evaluator>(*net, gl.get(), &shaders);
    }
    ~MapperRig() {
        ev.reset();
        net.reset();
        shaders.clear();
    }
    ProcessorRun run() {
        auto rep = ev->evaluate({dsm});
        EXPECT_TRUE(rep.ok()) << (rep.errors.empty() ? "" : rep.errors.front());
        return *rep.find("dsm");
    }
    /// Every texel's layers as the GPU stored them (index x + y * resolution).
    std::vector<Points> layers() const {
        const DeepShadowMap& m = *dsm->deepShadowMap.data();
        std::vector<float> raw = m.points->readFloats(2);
        std::size_t texels = std::size_t(m.size.x) * m.size.y;
        std::vector<Points> out(texels);
        for (int k = 0; k < m.layers; ++k)
            for (std::size_t t = 0; t < texels; ++t) {
                const float* p = &raw[(t * std::size_t(m.layers) + std::size_t(k)) * 2];
                out[t].push_back({double(p[0]), double(p[1])});
            }
        return out;
    }
};

/// The sampled transmittance of texel (x, y) recomputed in double on the CPU reference's
/// field and transfer function: the LightFrame ray, clipped to the box like
/// lightRayInVolume, sampled like sampleTransmittance. Empty when the ray misses.
Points referenceSamples(const DeepShadowMap& m, const ReferenceField& field,
                        const TransferFunction& tf, int x, int y, double rate,
                        std::optional<int> wholeSteps) {
    glm::dmat4 worldToTexture =
        glm::inverse(glm::dmat4(volumeTextureToWorld(field.volume())));
    glm::dvec3 ow, dw;
    m.frame.ray({(x + 0.5) / m.size.x, (y + 0.5) / m.size.y}, ow, dw);
    glm::dvec3 o(worldToTexture * glm::dvec4(ow, 1.0)), d(worldToTexture * glm::dvec4(dw, 0.0));
    double s0 = 0.0, s1 = 1e300;
    for (int i = 0; i < 3; ++i) {
        if (d[i] == 0.0) {
            if (o[i] < 0.0 || o[i] > 1.0) return {};
            continue;
        }
        double a = -o[i] / d[i], b = (1.0 - o[i]) / d[i];
        s0 = std::max(s0, std::min(a, b));
        s1 = std::min(s1, std::max(a, b));
    }
    if (!(s1 > s0)) return {};
    return sampleTransmittance(
        s0, s1, glm::length(d * field.dims()), rate,
        [&](double s) { return referenceClassify(tf, field.tfCoordinate(o + d * s)).a; },
        wholeSteps);
}

/// What one map measured, texel by texel.
struct BoundCheck {
    std::int64_t overflowTexels = 0;    // as the DeepShadowMapper reported it
    std::int64_t flaggedTexels = 0;     // texels the capture marks overflowed
    std::int64_t mirrorOverflow = 0;    // the CPU mirror on the GPU's samples
    std::int64_t flagMismatches = 0;    // texels where GPU and mirror disagree
    int maxPointsUsed = 0;
    double maxError = 0.0;              // against the GPU's samples, texels that fit
    double maxErrorOverflowed = 0.0;    // the same where the layers ran out
    double maxErrorReference = 0.0;     // against the double recomputation, texels that fit
    double maxSampleDifference = 0.0;   // GPU samples against the double recomputation
    double maxDepthDifference = 0.0;
    double maxMirrorPointDifference = 0.0;  // GPU points against the mirror's
    int layoutErrors = 0;               // unused layers other than (kUnused, last T)
    int missedRays = 0, comparedTexels = 0;
    bool fixedStep = false;             // the rays took whole steps (statistic fixedStep)
};

BoundCheck checkBound(MapperRig& r, double bound, int layers, int resolution = 24) {
    r.dsm->errorBound.set(float(bound));
    r.dsm->layers.set(layers);
    r.dsm->resolution.set(resolution);
    ProcessorRun run = r.run();
    const DeepShadowMap& m = *r.dsm->deepShadowMap.data();
    EXPECT_EQ(m.layers, layers);
    EXPECT_EQ(m.size, glm::ivec2(resolution));
    const float fbound = float(bound);  // what the GPU was given
    ReferenceField field(*r.source->volume);
    const TransferFunction& tf = *r.tf->tf.data();
    std::vector<Points> gpu = r.layers();

    BoundCheck c;
    c.fixedStep = run.stats.at("fixedStep") != 0.0;
    c.overflowTexels = m.overflowTexels;
    EXPECT_EQ(run.stats.at("overflowTexels"), double(m.overflowTexels));
    c.maxPointsUsed = int(run.stats.at("maxPointsUsed"));
    for (int y = 0; y < resolution; ++y)
        for (int x = 0; x < resolution; ++x) {
            std::size_t t = std::size_t(y) * resolution + x;
            const Points& samples = r.dsm->capturedSamples[t];
            const Points& stored = gpu[t];
            bool flagged = r.dsm->capturedOverflowed[t];
            c.flaggedTexels += flagged;
            // Layout: points with increasing depths, then (kUnused, last T).
            std::size_t used = 0;
            while (used < stored.size() && stored[used].depth != kDeepShadowUnused) ++used;
            double lastT = used ? stored[used - 1].T : 1.0;
            for (std::size_t k = used; k < stored.size(); ++k)
                c.layoutErrors += stored[k].depth != kDeepShadowUnused || stored[k].T != lastT;
            for (std::size_t k = 1; k < used; ++k)
                c.layoutErrors += !(stored[k].depth > stored[k - 1].depth);
            if (samples.empty()) {
                ++c.missedRays;
                c.layoutErrors += used != 0 || flagged;
                continue;
            }
            DeepShadowCompression mirror = compressTransmittance(samples, fbound, layers);
            c.mirrorOverflow += mirror.overflowed;
            c.flagMismatches += mirror.overflowed != flagged;
            if (mirror.overflowed == flagged && mirror.points.size() == used)
                for (std::size_t k = 0; k < used; ++k)
                    c.maxMirrorPointDifference =
                        std::max({c.maxMirrorPointDifference,
                                  std::abs(mirror.points[k].depth - stored[k].depth),
                                  std::abs(mirror.points[k].T - stored[k].T)});
            double& worst = flagged ? c.maxErrorOverflowed : c.maxError;
            worst = std::max(worst, maxDeepShadowError(stored, samples));

            Points ref = referenceSamples(m, field, tf, x, y, r.dsm->samplingRate.get(),
                                          r.dsm->wholeStepExponent(glm::vec3(field.dims())));
            // A grazing ray, or n off by one: also where L rate lies within float rounding of
            // a whole number, which gives the GPU a partial step of almost no length that the
            // double recomputation may not take (or the other way round).
            if (ref.size() != samples.size()) continue;
            ++c.comparedTexels;
            for (std::size_t j = 0; j < ref.size(); ++j) {
                c.maxDepthDifference =
                    std::max(c.maxDepthDifference, std::abs(ref[j].depth - samples[j].depth));
                c.maxSampleDifference =
                    std::max(c.maxSampleDifference, std::abs(ref[j].T - samples[j].T));
            }
            if (!flagged)
                c.maxErrorReference =
                    std::max(c.maxErrorReference, maxDeepShadowError(stored, ref));
        }
    EXPECT_EQ(run.stats.at("texelsInVolume"), double(resolution * resolution - c.missedRays));
    std::printf("  bound %-7g layers %2d: max error %.3g (%+.2g over the bound; overflowed texels "
                "%.3g), vs double "
                "%.3g; overflow %lld (mirror %lld, %lld disagree) of %d, max points %d; "
                "samples vs double: T %.3g, depth %.3g; points vs mirror %.3g\n",
                bound, layers, c.maxError, c.maxError - double(fbound), c.maxErrorOverflowed,
                c.maxErrorReference,
                (long long)c.overflowTexels, (long long)c.mirrorOverflow,
                (long long)c.flagMismatches, resolution * resolution - c.missedRays,
                c.maxPointsUsed, c.maxSampleDifference, c.maxDepthDifference,
                c.maxMirrorPointDifference);
    return c;
}

}  // namespace

// Measured at 24x24 on the 32^3 Cornell box (318 of the 576 texels cross it), rate 1 (whole
// steps): where the layers sufficed the error is at most the bound + 1.1e-8; the texels that
// overflow (bounds 0.01, 1e-3, 1e-4, 5e-5) are 231, 249, 251, 251 with 4 layers, 21, 168,
// 174, 174 with 8 and none with 16 or 64 (at most 9, 13, 15, 15 points used), the CPU mirror
// agreeing on every texel. At rate 1.5 (even steps) 100 and 209 overflow with 8 layers, 0 and
// 1 with 16. The GPU's samples are up to 0.009 (rate 1.5: 0.011) from the double
// recomputation (float trilinear weights at the box's sharp walls, the 1024-entry TF table),
// hence the looser reference check.
TEST(DeepShadowMapperTest, HonoursItsErrorBoundWhereverTheLayersSuffice) {
    MapperRig r(cornell());
    // At rate 1 (the default) the rays take whole steps of one voxel; at 1.5 even steps.
    for (float rate : {1.0f, 1.5f})
    for (int layers : {4, 8, 16, 64})
        for (double bound : {0.01, 0.001, 0.0001, 0.00005}) {
            if (rate != 1.0f && (layers == 4 || layers == 64 || bound < 0.001)) continue;
            r.dsm->samplingRate.set(rate);
            BoundCheck c = checkBound(r, bound, layers);
            EXPECT_EQ(c.fixedStep, rate == 1.0f) << rate;
            EXPECT_EQ(c.layoutErrors, 0);
            EXPECT_LE(c.maxError, bound + kFloatTolerance) << bound << ", " << layers;
            EXPECT_EQ(c.flaggedTexels, c.overflowTexels);
            // The mirror in double and the GPU in float decide alike but where a sample sits
            // on the edge of its band: allow one texel in a hundred.
            EXPECT_LE(c.flagMismatches, 1 + c.comparedTexels / 100);
            EXPECT_LE(std::abs(c.mirrorOverflow - c.overflowTexels), 1 + c.comparedTexels / 100);
            EXPECT_LE(c.maxPointsUsed, layers);
            EXPECT_GT(c.comparedTexels, 300);
            EXPECT_LT(c.maxDepthDifference, 1e-5);
            EXPECT_LT(c.maxSampleDifference, 0.02);
            EXPECT_LE(c.maxErrorReference, bound + c.maxSampleDifference + kFloatTolerance);
            if (c.overflowTexels > 0) EXPECT_GT(c.maxErrorOverflowed, 0.0);
        }
}

TEST(DeepShadowMapperTest, BoundZeroTerminatesAndEveryTexelIsExactOrOverflows) {
    MapperRig r(cornell());
    for (int layers : {1, 16, 64}) {
        BoundCheck c = checkBound(r, 0.0, layers);
        EXPECT_EQ(c.layoutErrors, 0);
        EXPECT_LE(c.maxError, kFloatTolerance);  // every texel that did not overflow
        if (layers <= 16) EXPECT_GT(c.overflowTexels, 0);
        EXPECT_EQ(c.flaggedTexels, c.overflowTexels);
        EXPECT_LE(c.maxPointsUsed, layers);
    }
}

namespace {

/// The Cornell box beside its reference (as ShadowScene of test_shadows.cpp), with a
/// DeepShadowMapper feeding the Raycaster, lights linked.
struct DeepShadowScene : SideBySide {
    DeepShadowMapper* dsm;
    explicit DeepShadowScene(glm::ivec2 image = {48, 48}) : SideBySide(feed()) {
        net->setImageSize(image);
        tf->keys.fromString(kCornellTF);
        eep->camera.fromString(kCornellCamera);
        rc->property("shading")->fromString("phong");
        rc->property("light")->fromString(kSideLight);
        rc->property("shadowSamplingRate")->fromString("4");
        dsm = &add<DeepShadowMapper>(*net, "dsm");
        net->connect(*net->processor("source")->outport("volume"), dsm->volume);
        net->connect(tf->tf, dsm->tf);
        net->connect(dsm->deepShadowMap, rc->deepShadowMap);
        net->link(rc->light, dsm->light);
        configureGpu();
    }
    static std::unique_ptr<VolumeFeed> feed() {
        auto f = std::make_unique<VolumeFeed>();
        f->volume = cornell();
        return f;
    }
    void setShadows(const std::string& mode) {
        rc->property("shadows")->fromString(mode);
        configureGpu();
    }
};

/// The GPU's deep shadows against the reference's exact alpha shadows, as a fraction of the
/// shadows' own effect on the image (expectMatchesReference of test_shadows.cpp).
double relativeError(DeepShadowScene& s) {
    s.setShadows("none");
    s.run();
    Image unshadowed = s.cpu->image;
    s.setShadows("deepShadowMap");
    s.run();
    ImageMetrics m = compareImages(s.gpu->image, s.cpu->image);
    double effect = compareImages(unshadowed, s.cpu->image).rmse;
    std::printf("  resolution %d, layers %d, bound %g, rate %g: rmse %.3g, max %.3g against "
                "a shadow effect of %.3g\n",
                s.dsm->resolution.get(), s.dsm->layers.get(), s.dsm->errorBound.get(),
                s.dsm->samplingRate.get(), m.rmse, m.maxAbs, effect);
    EXPECT_EQ(m.nanPixels, 0u);
    EXPECT_GT(effect, 0.03);
    return m.rmse / effect;
}

}  // namespace

// Measured with the defaults (256 texels, 16 layers, bound 0.01, rate 1): RMSE 1.8e-3 against
// an effect of 0.163, 1.1 % (alpha shadow rays at rate 4: 0.5 %); 32 texels and bound 0.1:
// 1.2e-2, 7.5 %.
TEST(DeepShadowMapperTest, RaycasterDeepShadowsMatchTheExactReference) {
    DeepShadowScene s;
    EXPECT_LT(relativeError(s), 0.04);
    // A coarse map and a loose bound are visibly further off, but still shadows.
    s.dsm->resolution.set(32);
    s.dsm->errorBound.set(0.1f);
    EXPECT_LT(relativeError(s), 0.25);
}

namespace {

/// Scene (source -> eep -> raycaster -> grab) with a DeepShadowMapper on the raycaster.
struct DeepShadowRender : Scene {
    DeepShadowMapper* dsm;
    explicit DeepShadowRender(const char* light) : Scene(DeepShadowScene::feed()) {
        net->setImageSize({32, 32});
        tf->keys.fromString(kCornellTF);
        eep->camera.fromString(kCornellCamera);
        rc->shading.fromString("phong");
        rc->light.fromString(light);
        rc->shadows.fromString("deepShadowMap");
        dsm = &add<DeepShadowMapper>(*net, "dsm");
        net->connect(*source->outport("volume"), dsm->volume);
        net->connect(tf->tf, dsm->tf);
        net->connect(dsm->deepShadowMap, rc->deepShadowMap);
        net->link(rc->light, dsm->light);
    }
    /// Non-finite channels of the image, and its mean red.
    std::pair<int, double> inspect() const {
        int bad = 0;
        double sum = 0.0;
        const Image& im = grab->image;
        for (int y = 0; y < im.height; ++y)
            for (int x = 0; x < im.width; ++x) {
                for (int ch = 0; ch < 4; ++ch) bad += !std::isfinite(im.at(x, y, ch));
                sum += im.at(x, y, 0);
            }
        return {bad, sum / (im.width * im.height)};
    }
};

}  // namespace

TEST(DeepShadowMapperTest, TinyMapsAndALightInsideTheVolumeGiveFiniteImages) {
    for (const char* light : {kSideLight, kInsideLight})
        for (int res : {1, 3, 256}) {
            DeepShadowRender s(light);
            s.dsm->resolution.set(res);
            auto rep = s.run();
            auto [bad, mean] = s.inspect();
            EXPECT_EQ(bad, 0) << light << ", " << res;
            EXPECT_GT(mean, 0.0) << light << ", " << res;
            std::printf("  %s light, %dx%d map: mean red %.4f, overflow %g\n",
                        light == kSideLight ? "directional" : "inside", res, res, mean,
                        rep.find("dsm")->stats.at("overflowTexels"));
        }
    // The light inside: every texel's ray starts at the light (depth 0) and leaves the box.
    DeepShadowRender s(kInsideLight);
    s.run();
    EXPECT_EQ(s.dsm->deepShadowMap.data()->frame.projection,
              LightFrame::Projection::Omnidirectional);
}

TEST(DeepShadowMapperTest, TheCameraDoesNotRerunItButTheLightDoes) {
    DeepShadowRender s(kSideLight);
    s.dsm->resolution.set(32);
    auto rep = s.run();
    EXPECT_TRUE(rep.find("dsm")->ran);

    Camera c = s.eep->camera.get();
    c.orbit(30.0f);
    s.eep->camera.set(c);
    rep = s.run();
    EXPECT_EQ(rep.ranNames(), (std::vector<std::string>{"eep", "raycaster", "grab"}));
    EXPECT_EQ(rep.find("dsm")->note, "valid");

    s.rc->light.fromString("type=directional;position=-1 0.5 0.2");
    rep = s.run();
    EXPECT_EQ(rep.ranNames(), (std::vector<std::string>{"dsm", "raycaster", "grab"}));
    EXPECT_EQ(s.dsm->light.get(), s.rc->light.get());

    s.dsm->errorBound.set(0.001f);
    rep = s.run();
    EXPECT_EQ(rep.ranNames(), (std::vector<std::string>{"dsm", "raycaster", "grab"}));
}
