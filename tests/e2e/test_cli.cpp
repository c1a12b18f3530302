// The lucent tool's commands, flags and error messages.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "tests/e2e/cli.h"

using namespace lucent::test;


TEST(CliTest, HelpOnEveryCommand) {
    for (const char* c : {"run", "validate", "list", "info", "compare", "sweep", "gradients"}) {
        auto r = runLucent(std::string(c) + " --help");
        EXPECT_EQ(r.exitCode, 0) << c;
        EXPECT_TRUE(contains(r.out, std::string("usage: lucent ") + c)) << r.out;
    }
    auto r = runLucent("--help");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_TRUE(contains(r.out, "commands:"));
}

TEST(CliTest, UnknownCommandsFlagsAndBadValuesAreUsageErrors) {
    auto r = runLucent("render x.xml");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.out, "unknown command 'render'")) << r.out;

    r = runLucent("run " + network("showcase.xml") + " --fast");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.out, "unknown option '--fast'")) << r.out;

    r = runLucent("run " + network("showcase.xml") + " --size 512");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.out, "WxH")) << r.out;

    r = runLucent("run " + network("showcase.xml") + " --frames 0");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.out, "--frames")) << r.out;

    r = runLucent("run " + network("showcase.xml") + " --gl vulkan");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.out, "osmesa")) << r.out;

    r = runLucent("run " + network("showcase.xml") + " --set raycaster.samplingRate=fast");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.out, "raycaster.samplingRate")) << r.out;
    EXPECT_TRUE(contains(r.out, "float in [0.01, 64]")) << r.out;

    r = runLucent("run " + network("showcase.xml") + " --set raycaster.speed=1");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.out, "no property 'speed'")) << r.out;

    r = runLucent("run " + network("showcase.xml") + " --set nonsense");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.out, "processor.property=value")) << r.out;
}

TEST(CliTest, MissingAndBrokenNetworksNameFileAndLine) {
    auto r = runLucent("run /nonexistent/net.xml");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.out, "/nonexistent/net.xml")) << r.out;

    r = runLucent("validate " + data("networks/broken.xml"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.out, "broken.xml:4: property 'source.generator': unknown option 'hexagon'")) << r.out;
    EXPECT_TRUE(contains(r.out, "broken.xml:7: property 'raycaster.samplingRate': 1000 is out of range")) << r.out;
    EXPECT_TRUE(contains(r.out, "broken.xml:10: cannot connect 'source.volume' (Volume) to 'writer.image' (RenderTarget)")) << r.out;
    EXPECT_TRUE(contains(r.out, "broken.xml:6: required inport 'raycaster.volume' (Volume) is not connected")) << r.out;

    r = runLucent("run " + data("networks/broken.xml"));
    EXPECT_EQ(r.exitCode, 1);
}

// validate also looks at the files a network reads: a missing volume or transfer-function
// file, a folder where a file should be, named with the file and the processor's line. A
// stale path a procedural VolumeSource does not read is no problem.
TEST(CliTest, ValidateNamesMissingInputFiles) {
    auto dir = freshDir("validate-files");
    // Writes a network of a VolumeSource and a TransferFunction with these property lines
    // and validates it.
    auto validate = [&](const char* name, const std::string& source, const std::string& tf) {
        std::ofstream(dir / name) << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                                     "<LucentNetwork version=\"1\">\n"
                                     "    <Processor type=\"VolumeSource\" name=\"source\">\n"
                                  << source
                                  << "    </Processor>\n"
                                     "    <Processor type=\"TransferFunction\" name=\"tf\">\n"
                                  << tf
                                  << "    </Processor>\n"
                                     "</LucentNetwork>\n";
        return runLucent("validate " + quoted(dir / name));
    };
    auto prop = [](const char* id, const char* value) {
        return std::string("        <Property id=\"") + id + "\" value=\"" + value + "\"/>\n";
    };
    std::filesystem::create_directories(dir / "folder.nii");
    auto r = validate("missing.xml", prop("generator", "file") + prop("file", "nowhere.nii.gz"),
                      prop("file", "gone.tf"));
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "missing.xml:3: 'source' (VolumeSource): property 'file': file '" +
                                    (dir / "nowhere.nii.gz").string() + "' does not exist"))
        << r.out;
    EXPECT_TRUE(contains(r.out, "missing.xml:7: 'tf' (TransferFunction): property 'file': file '" +
                                    (dir / "gone.tf").string() + "' does not exist"))
        << r.out;

    r = validate("folder.xml", prop("generator", "file") + prop("file", "folder.nii"), "");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "is not a regular file")) << r.out;

    r = validate("empty.xml", prop("generator", "file"), "");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "property 'file' is empty and generator is 'file'")) << r.out;

    r = validate("stale.xml", prop("generator", "sphere") + prop("file", "nowhere.nii.gz"), "");
    EXPECT_EQ(r.exitCode, 0) << r.out;
    std::filesystem::remove_all(dir);
}

TEST(CliTest, JsonReportsRunsTimesAndPruning) {
    auto dir = freshDir("json");
    auto r = runLucent("run " + data("networks/dangling.xml") + " --output " + quoted(dir) +
                       " --frames 3 --orbit 10 --json");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    // The source is read once; the camera turns every frame, so what depends on it re-runs.
    EXPECT_TRUE(contains(r.out, "{\"name\":\"source\",\"type\":\"VolumeSource\",\"runs\":1,")) << r.out;
    EXPECT_TRUE(contains(r.out, "{\"name\":\"eep\",\"type\":\"EntryExitPoints\",\"runs\":3,")) << r.out;
    EXPECT_TRUE(contains(r.out, "{\"name\":\"raycaster\",\"type\":\"Raycaster\",\"runs\":3,")) << r.out;
    EXPECT_TRUE(contains(r.out, "{\"name\":\"unused\",\"type\":\"Raycaster\",\"runs\":0,")) << r.out;
    EXPECT_TRUE(contains(r.out, "\"frame_ms_median\":")) << r.out;
    EXPECT_TRUE(contains(r.out, "\"gpu_ms\":")) << r.out;
    EXPECT_TRUE(contains(r.out, "\"errors\":[]")) << r.out;
    std::filesystem::remove_all(dir);
}

TEST(CliTest, ProcessorFailuresNameTheProcessorAndExitNonZero) {
    auto dir = freshDir("fail");
    auto r = runLucent("run " + network("showcase.xml") + " --output " + quoted(dir) +
                       " --set source.file=missing.nii.gz --size 32x32");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.out, "'source' (VolumeSource) failed in process")) << r.out;
    EXPECT_TRUE(contains(r.out, "missing.nii.gz")) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "showcase.png")) << "no output from a failed run";
    std::filesystem::remove_all(dir);
}

TEST(CliTest, UnwritableOutputIsAClearErrorWithoutPartialFiles) {
    auto dir = freshDir("ro");
    auto r = runLucent("run " + network("procedural-cube.xml") + " --output " + quoted(dir) +
                       " --set writer.file=no/such/folder/x.png");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.out, "'writer' (ImageWriter) failed in process")) << r.out;
    EXPECT_TRUE(contains(r.out, "does not exist")) << r.out;
    std::filesystem::remove_all(dir);
}

TEST(CliTest, ListShowsProcessorsPortsPropertiesAndPluginOrigin) {
    auto r = runLucent("list");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    for (const char* t : {"VolumeSource", "TransferFunction", "EntryExitPoints", "Raycaster", "ImageWriter"})
        EXPECT_TRUE(contains(r.out, t)) << t;
    EXPECT_TRUE(contains(r.out, "prop samplingRate : float in [0.01, 64] = 2"));
    EXPECT_TRUE(contains(r.out, "ImageInvert"));
    EXPECT_TRUE(contains(r.out, "(plugin: "));
    r = runLucent("list --json");
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_TRUE(contains(r.out, "\"type\":\"ImageInvert\""));
    EXPECT_TRUE(contains(r.out, "lucent-imageinvert.so"));
}

TEST(CliTest, PluginDirMustExist) {
    auto r = runLucent("list --plugin-dir /nonexistent/plugins");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.out, "/nonexistent/plugins")) << r.out;
}

TEST(CliTest, InfoDescribesARealVolume) {
    const char* mri = "/usr/share/mricron/templates/ch2.nii.gz";
    if (!std::filesystem::exists(mri)) GTEST_SKIP() << "mricron-data not installed";
    auto r = runLucent(std::string("info ") + mri);
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "181 x 217 x 181"));
    EXPECT_TRUE(contains(r.out, "uint8"));
    EXPECT_TRUE(contains(r.out, "7109137 bytes"));
    r = runLucent("info /nonexistent.nrrd");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.out, "/nonexistent.nrrd")) << r.out;
}

TEST(CliTest, CompareReportsMetricsAndWritesAHeatmap) {
    auto dir = freshDir("cmp");
    ASSERT_EQ(runLucent("run " + network("procedural-cube.xml") + " --output " + quoted(dir)).exitCode, 0);
    ASSERT_EQ(runLucent("run " + network("procedural-cube.xml") + " --output " + quoted(dir) +
                        " --set writer.file=b.png --set raycaster.samplingRate=0.5").exitCode, 0);
    auto same = runLucent("compare " + quoted(dir / "procedural-cube.png") + " " +
                          quoted(dir / "procedural-cube.png") + " --json");
    ASSERT_EQ(same.exitCode, 0) << same.out;
    EXPECT_TRUE(contains(same.out, "\"rmse\":0,\"psnr\":null,\"ssim\":1")) << same.out;
    auto diff = runLucent("compare " + quoted(dir / "procedural-cube.png") + " " +
                          quoted(dir / "b.png") + " --diff " + quoted(dir / "heat.png"));
    ASSERT_EQ(diff.exitCode, 0) << diff.out;
    EXPECT_TRUE(contains(diff.out, "nan_pixels 0 of 16384")) << diff.out;
    EXPECT_TRUE(std::filesystem::exists(dir / "heat.png"));
    auto bad = runLucent("compare " + quoted(dir / "procedural-cube.png"));
    EXPECT_EQ(bad.exitCode, 2);
    auto mismatch = runLucent("run " + network("procedural-cube.xml") + " --output " + quoted(dir) +
                              " --set writer.file=small.png --size 64x64");
    ASSERT_EQ(mismatch.exitCode, 0);
    auto sizes = runLucent("compare " + quoted(dir / "procedural-cube.png") + " " + quoted(dir / "small.png"));
    EXPECT_EQ(sizes.exitCode, 1);
    EXPECT_TRUE(contains(sizes.out, "differ in size")) << sizes.out;
    std::filesystem::remove_all(dir);
}

TEST(CliTest, GradientsReportsAngularErrorPerMethod) {
    auto r = runLucent("gradients --size 32 --type float32 --json");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    auto meanOf = [&](const std::string& m) {
        auto at = r.out.find("\"method\":\"" + m + "\",\"mean_deg\":");
        EXPECT_NE(at, std::string::npos) << m << "\n" << r.out;
        return std::stod(r.out.substr(r.out.find(':', r.out.find("mean_deg", at)) + 1));
    };
    EXPECT_LT(meanOf("central"), meanOf("forward"));
    EXPECT_LT(meanOf("sobel"), meanOf("backward"));
    auto bad = runLucent("gradients --shape cube-in-cube");
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_TRUE(contains(bad.out, "no analytic gradient")) << bad.out;
}

TEST(CliTest, SwitchesTakeNoValue) {
    auto r = runLucent("run " + network("procedural-cube.xml") + " --json=false");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.out, "--json takes no value")) << r.out;
    r = runLucent("gradients --size 4096");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.out, "out of range 1..512")) << r.out;
}

// llvmpipe ends a shader invocation's loops once they have run 65535 iterations together: a
// faint transfer function gives each pixel hundreds of shaded samples, each with an alpha
// shadow ray through the volume, past that. The Raycaster counts those pixels and `lucent
// run` warns (lib/shadowrays.glsl, LOOP_BUDGET); the network's own transfer function stays
// far below the limit and gets no warning.
TEST(CliTest, ShadowRaysPastLlvmpipesLoopLimitAreReported) {
    auto dir = freshDir("looplimit");
    const std::string base = "run " + network("shadows-alpharays.xml") + " --size 48x48 --json --output " +
                             quoted(dir);
    auto fog = runLucent(base + " --set 'tf.keys=0 0 0 0 0; 0.1 1 1 1 0.004; 1 1 1 1 0.004'");
    ASSERT_EQ(fog.exitCode, 0) << fog.out;
    if (!contains(fog.out, "llvmpipe")) GTEST_SKIP() << "not llvmpipe: no loop limit";
    std::smatch m;
    ASSERT_TRUE(std::regex_search(fog.out, m, std::regex("\"loopLimitPixels\":([0-9.e+]+)"))) << fog.out;
    EXPECT_GT(std::stod(m[1].str()), 100.0) << fog.out;
    EXPECT_TRUE(contains(fog.out, "lucent run: warning: 'raycaster' (Raycaster): ")) << fog.out;
    EXPECT_TRUE(contains(fog.out, "\"warnings\":[\"'raycaster' (Raycaster): ")) << fog.out;
    auto plain = runLucent(base);
    ASSERT_EQ(plain.exitCode, 0) << plain.out;
    ASSERT_TRUE(std::regex_search(plain.out, m, std::regex("\"loopLimitPixels\":([0-9.e+]+)"))) << plain.out;
    EXPECT_EQ(std::stod(m[1].str()), 0.0) << plain.out;
    EXPECT_FALSE(contains(plain.out, "lucent run: warning")) << plain.out;
    EXPECT_TRUE(contains(plain.out, "\"warnings\":[]")) << plain.out;
    // The RayTracer's passes keep to the same budget and report it the same way.
    auto traced = runLucent("run " + network("raytrace-mri.xml") + " --size 48x48 --json --output " + quoted(dir) +
                            " --set raytracer.shadows=alphaRays --set 'tf.keys=0 0 0 0 0; 0.05 1 1 1 0.004; 1 1 1 1 0.004'");
    ASSERT_EQ(traced.exitCode, 0) << traced.out;
    ASSERT_TRUE(std::regex_search(traced.out, m, std::regex("\"loopLimitPixels\":([0-9.e+]+)"))) << traced.out;
    EXPECT_GT(std::stod(m[1].str()), 0.0) << traced.out;
    EXPECT_TRUE(contains(traced.out, "lucent run: warning: 'raytracer' (RayTracer): ")) << traced.out;
    std::filesystem::remove_all(dir);
}

// A primary ray whose samples, four loop iterations reserved for each and 1024 for the rest
// of the shader, pass llvmpipe's loop limit may end at it: a 300^3 cube at rate 32 (diagonal
// 519.6 voxels, 16 630 samples: 67 544 iterations) gets a warning, at rate 28 (14 552: 59 232)
// none. The two bracket the limit, so a reserve other than about 4 per sample fails one of
// them; rate 31.25 (16 240: 65 984) warns only with the 1024 (64 960 without). `lucent bench`
// reports the warning too, once, in its JSON and with its table.
TEST(CliTest, RaysLongerThanLlvmpipesLoopLimitAreReported) {
    auto dir = freshDir("longrays");
    const std::string base = "run " + network("procedural-cube.xml") +
                             " --set source.size=300 --size 8x8 --json --output " + quoted(dir);
    auto longer = runLucent(base + " --set raycaster.samplingRate=32");
    ASSERT_EQ(longer.exitCode, 0) << longer.out;
    if (!contains(longer.out, "llvmpipe")) GTEST_SKIP() << "not llvmpipe: no loop limit";
    EXPECT_TRUE(contains(longer.out, "lucent run: warning: 'raycaster' (Raycaster): the longest rays take up "
                                     "to 16630 samples")) << longer.out;
    auto shorter = runLucent(base + " --set raycaster.samplingRate=28");
    ASSERT_EQ(shorter.exitCode, 0) << shorter.out;
    EXPECT_FALSE(contains(shorter.out, "lucent run: warning")) << shorter.out;
    auto reserved = runLucent(base + " --set raycaster.samplingRate=31.25");
    ASSERT_EQ(reserved.exitCode, 0) << reserved.out;
    EXPECT_TRUE(contains(reserved.out, "lucent run: warning: 'raycaster' (Raycaster): the longest rays take up "
                                       "to 16240 samples")) << reserved.out;
    const std::string bench = "bench " + network("procedural-cube.xml") +
                              " --set source.size=300 --size 8x8 --frames 2 --warmup 1 --orbit 10";
    auto benchJson = runLucent(bench + " --json --set raycaster.samplingRate=32");
    ASSERT_EQ(benchJson.exitCode, 0) << benchJson.out;
    const std::string warning = "'raycaster' (Raycaster): the longest rays take up to 16630 samples";
    EXPECT_TRUE(contains(benchJson.out, "\"warnings\":[\"" + warning)) << benchJson.out;
    const std::size_t once = benchJson.out.find(warning);
    EXPECT_EQ(benchJson.out.find(warning, once + 1), std::string::npos) << benchJson.out;
    auto benchTable = runLucent(bench + " --set raycaster.samplingRate=32");
    ASSERT_EQ(benchTable.exitCode, 0) << benchTable.out;
    EXPECT_TRUE(contains(benchTable.out, "lucent bench: warning: " + warning)) << benchTable.out;
    auto benchShorter = runLucent(bench + " --json --set raycaster.samplingRate=28");
    ASSERT_EQ(benchShorter.exitCode, 0) << benchShorter.out;
    EXPECT_TRUE(contains(benchShorter.out, "\"warnings\":[]")) << benchShorter.out;
    std::filesystem::remove_all(dir);
}
