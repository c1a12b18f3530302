// Golden tests: the shipped Phong networks at their finest GPU settings against the converged
// double-precision CPU reference (not against stored GPU images). Acceptance of the
// illumination issue: RMSE <= 1/255 at 256x256.
#include <gtest/gtest.h>

#include "core/image/metrics.h"
#include "core/networkxml.h"
#include "processors/builtin.h"
#include "processors/referenceraycaster.h"
#include "tests/common/scopedenv.h"
#include "tests/e2e/testscene.h"

using namespace lucent;
using namespace lucent::test;

namespace {

struct Golden {
    ImageMetrics metrics;
    double referenceMs = 0.0;
};

/// Loads `network`, renders its Raycaster at the finest settings and a ReferenceRaycaster
/// with the same property values, both at 256x256, and compares them.
Golden renderGolden(const std::string& network) {
    ScopedEnv noCache("LUCENT_NO_REFERENCE_CACHE", "1");
    ProcessorRegistry registry;
    registerBuiltinProcessors(registry);
    auto gl = GLContext::create(GLBackend::OSMesa);
    ShaderManager shaders;
    Golden g;
    {
        auto net = loadNetwork(std::string(LUCENT_SOURCE_DIR) + "/networks/" + network, registry);
        net->setImageSize({256, 256});
        auto& rc = dynamic_cast<Raycaster&>(*net->processor("raycaster"));
        rc.samplingRate.set(8.0f);
        rc.ertThreshold.set(1.0f);
        rc.gradient.set("central");
        auto& ref = add<ReferenceRaycaster>(*net, "reference");
        for (Property* p : rc.properties())
            if (Property* q = ref.property(p->id())) q->setFrom(*p);
        ref.referenceRate.set(32.0f);
        // The same model on the same data: the reference differentiates the trilinear field
        // (central differences in double). The analytic Marschner-Lobb gradient differs from
        // any estimator on a 64^3 grid by far more than 1/255; the gradient sweep measures that.
        ref.referenceGradient.set("central");
        net->connect(*rc.volume.connectedOutport(), ref.volume);
        net->connect(*rc.tf.connectedOutport(), ref.tf);
        auto& gpuGrab = add<ImageGrab>(*net, "gpuGrab");
        auto& cpuGrab = add<ImageGrab>(*net, "cpuGrab");
        net->connect(rc.image, gpuGrab.in);
        net->connect(ref.image, cpuGrab.in);
        Evaluator ev(*net, gl.get(), &shaders);
        auto rep = ev.evaluate({&gpuGrab, &cpuGrab});
        EXPECT_TRUE(rep.ok()) << (rep.errors.empty() ? "" : rep.errors.front());
        g.referenceMs = rep.find("reference")->cpuMs;
        g.metrics = compareImages(gpuGrab.image, cpuGrab.image);
    }
    shaders.clear();
    std::printf("%s: rmse %.6f (1/255 = %.6f), max %.4f, reference %.1f s\n", network.c_str(),
                g.metrics.rmse, 1.0 / 255.0, g.metrics.maxAbs, g.referenceMs / 1000.0);
    return g;
}

}  // namespace

TEST(GoldenTest, PhongMarschnerLobbMatchesTheReference) {
    Golden g = renderGolden("marschner-lobb-phong.xml");
    EXPECT_LE(g.metrics.rmse, 1.0 / 255.0);
    EXPECT_EQ(g.metrics.nanPixels, 0u);
}

TEST(GoldenTest, PhongMriMatchesTheReference) {
    if (!std::filesystem::exists("/usr/share/mricron/templates/ch2.nii.gz"))
        GTEST_SKIP() << "mricron-data not installed";
    Golden g = renderGolden("mri-phong.xml");
    EXPECT_LE(g.metrics.rmse, 1.0 / 255.0);
    EXPECT_EQ(g.metrics.nanPixels, 0u);
}
