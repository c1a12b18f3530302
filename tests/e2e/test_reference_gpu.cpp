// The ReferenceRaycaster in an in-process network beside the GPU Raycaster: same ports and
// property ids, and the GPU image close to the converged reference.
#include <gtest/gtest.h>

#include "tests/common/referencecacheenv.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "core/evaluator.h"
#include "core/gl/glcontext.h"
#include "core/gl/shadermanager.h"
#include "core/image/image.h"
#include "core/image/metrics.h"
#include "core/io/volumeio.h"
#include "core/network.h"
#include "core/registry.h"
#include "core/shadinguniforms.h"
#include "core/scene.h"
#include "processors/builtin.h"
#include "processors/entryexitpoints.h"
#include "processors/raycaster.h"
#include "processors/referenceraycaster.h"
#include "processors/transferfunctionsource.h"
#include "processors/volumesource.h"
#include "tests/e2e/testscene.h"

using namespace lucent;
using namespace lucent::test;

namespace {

namespace fs = std::filesystem;

[[maybe_unused]] auto* const kEnvironment =
    ::testing::AddGlobalTestEnvironment(new test::ReferenceCacheEnvironment("e2e"));

void expectFinite(const Image& img) {
    for (float v : img.pixels) ASSERT_TRUE(std::isfinite(v));
}

}  // namespace

// Every Raycaster property exists on the ReferenceRaycaster with the same type, so values
// copy across by id; and the type is registered as a built-in.
TEST(ReferenceGpu, SharesThePortsAndPropertyIdsOfTheRaycaster) {
    Raycaster rc;
    ReferenceRaycaster ref;
    for (Property* p : rc.properties()) {
        Property* q = ref.property(p->id());
        ASSERT_NE(q, nullptr) << p->id();
        EXPECT_STREQ(q->typeName(), p->typeName()) << p->id();
        EXPECT_EQ(q->toString(), p->toString()) << p->id() << " default";
    }
    for (InportBase* p : rc.inports()) {
        Port* q = ref.port(p->name());
        ASSERT_NE(q, nullptr) << p->name();
        EXPECT_STREQ(q->dataTypeName(), p->dataTypeName()) << p->name();
    }
    for (OutportBase* p : rc.outports()) {
        Port* q = ref.port(p->name());
        ASSERT_NE(q, nullptr) << p->name();
        EXPECT_STREQ(q->dataTypeName(), p->dataTypeName()) << p->name();
    }
    for (const char* id : {"referenceRate", "threads", "cache"}) EXPECT_NE(ref.property(id), nullptr);
    ProcessorRegistry registry;
    registerBuiltinProcessors(registry);
    auto made = registry.create("ReferenceRaycaster");
    ASSERT_NE(made, nullptr);
    EXPECT_EQ(made->info().category, "Rendering");
}

// Constant medium, shading none. Both integrate the same Beer-Lambert product; the GPU adds
// only float32 rounding (the TF is constant, so its 1024-texel table is exact). Measured
// RMSE 5e-7 (llvmpipe); bound 1e-5, still 400x below one 8-bit level.
TEST(ReferenceGpu, ConstantMediumMatchesTheGpu) {
    SideBySide s(constantVolume(16, 128));
    s.net->setImageSize({40, 40});
    s.tf->keys.fromString("0 1 0.8 0.6 0.1; 1 1 0.8 0.6 0.1");
    s.eep->camera.fromString("eye=2.5 1.5 4;center=0 0 0;up=0 1 0;fovy=40");
    s.configureGpu();
    s.run();
    expectFinite(s.cpu->image);
    ImageMetrics m = compareImages(s.gpu->image, s.cpu->image);
    EXPECT_EQ(m.nanPixels, 0u);
    std::printf("  rmse %.3g, max %.3g\n", m.rmse, m.maxAbs);
    EXPECT_LT(m.rmse, 1e-5) << "max " << m.maxAbs;
    // The centre ray crosses the cube, so the medium is visible.
    EXPECT_GT(s.cpu->image.at(20, 20, 0), 0.5f);
}

// Procedural sphere (uint8, 32^3), shading none, a TF with a sharp shell. The GPU differs
// from the reference by the midpoint rule at rate 8 instead of 32 (error ~ dt^2 f''/24 per
// unit length), the GPU's fixed-point trilinear weights (8 bits on llvmpipe), float32
// positions and the TF table (1024 texels; a key between texel centres is smoothed over one
// texel). Measured RMSE 3e-4 (max 4e-3); bound 1e-3, a quarter of one 8-bit level (the
// issue's golden bound is 1/255).
TEST(ReferenceGpu, ProceduralSphereMatchesTheGpu) {
    SideBySide s(generatedVolume("sphere", 32));
    s.net->setImageSize({48, 48});
    s.tf->keys.fromString("0 0 0 0 0; 0.3 0 0 0 0; 0.5 1 0.6 0.2 0.3; 0.7 0.2 0.4 1 0.6; 1 1 1 1 0.9");
    s.eep->camera.fromString("eye=1.5 2 3.5;center=0 0 0;up=0 1 0;fovy=35");
    s.configureGpu();
    s.run();
    expectFinite(s.cpu->image);
    ImageMetrics m = compareImages(s.gpu->image, s.cpu->image);
    EXPECT_EQ(m.nanPixels, 0u);
    std::printf("  rmse %.3g, max %.3g\n", m.rmse, m.maxAbs);
    EXPECT_LT(m.rmse, 1e-3) << "max " << m.maxAbs;
    EXPECT_FALSE(s.ref->lastCacheHit());

    // Only the thread count changes: the reference re-runs and reads its image from the cache.
    s.ref->threads.set(1);
    Image before = s.cpu->image;
    s.run();
    EXPECT_TRUE(s.ref->lastCacheHit());
    EXPECT_EQ(s.cpu->image.pixels, before.pixels);
}


/// A Phong-shaded side-by-side render of a volume with the GPU's central filter.
ImageMetrics phongDifference(std::shared_ptr<Volume> volume, const std::string& name,
                             const std::string& referenceGradient) {
    auto feed = std::make_unique<VolumeFeed>();
    feed->volume = std::move(volume);
    SideBySide s(std::move(feed));
    s.net->setImageSize({48, 48});
    s.tf->keys.fromString("0 0 0 0 0; 0.3 0 0 0 0; 0.5 1 0.6 0.2 0.3; 0.7 0.2 0.4 1 0.6; 1 1 1 1 0.9");
    s.eep->camera.fromString("eye=1.5 2 3.5;center=0 0 0;up=0 1 0;fovy=35");
    s.rc->property("shading")->fromString("phong");
    s.rc->property("gradient")->fromString("central");
    s.configureGpu();
    s.ref->referenceGradient.set(referenceGradient);
    s.run();
    expectFinite(s.cpu->image);
    ImageMetrics m = compareImages(s.gpu->image, s.cpu->image);
    std::printf("  %s phong, reference gradient %s: rmse %.3g, max %.3g\n", name.c_str(),
                referenceGradient.c_str(), m.rmse, m.maxAbs);
    return m;
}

/// The same for a procedural 32^3 volume.
ImageMetrics phongDifference(const std::string& shape, VoxelType type, const std::string& referenceGradient) {
    return phongDifference(generateVolume(shape, glm::ivec3(32), type), shape, referenceGradient);
}

// Phong on the sphere (uint8 32^3) against the analytic gradient: the GPU's central
// differences of the sampled data are within about 1 degree of it over the shell. Measured
// RMSE 5e-4; bound 2e-3.
TEST(ReferenceGpu, PhongSphereMatchesTheGpu) {
    ImageMetrics m = phongDifference("sphere", VoxelType::UInt8, "analytic");
    EXPECT_EQ(m.nanPixels, 0u);
    EXPECT_LT(m.rmse, 2e-3);
}

// Where the volume's axes are the world's and its voxels are cubes, gradientToWorld is c
// diag(signs) and the shader takes the gradient's world direction from the signs alone
// (GRADIENT_WORLD_SIGNS); every other placement keeps the matrix. The define's rule, and the
// sphere shaded under each placement against the reference, which always applies the matrix.
// Measured RMSE 2e-4 to 1e-3 (bound 2e-3); with the signs ignored the half turn gives 0.082
// and the mirror 0.086: the normals turn away from the light.
TEST(ReferenceGpu, PhongFollowsTheVolumesPlacement) {
    struct Placement {
        const char* name;
        glm::mat4 world;
        glm::vec3 spacing;
        const char* signs;  // the define, or nullptr
    };
    const glm::mat4 quarterTurnZ(glm::vec4(0, 1, 0, 0), glm::vec4(-1, 0, 0, 0), glm::vec4(0, 0, 1, 0),
                                 glm::vec4(0, 0, 0, 1));
    const Placement placements[] = {
        {"identity", glm::mat4(1.0f), glm::vec3(1.0f), "vec3(1.0, 1.0, 1.0)"},
        {"scaled by 3, 0.5 mm voxels", glm::mat4(glm::vec4(3, 0, 0, 0), glm::vec4(0, 3, 0, 0),
                                                  glm::vec4(0, 0, 3, 0), glm::vec4(0, 0, 0, 1)),
         glm::vec3(0.5f), "vec3(1.0, 1.0, 1.0)"},
        {"half turn about y", glm::mat4(glm::vec4(-1, 0, 0, 0), glm::vec4(0, 1, 0, 0),
                                        glm::vec4(0, 0, -1, 0), glm::vec4(0, 0, 0, 1)),
         glm::vec3(1.0f), "vec3(-1.0, 1.0, -1.0)"},
        {"mirrored in x", glm::mat4(glm::vec4(-1, 0, 0, 0), glm::vec4(0, 1, 0, 0),
                                    glm::vec4(0, 0, 1, 0), glm::vec4(0, 0, 0, 1)),
         glm::vec3(1.0f), "vec3(-1.0, 1.0, 1.0)"},
        {"quarter turn about z", quarterTurnZ, glm::vec3(1.0f), nullptr},
        {"voxels twice as deep", glm::mat4(1.0f), glm::vec3(1.0f, 1.0f, 2.0f), nullptr},
    };
    for (const Placement& pl : placements) {
        auto volume = generateVolume("sphere", glm::ivec3(32), VoxelType::UInt8);
        volume->setSpacing(pl.spacing);
        volume->setWorldTransform(pl.world);
        std::map<std::string, std::string> defines;
        addGradientWorldDefine(defines, volumeTextureToWorld(*volume), volume->dims());
        if (pl.signs) {
            EXPECT_EQ(defines["GRADIENT_WORLD_SIGNS"], pl.signs) << pl.name;
        } else {
            EXPECT_EQ(defines.count("GRADIENT_WORLD_SIGNS"), 0u) << pl.name;
        }
        ImageMetrics m = phongDifference(std::move(volume), pl.name, "central");
        EXPECT_EQ(m.nanPixels, 0u) << pl.name;
        EXPECT_LT(m.rmse, 2e-3) << pl.name;
    }
}

// Phong on Marschner-Lobb (uint16 32^3). Against the converged central filter the GPU is
// close (measured 2e-4; bound 1e-3); against the analytic gradient it is not (8e-2 measured):
// at 32^3 the field is under-sampled near the box's corners, and CLAMP_TO_EDGE bends every
// filtered gradient at the faces, which an opaque TF shows first.
TEST(ReferenceGpu, PhongMarschnerLobbMatchesTheConvergedCentralFilter) {
    ImageMetrics m = phongDifference("marschner-lobb", VoxelType::UInt16, "central");
    EXPECT_EQ(m.nanPixels, 0u);
    EXPECT_LT(m.rmse, 1e-3);
}
