// Image files, transfer function files and native-precision volume textures.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "core/evaluator.h"
#include "core/gl/glcontext.h"
#include "core/gl/gltexture.h"
#include "core/image/imageio.h"
#include "core/network.h"
#include "core/transferfunction.h"
#include "core/volume.h"
#include "tests/e2e/cli.h"

using namespace lucent;

namespace {
Image ramp(int w, int h) {
    Image img(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            img.at(x, y, 0) = float(x) / float(w - 1);
            img.at(x, y, 1) = float(y) / float(h - 1);
            img.at(x, y, 2) = 0.25f;
            img.at(x, y, 3) = x < w / 2 ? 0.5f : 1.0f;
        }
    return img;
}
void write(const std::filesystem::path& p, const std::string& s) { std::ofstream(p) << s; }
}  // namespace

TEST(ImageIOTest, PngRoundTripsAt8And16BitsWithStraightAlpha) {
    auto dir = test::freshDir("png");
    Image img = ramp(300, 7);
    writeImage(dir / "a8.png", img, ImageBitDepth::UInt8);
    writeImage(dir / "a16.png", img, ImageBitDepth::UInt16);
    Image r8 = readImage(dir / "a8.png");
    Image r16 = readImage(dir / "a16.png");
    ASSERT_EQ(r8.width, 300);
    ASSERT_EQ(r8.channels, 4);
    float max8 = 0, max16 = 0;
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
        max8 = std::max(max8, std::abs(r8.pixels[i] - img.pixels[i]));
        max16 = std::max(max16, std::abs(r16.pixels[i] - img.pixels[i]));
    }
    // Quantization only: color is not multiplied or divided by alpha on the way.
    EXPECT_LE(max8, 0.5f / 255.0f + 1e-6f);
    EXPECT_LE(max16, 0.5f / 65535.0f + 1e-7f);
    EXPECT_GT(max8, max16);
    std::filesystem::remove_all(dir);
}

TEST(ImageIOTest, ExrKeepsFloatsExactly) {
    auto dir = test::freshDir("exr");
    Image img = ramp(17, 5);
    img.at(3, 3, 0) = 12.345678f;  // beyond [0,1]: kept
    writeImage(dir / "a.exr", img);
    Image r = readImage(dir / "a.exr");
    ASSERT_EQ(r.pixels.size(), img.pixels.size());
    for (std::size_t i = 0; i < img.pixels.size(); ++i) ASSERT_EQ(r.pixels[i], img.pixels[i]) << i;
    std::filesystem::remove_all(dir);
}

TEST(ImageIOTest, FailedWritesLeaveNoFiles) {
    auto dir = test::freshDir("fail");
    Image img = ramp(4, 4);
    EXPECT_THROW(writeImage(dir / "missing" / "a.png", img), Error);
    EXPECT_THROW(writeImage(dir / "a.unknownext", img), Error);
    EXPECT_THROW(readImage(dir / "nothing.png"), Error);
    EXPECT_TRUE(std::filesystem::is_empty(dir));
    std::filesystem::remove_all(dir);
}

TEST(TransferFunctionFileTest, ReadsTfAndTfiAndNamesLines) {
    auto dir = test::freshDir("tf");
    write(dir / "a.tf", "# comment\n0 0 0 0 0\n0.5 1 0 0 0.5 ; 1 1 1 1 1\n");
    TransferFunction tf = readTransferFunction((dir / "a.tf").string());
    ASSERT_EQ(tf.keys().size(), 3u);
    EXPECT_EQ(tf.keys()[1].rgba, glm::vec4(1, 0, 0, 0.5f));

    write(dir / "bad.tf", "0 0 0 0 0\n0.5 1 0 0\n");
    try {
        readTransferFunction((dir / "bad.tf").string());
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("bad.tf:2:"), std::string::npos) << e.what();
    }

    TransferFunction tfi =
        readTransferFunction(std::string(LUCENT_SOURCE_DIR) + "/networks/data/head.tfi");
    ASSERT_EQ(tfi.keys().size(), 5u);  // the split key gives two
    EXPECT_FLOAT_EQ(tfi.keys()[1].rgba.a, 30.0f / 255.0f);
    EXPECT_EQ(tfi.keys()[2].x, tfi.keys()[3].x);

    write(dir / "bad.tfi", "<VoreenData><Other/></VoreenData>");
    EXPECT_THROW(readTransferFunction((dir / "bad.tfi").string()), Error);
    EXPECT_THROW(readTransferFunction((dir / "none.tf").string()), Error);
    std::filesystem::remove_all(dir);
}

TEST(VolumeTextureTest, UploadsInNativePrecision) {
    auto gl = GLContext::create(GLBackend::OSMesa);
    Volume v16(glm::ivec3(3, 2, 2), VoxelType::UInt16);
    for (int i = 0; i < 12; ++i) v16.as<std::uint16_t>()[i] = std::uint16_t(i * 5000 + 1);
    auto t = v16.texture().readFloats(1);
    ASSERT_EQ(t.size(), 12u);
    for (int i = 0; i < 12; ++i) EXPECT_FLOAT_EQ(t[i], float(i * 5000 + 1) / 65535.0f) << i;
    EXPECT_EQ(v16.texture().internalFormat(), GLenum(GL_R16));

    Volume vf(glm::ivec3(2, 1, 1), VoxelType::Float32);
    vf.as<float>()[0] = std::nanf("");
    vf.as<float>()[1] = 3.5f;
    auto tf = vf.texture().readFloats(1);
    EXPECT_EQ(tf[0], 0.0f) << "NaN voxels upload as 0";
    EXPECT_EQ(tf[1], 3.5f);
}

// Volumes outlive contexts (the editor and tests recreate them): a cached texture from a
// destroyed context must be re-uploaded, never used or deleted by name in the new one.
TEST(VolumeTextureTest, SurvivesContextRecreation) {
    Volume v(glm::ivec3(4, 1, 1), VoxelType::UInt8);
    for (int i = 0; i < 4; ++i) v.as<std::uint8_t>()[i] = std::uint8_t(60 * i);
    TransferFunction tf;
    {
        auto first = GLContext::create(GLBackend::OSMesa);
        v.texture();
        tf.texture(16);
    }
    auto second = GLContext::create(GLBackend::OSMesa);
    Texture2D unrelated(glm::ivec2(2, 2), GL_RGBA8);  // may reuse the old names
    auto t = v.texture().readFloats(1);
    ASSERT_EQ(t.size(), 4u);
    EXPECT_FLOAT_EQ(t[3], 180.0f / 255.0f);
    EXPECT_EQ(tf.texture(16).readFloats(4).size(), 64u);
    EXPECT_EQ(second->checkErrors(), "");
    EXPECT_NE(glIsTexture(unrelated.id()), GL_FALSE);
}

namespace {
/// Provokes a GL error inside process().
class BadGL : public Processor {
    LUCENT_PROCESSOR(BadGL, "BadGL", "Test", "binds a texture name that does not exist")
public:
    bool isSink() const override { return true; }
    void process(ProcessContext&) override { glBindTexture(GL_TEXTURE_2D, 987654); }
};
}  // namespace

TEST(EvaluatorGLTest, GLErrorsAreReportedWithTheProcessor) {
    auto gl = GLContext::create(GLBackend::OSMesa);
    Network net;
    net.addProcessor(std::make_unique<BadGL>(), "culprit");
    Evaluator ev(net, gl.get(), nullptr);
    auto rep = ev.evaluate();
    ASSERT_FALSE(rep.errors.empty());
    EXPECT_NE(rep.errors[0].find("'culprit' (BadGL)"), std::string::npos) << rep.errors[0];
    EXPECT_NE(rep.errors[0].find("GL_INVALID_OPERATION"), std::string::npos) << rep.errors[0];
}
