// Faults and hostile input end to end (docs/testing.md, "Hostile input"): the memory budgets
// and the watchdog of `lucent run`, a volume that disappears between validation and the run,
// failed writes (disk full, read-only folder) without partial files, and a plugin that fails
// to load while the rest works.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "core/evaluator.h"
#include "core/gl/glcontext.h"
#include "core/gl/shadermanager.h"
#include "core/networkxml.h"
#include "core/registry.h"
#include "processors/builtin.h"
#include "tests/e2e/cli.h"

using namespace lucent;
using namespace lucent::test;
namespace fs = std::filesystem;

namespace {

fs::path writeText(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

/// Every file name in dir (hidden temporaries included), sorted.
std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> names;
    for (auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// Two independent branches: `source` reads v.nrrd and feeds a.png; `sphere` feeds b.png.
std::string twoBranches(int size) {
    std::string s = std::to_string(size);
    auto branch = [&](const std::string& src, const std::string& gen, const std::string& out) {
        std::string xml = "<Processor type=\"VolumeSource\" name=\"" + src + "\">" + gen + "</Processor>\n";
        xml += "<Processor type=\"EntryExitPoints\" name=\"eep" + out + "\"/>\n";
        xml += "<Processor type=\"Raycaster\" name=\"rc" + out + "\"/>\n";
        xml += "<Processor type=\"ImageWriter\" name=\"writer" + out + "\"><Property id=\"file\" value=\"" + out +
               ".png\"/></Processor>\n";
        for (auto [from, to] : std::vector<std::pair<std::string, std::string>>{
                 {src + ".volume", "eep" + out + ".volume"}, {src + ".volume", "rc" + out + ".volume"},
                 {"tf.tf", "rc" + out + ".tf"}, {"eep" + out + ".entry", "rc" + out + ".entry"},
                 {"eep" + out + ".exit", "rc" + out + ".exit"}, {"rc" + out + ".image", "writer" + out + ".image"}})
            xml += "<Connection from=\"" + from + "\" to=\"" + to + "\"/>\n";
        return xml;
    };
    return "<?xml version=\"1.0\"?>\n<LucentNetwork version=\"1\">\n<Settings imageSize=\"" + s + " " + s +
           "\"/>\n<Processor type=\"TransferFunction\" name=\"tf\"/>\n" +
           branch("source", "<Property id=\"file\" value=\"v.nrrd\"/>", "a") +
           branch("sphere", "<Property id=\"generator\" value=\"sphere\"/><Property id=\"size\" value=\"16\"/>", "b") +
           "</LucentNetwork>\n";
}

void writeNrrd(const fs::path& p) {
    std::string data(8 * 8 * 8, '\x80');
    writeText(p, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 8\nencoding: raw\n\n" + data);
}

}  // namespace

// Validation does not open data files, so a file can vanish between `lucent validate` (or the
// validation inside `lucent run`) and the evaluation: the processor that reads it fails with
// the file named, the other branch still writes its image, and the next evaluation recovers.
TEST(FaultTest, AVolumeThatDisappearsBeforeTheRunFailsOnlyItsBranch) {
    auto dir = freshDir("vanish");
    writeNrrd(dir / "v.nrrd");
    auto netFile = writeText(dir / "two.xml", twoBranches(32));
    ProcessorRegistry reg;
    registerBuiltinProcessors(reg);
    auto net = loadNetwork(netFile, reg);
    net->setOutputDirectory(dir);
    ASSERT_TRUE(net->validate().empty());

    fs::remove(dir / "v.nrrd");
    auto gl = GLContext::create(GLBackend::OSMesa);
    ShaderManager shaders;
    Evaluator ev(*net, gl.get(), &shaders);
    auto rep = ev.evaluate();
    ASSERT_EQ(rep.errors.size(), 1u);
    EXPECT_TRUE(contains(rep.errors[0], "'source' (VolumeSource) failed in process: ")) << rep.errors[0];
    EXPECT_TRUE(contains(rep.errors[0], (dir / "v.nrrd").string() + ": file not found")) << rep.errors[0];
    EXPECT_EQ(rep.find("writera")->note, "upstream failed: source");
    EXPECT_TRUE(fs::exists(dir / "b.png"));
    EXPECT_FALSE(fs::exists(dir / "a.png"));

    writeNrrd(dir / "v.nrrd");  // back again: the failed branch runs, the other stays valid
    rep = ev.evaluate();
    EXPECT_TRUE(rep.ok()) << rep.errors[0];
    EXPECT_TRUE(fs::exists(dir / "a.png"));
    EXPECT_EQ(rep.find("writerb")->note, "valid");
    fs::remove_all(dir);
}

// A write that fails (here: the file-size limit, as a full disk would) names the writer and the
// file and leaves neither the file nor its temporary behind.
TEST(FaultTest, AFailedWriteLeavesNoPartialFile) {
    auto dir = freshDir("full");
    // SIGXFSZ ignored (inherited through exec) turns the limit into EFBIG for write().
    // marschner-lobb.xml at 128x128 is a PNG of about 20 KB; the limit is 8 KiB.
    std::string cmd = "bash -c \"trap '' XFSZ; ulimit -f 8; exec " + std::string(LUCENT_CLI) + " run " +
                      network("marschner-lobb.xml") + " --output " + quoted(dir) + " --size 128x128 2>&1\"";
    CliResult r;
    FILE* p = ::popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
    int status = ::pclose(p);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "'writer' (ImageWriter) failed in process: " + (dir / "marschner-lobb.png").string() +
                                    ": write failed"))
        << r.out;
    EXPECT_TRUE(listing(dir).empty()) << "left behind: " << listing(dir).front();
    fs::remove_all(dir);
}

// A read-only output folder. Root ignores permission bits, so the run drops to 'nobody'.
TEST(FaultTest, AReadOnlyOutputFolderIsAClearErrorWithoutPartialFiles) {
    auto dir = freshDir("readonly");
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                             fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    std::string prefix;
    if (::geteuid() == 0) {
        if (std::system("setpriv --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "root without setpriv";
        prefix = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
        // nobody must be able to reach the tool, the network and the folder.
        std::string probe = prefix + "test -x " + std::string(LUCENT_CLI) + " -a -r " + network("procedural-cube.xml") +
                            " -a -x " + dir.string();
        if (std::system(probe.c_str()) != 0) GTEST_SKIP() << "nobody cannot reach the build tree";
    }
    std::string cmd = prefix + std::string(LUCENT_CLI) + " run " + network("procedural-cube.xml") + " --output " +
                      quoted(dir) + " --size 16x16 2>&1";
    std::string out;
    FILE* p = ::popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    int status = ::pclose(p);
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 1) << out;
    EXPECT_TRUE(contains(out, "'writer' (ImageWriter) failed in process: " + (dir / "procedural-cube.png").string()))
        << out;
    EXPECT_TRUE(contains(out, "cannot write: Permission denied")) << out;
    EXPECT_TRUE(listing(dir).empty());
    fs::permissions(dir, fs::perms::owner_all);
    fs::remove_all(dir);
}

// --timeout: the watchdog names the processor that was running and ends the run.
TEST(FaultTest, TimeoutNamesTheRunningProcessor) {
    auto dir = freshDir("timeout");
    auto net = writeText(dir / "slow.xml", R"(<?xml version="1.0"?>
<LucentNetwork version="1">
    <Settings imageSize="256 256"/>
    <Processor type="VolumeSource" name="source">
        <Property id="generator" value="marschner-lobb"/>
        <Property id="size" value="64"/>
    </Processor>
    <Processor type="TransferFunction" name="tf"/>
    <Processor type="ReferenceRaycaster" name="reference">
        <Property id="referenceRate" value="1024"/>
        <Property id="cache" value="false"/>
    </Processor>
    <Processor type="ImageWriter" name="writer">
        <Property id="file" value="slow.png"/>
    </Processor>
    <Connection from="source.volume" to="reference.volume"/>
    <Connection from="tf.tf" to="reference.tf"/>
    <Connection from="reference.image" to="writer.image"/>
</LucentNetwork>
)");
    auto start = std::chrono::steady_clock::now();
    auto r = runLucent("run " + quoted(net) + " --output " + quoted(dir / "out") + " --timeout 1");
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "lucent run: error: timed out after 1 s (--timeout) while 'reference' "
                                "(ReferenceRaycaster) was in process"))
        << r.out;
    EXPECT_LT(secs, 30.0);
    EXPECT_TRUE(listing(dir / "out").empty());

    r = runLucent("run " + quoted(net) + " --timeout 0");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.out, "--timeout: 0 is out of range (0, 604800] seconds")) << r.out;
    fs::remove_all(dir);
}

TEST(FaultTest, MemoryBudgetsRefuseWhatDoesNotFitNamingTheProcessor) {
    auto dir = freshDir("budget");
    auto r = runLucent("run " + network("procedural-cube.xml") + " --output " + quoted(dir) +
                       " --set source.size=512 --memory-budget 64M");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.out, "'source' (VolumeSource) failed in process: a 512x512x512 uint8 volume needs "
                                "134217728 bytes (128 MiB), more than the 64.0 MiB left of the memory budget"))
        << r.out;

    r = runLucent("run " + network("procedural-cube.xml") + " --output " + quoted(dir) +
                  " --size 1024x1024 --gpu-memory-budget 4M");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.out, "'eep' (EntryExitPoints) failed in process: a 2D 1024x1024 GL_RGBA16 texture "
                                "needs 8388608 bytes (8.00 MiB) of GPU memory"))
        << r.out;
    EXPECT_TRUE(listing(dir).empty());

    auto huge = writeText(dir / "huge.nhdr", "NRRD0004\ntype: float\ndimension: 3\nsizes: 1024 1024 1024\n"
                                             "encoding: raw\ndata file: none.raw\n");
    r = runLucent("info " + quoted(huge) + " --memory-budget 1G");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.out, "huge.nhdr:4: field 'sizes': 1024x1024x1024 voxels of 4 bytes need 4294967296 "
                                "bytes, more than the limit of 1073741824 (the memory budget, 1.00 GiB, from "
                                "--memory-budget"))
        << r.out;

    r = runLucent("run " + network("procedural-cube.xml") + " --memory-budget 12Q");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.out, "--memory-budget: '12Q' is not a memory size (e.g. 512M, 2G, 1.5GiB, 65536)"))
        << r.out;
    r = runLucent("run " + network("procedural-cube.xml") + " --output " + quoted(dir) + " --json",
                  "LUCENT_MEMORY_BUDGET=nonsense ");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.out, "environment variable LUCENT_MEMORY_BUDGET: 'nonsense'")) << r.out;
    fs::remove_all(dir);
}

TEST(FaultTest, JsonReportsGpuBytesPerProcessorAndTheBudgets) {
    auto dir = freshDir("json");
    auto r = runLucent("run " + network("procedural-cube.xml") + " --output " + quoted(dir) +
                       " --size 64x64 --json --memory-budget 2G --gpu-memory-budget 1G");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "\"memory_budget_bytes\":2147483648")) << r.out;
    EXPECT_TRUE(contains(r.out, "\"gpu_memory_budget_bytes\":1073741824")) << r.out;
    // EntryExitPoints holds two 64x64 RGBA16 targets without depth: 64*64*(8 + 8) bytes,
    // plus its box geometry.
    auto at = r.out.find("\"name\":\"eep\"");
    ASSERT_NE(at, std::string::npos) << r.out;
    auto bytesAt = r.out.find("\"gpu_bytes\":", at);
    ASSERT_NE(bytesAt, std::string::npos) << r.out;
    long long bytes = std::stoll(r.out.substr(bytesAt + 12));
    EXPECT_GE(bytes, 64 * 64 * 16);
    EXPECT_LT(bytes, 64 * 64 * 16 + 4096);
    fs::remove_all(dir);
}

// Broken plugins are warnings that name each file; the network still runs.
TEST(FaultTest, PluginsThatFailToLoadAreWarningsAndTheRunContinues) {
    auto dir = freshDir("plugins");
    auto r = runLucent("run " + network("procedural-cube.xml") + " --output " + quoted(dir) +
                       " --plugin-dir " + quoted(LUCENT_TEST_PLUGIN_DIR));
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "lucent: warning: ")) << r.out;
    EXPECT_TRUE(contains(r.out, "lucent-test_badabi.so")) << r.out;
    EXPECT_TRUE(contains(r.out, "lucent-test_throwing.so")) << r.out;
    EXPECT_TRUE(fs::exists(dir / "procedural-cube.png"));
    fs::remove_all(dir);
}
