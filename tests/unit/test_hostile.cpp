// Hostile input and faults (docs/testing.md, "Hostile input"): one regression test per bug the
// fuzzers of tests/fuzz found, the memory budgets, the watchdog, and faults inside the
// evaluator (shader compile errors, GPU budget refusals) named with their processor.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "core/evaluator.h"
#include "core/fileutil.h"
#include "core/gl/glcontext.h"
#include "core/gl/glbuffer.h"
#include "core/gl/gltexture.h"
#include "core/gl/shadermanager.h"
#include "core/io/readerutil.h"
#include "core/io/volumeio.h"
#include "core/memorybudget.h"
#include "core/networkxml.h"
#include "core/processor.h"
#include "core/properties.h"
#include "core/rendertarget.h"
#include "core/setspec.h"
#include "core/transferfunction.h"
#include "core/watchdog.h"

using namespace lucent;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
    auto d = fs::temp_directory_path() / ("lucent-hostile-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

fs::path writeFile(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// The what() of f's exception of type E, or "" when it throws nothing.
template <class E, class F> std::string errorOf(F&& f) {
    try {
        f();
    } catch (const E& e) {
        return e.what();
    }
    return "";
}

/// Restores the default budgets when a test ends.
struct BudgetGuard {
    ~BudgetGuard() {
        setHostMemoryBudget(0);
        setGpuMemoryBudget(0);
        ::unsetenv("LUCENT_MEMORY_BUDGET");
        ::unsetenv("LUCENT_GPU_MEMORY_BUDGET");
    }
};

class Texts : public Processor {
    LUCENT_PROCESSOR(Texts, "Texts", "Test", "A string property")
public:
    Texts() { addProperty(text); }
    void process(ProcessContext&) override {}
    StringProperty text{"text", "Text", "any text", ""};
};

}  // namespace

// ---- regressions of fuzz findings (tests/fuzz/regressions holds the inputs themselves)

// fuzz_networkxml: "exitWriter\r" was accepted as a name; the saved file read it back as
// "exitWriter\n", which is refused, so a saved network did not load again.
TEST(FuzzRegressionTest, ProcessorNamesRefuseControlCharacters) {
    Network net;
    for (std::string bad : {"a\rb", "a\x01", "tab\tname", "a\x7f", "x\n"}) {
        EXPECT_TRUE(contains(errorOf<Error>([&] { net.addProcessor(std::make_unique<Texts>(), bad); }),
                             "must not contain"))
            << bad;
    }
    Processor& ok = net.addProcessor(std::make_unique<Texts>(), "ok");
    EXPECT_TRUE(contains(errorOf<Error>([&] { net.renameProcessor(ok, "no\rway"); }), "must be non-empty"));
    EXPECT_EQ(ok.name(), "ok");
}

// fuzz_networkxml: a carriage return inside a value was written as is, and XML reads it back
// as a newline: save -> load -> save changed the value.
TEST(FuzzRegressionTest, CarriageReturnsInValuesSurviveSaveAndLoad) {
    ProcessorRegistry reg;
    reg.add<Texts>();
    Network net;
    auto& p = static_cast<Texts&>(net.addProcessor(std::make_unique<Texts>(), "t"));
    p.text.set("one\rtwo\r\nthree\nfour\tfive &<>\"'");
    std::string saved = serializeNetwork(net);
    EXPECT_TRUE(contains(saved, "one&#13;two&#13;")) << saved;
    auto back = parseNetwork(saved, "saved.xml", reg);
    EXPECT_EQ(back->findProperty("t.text").toString(), p.text.get());
    EXPECT_EQ(serializeNetwork(*back), saved);
}

// fuzz_dat: SliceThickness 1e39 is a finite double but infinity as a float (and 1e-50 zero):
// volumes came out with an infinite or zero spacing.
TEST(FuzzRegressionTest, SpacingsMustFitSinglePrecision) {
    auto dir = freshDir("spacing");
    writeFile(dir / "v.raw", std::string(8, '\x01'));
    for (std::string s : {"1 1 1e39", "1e-50 1 1", "1 3.5e38 1"}) {
        auto dat = writeFile(dir / "v.dat", "ObjectFileName: v.raw\nResolution: 2 2 2\nSliceThickness: " + s +
                                                "\nFormat: UCHAR\n");
        std::string e = errorOf<VolumeIOError>([&] { readVolume(dat.string()); });
        EXPECT_TRUE(contains(e, ":3: field 'SliceThickness'") && contains(e, "must be positive and finite"))
            << s << ": " << e;
    }
    auto nrrd = writeFile(dir / "v.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nspacings: 1 1e40 1\n"
                                          "encoding: raw\ndata file: v.raw\n");
    EXPECT_TRUE(contains(errorOf<VolumeIOError>([&] { readVolume(nrrd.string()); }), "field 'spacings'"));
    auto mhd = writeFile(dir / "v.mhd", "NDims = 3\nDimSize = 2 2 2\nElementSpacing = 1 1 1e-60\n"
                                        "ElementType = MET_UCHAR\nElementDataFile = v.raw\n");
    EXPECT_TRUE(contains(errorOf<VolumeIOError>([&] { readVolume(mhd.string()); }), "field 'ElementSpacing'"));
    // In range: still read.
    writeFile(dir / "v.dat", "ObjectFileName: v.raw\nResolution: 2 2 2\nSliceThickness: 1e-30 1 3e38\nFormat: UCHAR\n");
    EXPECT_FLOAT_EQ(readVolume((dir / "v.dat").string())->spacing().z, 3e38f);
}

// ---- files that are no files: FIFOs would block the readers forever

TEST(HostileFileTest, FifosAndHugeFilesAreRefusedBeforeReading) {
    auto dir = freshDir("fifo");
    for (std::string name : {"v.nrrd", "n.xml", "t.tf"}) ASSERT_EQ(::mkfifo((dir / name).c_str(), 0600), 0);
    EXPECT_TRUE(contains(errorOf<VolumeIOError>([&] { readVolume((dir / "v.nrrd").string()); }),
                         "is not a regular file"));
    ProcessorRegistry reg;
    EXPECT_TRUE(contains(errorOf<NetworkLoadError>([&] { loadNetwork(dir / "n.xml", reg); }), "not a regular file"));
    std::vector<NetworkIssue> issues;
    EXPECT_EQ(loadNetwork(dir / "n.xml", reg, &issues), nullptr);
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_TRUE(contains(errorOf<Error>([&] { readTransferFunction((dir / "t.tf").string()); }), "not a regular file"));

    // A sparse network file over the limit is refused without being read.
    {
        std::ofstream big(dir / "big.xml", std::ios::binary);
        big.seekp(std::streamoff(kMaxNetworkFileBytes) + 10);
        big.put('x');
    }
    EXPECT_TRUE(contains(errorOf<NetworkLoadError>([&] { loadNetwork(dir / "big.xml", reg); }),
                         "is larger than the limit of 67108864"));
    fs::remove_all(dir);
}

// ---- memory budgets

TEST(MemoryBudgetTest, ParsesSizesWithBinaryUnits) {
    EXPECT_EQ(parseMemorySize("65536", "x"), 65536u);
    EXPECT_EQ(parseMemorySize("64k", "x"), 65536u);
    EXPECT_EQ(parseMemorySize("512M", "x"), 512ull << 20);
    EXPECT_EQ(parseMemorySize("512MB", "x"), 512ull << 20);
    EXPECT_EQ(parseMemorySize(" 2G ", "x"), 2ull << 30);
    EXPECT_EQ(parseMemorySize("1.5GiB", "x"), 3ull << 29);
    EXPECT_EQ(parseMemorySize("1 t", "x"), 1ull << 40);
    for (std::string bad : {"", "abc", "-1G", "0", "0.1", "1.5.3G", "10X", "1e3", "99999999999T", "G"}) {
        std::string e = errorOf<ValueError>([&] { parseMemorySize(bad, "--memory-budget"); });
        EXPECT_TRUE(contains(e, "--memory-budget: '" + bad + "'")) << bad << ": " << e;
    }
    EXPECT_EQ(formatMemorySize(100), "100 bytes");
    EXPECT_EQ(formatMemorySize(3ull << 29), "1.50 GiB");
    EXPECT_EQ(formatMemorySize(512ull << 20), "512 MiB");
}

TEST(MemoryBudgetTest, DefaultsToHalfThePhysicalMemoryUnlessOverridden) {
    BudgetGuard guard;
    ASSERT_GT(physicalMemoryBytes(), 0u);
    EXPECT_EQ(hostMemoryBudget(), physicalMemoryBytes() / 2);
    EXPECT_EQ(hostMemoryBudgetSource(), "half of physical memory");
    ::setenv("LUCENT_MEMORY_BUDGET", "3G", 1);
    EXPECT_EQ(hostMemoryBudget(), 3ull << 30);
    EXPECT_EQ(hostMemoryBudgetSource(), "LUCENT_MEMORY_BUDGET");
    setHostMemoryBudget(1ull << 20);  // the flag wins over the environment
    EXPECT_EQ(hostMemoryBudget(), 1ull << 20);
    EXPECT_EQ(hostMemoryBudgetSource(), "--memory-budget");
    setHostMemoryBudget(0);
    ::setenv("LUCENT_MEMORY_BUDGET", "lots", 1);
    EXPECT_TRUE(contains(errorOf<ValueError>([] { hostMemoryBudget(); }),
                         "environment variable LUCENT_MEMORY_BUDGET: 'lots' is not a memory size"));
    ::setenv("LUCENT_GPU_MEMORY_BUDGET", "256M", 1);
    EXPECT_EQ(gpuMemoryBudget(), 256ull << 20);
}

TEST(MemoryBudgetTest, VolumesReserveTheirBytesAndAreRefusedBeyondTheBudget) {
    BudgetGuard guard;
    std::int64_t before = hostBytesAllocated();
    {
        Volume v(glm::ivec3(64), VoxelType::UInt16);
        EXPECT_EQ(hostBytesAllocated() - before, 64 * 64 * 64 * 2);
        setHostMemoryBudget(std::uint64_t(before) + (1u << 20));
        std::string e = errorOf<MemoryBudgetError>([] { Volume big(glm::ivec3(128), VoxelType::Float32); });
        EXPECT_TRUE(contains(e, "a 128x128x128 float32 volume needs 8388608 bytes (8.00 MiB), more than the"))
            << e;
        EXPECT_TRUE(contains(e, "(--memory-budget; 512 KiB in use); raise it with --memory-budget")) << e;
        EXPECT_EQ(hostBytesAllocated() - before, 64 * 64 * 64 * 2);  // nothing kept by the refusal
    }
    EXPECT_EQ(hostBytesAllocated(), before);
}

// A header that claims more than the budget is refused before anything is allocated or read,
// naming the file, the field and both sizes.
TEST(MemoryBudgetTest, ReadersRefuseHeadersThatClaimMoreThanTheBudget) {
    BudgetGuard guard;
    auto dir = freshDir("budget");
    auto nhdr = writeFile(dir / "big.nhdr", "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 1000 1000 100\n"
                                            "encoding: raw\ndata file: missing.raw\n");
    setHostMemoryBudget(100ull << 20);
    std::string e = errorOf<VolumeIOError>([&] { readVolume(nhdr.string()); });
    EXPECT_TRUE(contains(e, "big.nhdr:4: field 'sizes': 1000x1000x100 voxels of 2 bytes need 200000000 bytes, "
                            "more than the limit of 104857600 (the memory budget, 100 MiB, from --memory-budget; "
                            "raise it with --memory-budget or LUCENT_MEMORY_BUDGET)"))
        << e;
    setHostMemoryBudget(0);
    // Within the budget the next check speaks: the data file is missing.
    EXPECT_TRUE(contains(errorOf<VolumeIOError>([&] { readVolume(nhdr.string()); }), "missing.raw' not found"));
    fs::remove_all(dir);
}

// Compressed data cannot inflate beyond 1032:1: a tiny file claiming a large volume is refused
// before the volume is allocated (it used to allocate, inflate, then report truncation).
TEST(MemoryBudgetTest, CompressedDataTooShortForItsHeaderIsRefusedBeforeAllocation) {
    auto dir = freshDir("gzip");
    std::vector<std::uint8_t> zeros(1000, 0);
    auto gz = io::gzipCompress(zeros.data(), zeros.size());
    writeFile(dir / "v.raw.gz", std::string(gz.begin(), gz.end()));
    auto nhdr = writeFile(dir / "v.nhdr", "NRRD0004\ntype: float\ndimension: 3\nsizes: 512 512 512\n"
                                          "encoding: gzip\ndata file: v.raw.gz\n");
    std::int64_t before = hostBytesAllocated();
    std::string e = errorOf<VolumeIOError>([&] { readVolume(nhdr.string()); });
    EXPECT_TRUE(contains(e, "v.nhdr: compressed data in '") && contains(e, "bytes cannot inflate to the 536870912 bytes"))
        << e;
    EXPECT_EQ(hostBytesAllocated(), before);
    auto mhd = writeFile(dir / "v.mhd", "NDims = 3\nDimSize = 512 512 512\nElementType = MET_FLOAT\n"
                                        "CompressedData = True\nElementDataFile = v.raw.gz\n");
    EXPECT_TRUE(contains(errorOf<VolumeIOError>([&] { readVolume(mhd.string()); }), "cannot inflate"));
    fs::remove_all(dir);
}

// ---- GL: the GPU budget and faults inside processors, named with the processor

namespace {

class BigTarget : public Processor {
    LUCENT_PROCESSOR(BigTarget, "BigTarget", "Test", "Allocates a render target")
public:
    void process(ProcessContext& ctx) override { target = std::make_unique<RenderTarget>(ctx.imageSize); }
    bool isSink() const override { return true; }
    std::unique_ptr<RenderTarget> target;
};

class BadShader : public Processor {
    LUCENT_PROCESSOR(BadShader, "BadShader", "Test", "Builds a program that does not compile")
public:
    void process(ProcessContext& ctx) override {
        ProgramSpec spec;
        spec.vertex = "fullscreen.vert";
        spec.fragment = "syntax.frag";
        ctx.shaders->program(spec);
    }
    bool isSink() const override { return true; }
};

Evaluator* g_probed = nullptr;
class Probe : public Processor {
    LUCENT_PROCESSOR(Probe, "Probe", "Test", "Records what the evaluator says is running")
public:
    void process(ProcessContext&) override { seen = g_probed->activity(); }
    bool isSink() const override { return true; }
    std::string seen;
};

class FaultGLTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { ctx_ = GLContext::create(GLBackend::OSMesa); }
    static void TearDownTestSuite() { ctx_.reset(); }
    static std::unique_ptr<GLContext> ctx_;
    BudgetGuard guard_;
};
std::unique_ptr<GLContext> FaultGLTest::ctx_;

}  // namespace

TEST_F(FaultGLTest, TexturesAndBuffersBeyondTheGpuBudgetAreRefusedBeforeAllocation) {
    std::int64_t before = gpuBytesAllocated();
    setGpuMemoryBudget(std::uint64_t(before) + (1u << 20));
    std::string e = errorOf<MemoryBudgetError>([] { Texture2D t({512, 512}, GL_RGBA32F); });
    EXPECT_TRUE(contains(e, "a 2D 512x512 GL_RGBA32F texture needs 4194304 bytes (4.00 MiB) of GPU memory, more "
                            "than the 1.00 MiB left of the GPU memory budget"))
        << e;
    EXPECT_TRUE(contains(e, "raise it with --gpu-memory-budget or LUCENT_GPU_MEMORY_BUDGET")) << e;
    EXPECT_TRUE(contains(errorOf<MemoryBudgetError>([] { Texture3D t(glm::ivec3(128), GL_R32F, GL_RED, GL_FLOAT, nullptr); }),
                         "a 3D 128x128x128 GL_R32F texture"));
    EXPECT_TRUE(contains(errorOf<MemoryBudgetError>([] {
                             Buffer b(GL_ARRAY_BUFFER);
                             b.setData(2u << 20, nullptr, GL_STATIC_DRAW);
                         }),
                         "a buffer of 2097152 bytes"));
    EXPECT_EQ(gpuBytesAllocated(), before);
    Texture2D small({64, 64}, GL_RGBA32F);  // 64 KiB fits
    EXPECT_EQ(gpuBytesAllocated() - before, 64 * 64 * 16);
}

TEST_F(FaultGLTest, GpuBudgetRefusalNamesTheProcessorAndTheRestRuns) {
    Network net;
    auto& big = static_cast<BigTarget&>(net.addProcessor(std::make_unique<BigTarget>(), "big"));
    net.addProcessor(std::make_unique<Probe>(), "after");
    net.setImageSize({1024, 1024});  // 16 MiB of colour plus 4 MiB of depth
    setGpuMemoryBudget(std::uint64_t(gpuBytesAllocated()) + (8u << 20));
    Evaluator ev(net, ctx_.get(), nullptr);
    g_probed = &ev;
    auto rep = ev.evaluate();
    ASSERT_EQ(rep.errors.size(), 1u);
    EXPECT_TRUE(contains(rep.errors[0], "'big' (BigTarget) failed in process: a 2D 1024x1024 GL_RGBA32F texture "
                                        "needs 16777216 bytes"))
        << rep.errors[0];
    EXPECT_TRUE(rep.find("after")->ran);
    // Within budget it recovers.
    setGpuMemoryBudget(0);
    rep = ev.evaluate();
    EXPECT_TRUE(rep.ok()) << rep.errors[0];
    EXPECT_NE(big.target, nullptr);
    EXPECT_EQ(rep.find("big")->gpuBytes, 1024 * 1024 * (16 + 4));
}

TEST_F(FaultGLTest, AShaderThatFailsToCompileNamesTheProcessorAndTheFile) {
    Network net;
    net.addProcessor(std::make_unique<BadShader>(), "bad");
    net.addProcessor(std::make_unique<Probe>(), "other");
    ShaderManager shaders({fs::path(LUCENT_SOURCE_DIR) / "tests/data/shaders"});
    Evaluator ev(net, ctx_.get(), &shaders);
    g_probed = &ev;
    auto rep = ev.evaluate();
    ASSERT_EQ(rep.errors.size(), 1u);
    EXPECT_TRUE(contains(rep.errors[0], "'bad' (BadShader) failed in process:")) << rep.errors[0];
    EXPECT_TRUE(contains(rep.errors[0], "fragment 'syntax.frag'")) << rep.errors[0];
    EXPECT_TRUE(contains(rep.errors[0], "lib/broken.glsl:4: error:")) << rep.errors[0];
    EXPECT_TRUE(rep.find("other")->ran);
    EXPECT_FALSE(rep.find("bad")->ran);
}

TEST_F(FaultGLTest, TheEvaluatorSaysWhichProcessorIsRunning) {
    Network net;
    auto& probe = static_cast<Probe&>(net.addProcessor(std::make_unique<Probe>(), "probe"));
    Evaluator ev(net, ctx_.get(), nullptr);
    g_probed = &ev;
    EXPECT_EQ(ev.activity(), "");
    ev.evaluate();
    EXPECT_EQ(probe.seen, "'probe' (Probe) was in process");
    EXPECT_EQ(ev.activity(), "");
}

// ---- the watchdog of lucent run --timeout

TEST(WatchdogTest, DisarmedInTimeItDoesNothing) {
    {
        Watchdog w(0.05, [] { return std::string("x"); }, "test");
        EXPECT_EQ(w.message(), "test: error: timed out after 0.05 s (--timeout) while x\n");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    SUCCEED();  // still alive
}

TEST(WatchdogDeathTest, ReportsTheActivityRemovesTemporariesAndExits) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    auto dir = freshDir("watchdog");
    const fs::path out = dir / "image.png";
    EXPECT_EXIT(
        {
            auto tmp = temporarySibling(out, ".png");
            writeFile(tmp, "partial");
            Watchdog w(0.2, [] { return std::string("'rc' (ReferenceRaycaster) was in process"); }, "lucent run");
            std::this_thread::sleep_for(std::chrono::seconds(30));
        },
        ::testing::ExitedWithCode(1),
        "lucent run: error: timed out after 0.2 s \\(--timeout\\) while 'rc' \\(ReferenceRaycaster\\) was in process");
    // The interrupted write left nothing behind.
    EXPECT_TRUE(fs::is_empty(dir));
    fs::remove_all(dir);
}

// ---- --set, as the CLI applies it

TEST(SetSpecTest, SyntaxPropertyAndValueErrorsAreDistinct) {
    ProcessorRegistry reg;
    reg.add<Texts>();
    Network net;
    net.addProcessor(std::make_unique<Texts>(), "t");
    EXPECT_EQ(errorOf<SettingSyntaxError>([&] { applySetting(net, "t.text"); }),
              "'t.text': expected processor.property=value");
    EXPECT_EQ(errorOf<Error>([&] { applySetting(net, "u.text=1"); }), "property 'u.text': no processor named 'u'");
    EXPECT_EQ(applySetting(net, "t.text=a=b").toString(), "a=b");
}

// Found while reviewing what fuzz_setvalue accepted: "#-1ffff" and "# 1ffff" passed strtol.
TEST(FuzzRegressionTest, HexColorsNeedTwoHexDigitsPerChannel) {
    ColorProperty c("c", "C", "a color", glm::vec4(1.0f));
    for (std::string bad : {"#-1ffff", "# 1ffff", "#+1ffff", "#gg0000", "#12345", "#1234567"})
        EXPECT_TRUE(contains(errorOf<ValueError>([&] { c.fromString(bad); }), "is not #rrggbb[aa]")) << bad;
    c.fromString("#ff8000");
    EXPECT_EQ(c.get(), glm::vec4(1.0f, 128.0f / 255.0f, 0.0f, 1.0f));
}

// A .tfi whose channel reads as NaN was refused without naming the file.
TEST(FuzzRegressionTest, TfiRefusalsNameTheFile) {
    auto dir = freshDir("tfi");
    auto tfi = writeFile(dir / "bad.tfi", "<TransFuncIntensity><Keys><key><intensity value=\"0.5\"/>"
                                          "<colorL r=\"nan\" g=\"0\" b=\"0\" a=\"0\"/></key></Keys>"
                                          "</TransFuncIntensity>");
    std::string e = errorOf<Error>([&] { readTransferFunction(tfi.string()); });
    EXPECT_TRUE(contains(e, "bad.tfi: transfer function key at 0.5 has a color/opacity outside [0,1]")) << e;
    fs::remove_all(dir);
}
