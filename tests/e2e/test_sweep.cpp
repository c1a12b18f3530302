// lucent sweep: configurations, timing table, CSV, SVG, heat maps, references and errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "tests/e2e/cli.h"

using namespace lucent::test;
namespace fs = std::filesystem;

namespace {


void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

/// sweep.csv as rows of fields (no quoted commas in these tests).
std::vector<std::vector<std::string>> readCsv(const fs::path& p) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(slurp(p));
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> fields;
        std::stringstream ls(line);
        std::string f;
        while (std::getline(ls, f, ',')) fields.push_back(f);
        rows.push_back(fields);
    }
    return rows;
}

const std::string kHeader = "config,median_ms,gpu_ms,rmse,psnr,ssim,max_abs,nan_pixels";

bool registered(const std::string& type) {
    static const std::string list = runLucent("list").out;
    return contains(list, "\n" + type + "  [") || list.rfind(type + "  [", 0) == 0;
}

}  // namespace

TEST(SweepTest, HelpDescribesOptionsAndTiming) {
    auto r = runLucent("sweep --help");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_TRUE(contains(r.out, "usage: lucent sweep")) << r.out;
    EXPECT_TRUE(contains(r.out, "--vary")) << r.out;
    EXPECT_TRUE(contains(r.out, "--reference")) << r.out;
    EXPECT_TRUE(contains(runLucent("--help").out, "sweep"));
}

TEST(SweepTest, ErrorFallsAsTheSamplingRateRises) {
    auto dir = freshDir("sweep-rate");
    auto r = runLucent("sweep " + network("marschner-lobb.xml") +
                       " --vary raycaster.samplingRate=0.5,2 --reference " +
                       data("networks/marschner-lobb-fine.xml") +
                       " --size 64x64 --frames 2 --out " + quoted(dir));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    // The table on stdout: a header and one aligned line per configuration.
    EXPECT_TRUE(contains(r.out, "median_ms")) << r.out;
    EXPECT_TRUE(contains(r.out, "samplingRate-0.5")) << r.out;

    auto rows = readCsv(dir / "sweep.csv");
    ASSERT_EQ(rows.size(), 3u) << slurp(dir / "sweep.csv");
    std::string header;
    for (auto& f : rows[0]) header += (header.empty() ? "" : ",") + f;
    EXPECT_EQ(header, kHeader + ",raycaster.samplingRate");
    EXPECT_EQ(rows[1][0], "samplingRate-0.5");
    EXPECT_EQ(rows[2][0], "samplingRate-2");
    EXPECT_EQ(rows[1].back(), "0.5");
    for (int i : {1, 2}) {
        ASSERT_EQ(rows[i].size(), 9u);
        for (int c : {1, 3, 4, 5, 6}) EXPECT_TRUE(std::isfinite(std::stod(rows[i][c]))) << rows[i][c];
        EXPECT_GT(std::stod(rows[i][1]), 0.0);
        EXPECT_EQ(rows[i][7], "0");
    }
    double coarse = std::stod(rows[1][3]), fine = std::stod(rows[2][3]);
    EXPECT_GT(coarse, 0.0);
    EXPECT_LE(fine, coarse) << "refining the sampling rate must not increase the error";

    std::string svg = slurp(dir / "sweep.svg");
    EXPECT_TRUE(contains(svg, "<svg")) << svg;
    EXPECT_TRUE(contains(svg, ">samplingRate-0.5<"));
    EXPECT_TRUE(contains(svg, ">samplingRate-2<"));
    EXPECT_TRUE(contains(svg, "RMSE"));
    for (const char* c : {"samplingRate-0.5", "samplingRate-2"}) {
        EXPECT_TRUE(fs::exists(dir / c / "marschner-lobb.png")) << c;
        EXPECT_TRUE(fs::exists(dir / c / "marschner-lobb-error.png")) << c;
    }
    EXPECT_TRUE(fs::exists(dir / "reference" / "marschner-lobb.png"));
    fs::remove_all(dir);
}

TEST(SweepTest, TwoVariesRenderTheCartesianProductAndJsonListsRows) {
    auto dir = freshDir("sweep-product");
    auto r = runLucent("sweep " + network("procedural-cube.xml") +
                       " --vary raycaster.samplingRate=0.5,2" +
                       " --vary 'raycaster.background=|0 0 0 1|0 0 1 1'" +
                       " --reference " + network("procedural-cube.xml") +
                       " --size 32x32 --frames 1 --json --out " + quoted(dir));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(r.out.front(), '{') << r.out;
    EXPECT_TRUE(contains(r.out, "\"rows\":[")) << r.out;
    EXPECT_TRUE(contains(r.out, "\"raycaster.background\":\"0 0 1 1\"")) << r.out;
    auto rows = readCsv(dir / "sweep.csv");
    ASSERT_EQ(rows.size(), 5u) << slurp(dir / "sweep.csv");
    EXPECT_EQ(rows[1][0], "samplingRate-0.5_background-0-0-0-1");
    EXPECT_EQ(rows[4][0], "samplingRate-2_background-0-0-1-1");
    // The network's own values (rate 4, blue background) are the reference; a blue
    // background at rate 2 differs only by the sampling of a binary cube.
    EXPECT_GT(std::stod(rows[1][3]), std::stod(rows[4][3]));
    for (int i = 1; i <= 4; ++i) EXPECT_TRUE(fs::exists(dir / rows[i][0] / "procedural-cube-error.png"));
    fs::remove_all(dir);
}

// Ten configurations: more than one batch of interleaved ones (8). Every other one fails at
// run time (precomputed gradients with no GradientPrecompute): the rows keep the product's
// order across the batches, each failure in its place, named, and the exit code is 1.
TEST(SweepTest, RowsKeepTheirOrderAcrossInterleavedBatchesWithFailuresInPlace) {
    auto dir = freshDir("sweep-batches");
    auto r = runLucent("sweep " + network("procedural-cube.xml") +
                       " --vary raycaster.samplingRate=0.5,1,2,3,4" +
                       " --vary raycaster.gradient=central,precomputed --vary raycaster.shading=phong" +
                       " --reference " + network("procedural-cube.xml") +
                       " --size 16x16 --frames 2 --out " + quoted(dir));
    EXPECT_EQ(r.exitCode, 1) << r.out;
    auto rows = readCsv(dir / "sweep.csv");
    ASSERT_EQ(rows.size(), 11u) << slurp(dir / "sweep.csv");
    const char* rates[] = {"0.5", "1", "2", "3", "4"};
    for (int i = 0; i < 10; ++i) {
        const auto& row = rows[std::size_t(i) + 1];
        const bool precomputed = i % 2 == 1;
        EXPECT_EQ(row[0], std::string("samplingRate-") + rates[i / 2] + "_gradient-" +
                              (precomputed ? "precomputed" : "central") + "_shading-phong");
        if (precomputed) {
            EXPECT_EQ(row[1], "nan") << row[0];
            EXPECT_TRUE(contains(r.out, row[0] + ": 'raycaster' (Raycaster) failed in process: gradient is "
                                                 "'precomputed'")) << r.out;
        } else {
            EXPECT_GT(std::stod(row[1]), 0.0) << row[0];
            EXPECT_TRUE(std::isfinite(std::stod(row[3]))) << row[0];
        }
    }
    fs::remove_all(dir);
}

TEST(SweepTest, SeveralWritersAddAnImageColumn) {
    auto dir = freshDir("sweep-images");
    auto r = runLucent("sweep " + network("entryexitpoints.xml") +
                       " --vary 'eep.camera=|eye=0 0 4|eye=0 0 5' --reference " +
                       network("entryexitpoints.xml") + " --size 32x32 --frames 1 --out " + quoted(dir));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    auto rows = readCsv(dir / "sweep.csv");
    ASSERT_EQ(rows.size(), 5u) << slurp(dir / "sweep.csv");
    EXPECT_EQ(rows[0][8], "image");
    EXPECT_EQ(rows[0][9], "eep.camera");
    EXPECT_EQ(rows[1][8], "entry.exr");
    EXPECT_EQ(rows[2][8], "exit.exr");
    EXPECT_EQ(rows[3][0], "camera-eye-0-0-5");
    EXPECT_EQ(rows[3][9], "eye=0 0 5");
    EXPECT_TRUE(fs::exists(dir / "camera-eye-0-0-5" / "exit-error.png"));
    EXPECT_TRUE(contains(slurp(dir / "sweep.svg"), ">exit.exr<")) << "one legend entry per image";
    fs::remove_all(dir);
}

TEST(SweepTest, BadVariesAreUsageErrorsNamingThePropertyAndAllowedValues) {
    auto cube = network("procedural-cube.xml");
    auto r = runLucent("sweep " + cube + " --vary raycaster.speed=1,2");
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "no property 'speed'")) << r.out;

    r = runLucent("sweep " + cube + " --vary raycaster.samplingRate=0.5,fast");
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "raycaster.samplingRate")) << r.out;
    EXPECT_TRUE(contains(r.out, "fast")) << r.out;
    EXPECT_TRUE(contains(r.out, "float in [0.01, 64]")) << r.out;

    r = runLucent("sweep " + cube + " --vary samplingRate");
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "processor.property=value1,value2")) << r.out;

    r = runLucent("sweep " + cube + " --vary raycaster.samplingRate=1,,2");
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "empty value")) << r.out;

    r = runLucent("sweep " + cube + " --vary nobody.samplingRate=1");
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "no processor named 'nobody'")) << r.out;

    r = runLucent("sweep " + cube);
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "nothing to vary")) << r.out;
}

TEST(SweepTest, SweepFilesResolveTheirNetworkAndReportFileAndLine) {
    auto dir = freshDir("sweep-file");
    write(dir / "missing.xml",
          "<?xml version=\"1.0\"?>\n"
          "<LucentSweep version=\"1\" network=\"no/such/network.xml\">\n"
          "    <Vary property=\"raycaster.samplingRate\" values=\"1,2\"/>\n"
          "</LucentSweep>\n");
    auto r = runLucent("sweep " + quoted(dir / "missing.xml") + " --reference " + network("procedural-cube.xml"));
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "missing.xml:2: network '")) << r.out;
    EXPECT_TRUE(contains(r.out, "no/such/network.xml")) << r.out;

    write(dir / "badvalue.xml",
          "<LucentSweep version=\"1\" network=\"" + network("procedural-cube.xml") + "\">\n"
          "    <!-- a comment -->\n"
          "    <Vary property=\"raycaster.samplingRate\" values=\"1,1000\"/>\n"
          "</LucentSweep>\n");
    r = runLucent("sweep " + quoted(dir / "badvalue.xml"));
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "badvalue.xml:3: ")) << r.out;
    EXPECT_TRUE(contains(r.out, "1000")) << r.out;

    write(dir / "badattr.xml",
          "<LucentSweep version=\"1\" network=\"x.xml\" frame=\"3\">\n</LucentSweep>\n");
    r = runLucent("sweep " + quoted(dir / "badattr.xml"));
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "badattr.xml:1: unknown attribute 'frame'")) << r.out;

    write(dir / "broken.xml", "<LucentSweep version=\"1\" network=\"x.xml\">\n<Vary property=\"a.b\"\n");
    r = runLucent("sweep " + quoted(dir / "broken.xml"));
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "broken.xml:")) << r.out;
    EXPECT_TRUE(contains(r.out, "malformed XML")) << r.out;

    // A working sweep file: its frames and size apply, the command line overrides its list.
    fs::create_directories(dir / "sweeps");
    fs::copy_file(network("procedural-cube.xml"), dir / "cube.xml");
    write(dir / "sweeps" / "good.xml",
          "<LucentSweep version=\"1\" network=\"../cube.xml\" reference=\"../cube.xml\" frames=\"1\" size=\"32x32\">\n"
          "    <Vary property=\"raycaster.samplingRate\" values=\"1,2,4\"/>\n"
          "</LucentSweep>\n");
    r = runLucent("sweep " + quoted(dir / "sweeps" / "good.xml") +
                  " --vary raycaster.samplingRate=0.5,4 --out " + quoted(dir / "out"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    auto rows = readCsv(dir / "out" / "sweep.csv");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[2][0], "samplingRate-4");
    EXPECT_EQ(rows[2][3], "0") << "rate 4 is the reference network's own value";
    EXPECT_TRUE(fs::exists(dir / "out" / "reference" / "procedural-cube.png"));
    fs::remove_all(dir);
}

TEST(SweepTest, CpuReferenceReplacesTheRaycaster) {
    auto dir = freshDir("sweep-cpu");
    auto r = runLucent("sweep " + network("procedural-cube.xml") +
                       " --vary raycaster.samplingRate=1,4 --reference cpu --size 32x32 --frames 1 --out " +
                       quoted(dir));
    if (!registered("ReferenceRaycaster")) {
        EXPECT_EQ(r.exitCode, 1) << r.out;
        EXPECT_TRUE(contains(r.out, "the CPU reference needs the ReferenceRaycaster processor")) << r.out;
    } else {
        ASSERT_EQ(r.exitCode, 0) << r.out;
        EXPECT_TRUE(fs::exists(dir / "reference" / "procedural-cube.png"));
        auto rows = readCsv(dir / "sweep.csv");
        ASSERT_EQ(rows.size(), 3u);
        for (int i : {1, 2}) EXPECT_TRUE(std::isfinite(std::stod(rows[i][3]))) << rows[i][3];
    }
    // A network without a Raycaster has nothing to replace.
    r = runLucent("sweep " + network("entryexitpoints.xml") + " --vary entryWriter.bitDepth=8,16 --size 32x32 --frames 1 --out " +
                  quoted(dir / "eep"));
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "has none")) << r.out;
    fs::remove_all(dir);
}

TEST(SweepTest, ShippedSweepsRunAtSmallSize) {
    if (!registered("ReferenceRaycaster")) GTEST_SKIP() << "ReferenceRaycaster is not registered";
    std::regex networkAttr("network=\"([^\"]+)\"");
    std::regex valuesAttr("values=\"([^\"]+)\"");
    for (auto& e : fs::directory_iterator(std::string(LUCENT_SOURCE_DIR) + "/networks/sweeps")) {
        if (e.path().extension() != ".xml") continue;
        std::string text = slurp(e.path());
        std::smatch m;
        ASSERT_TRUE(std::regex_search(text, m, networkAttr)) << e.path();
        fs::path net = e.path().parent_path() / m[1].str();
        if (contains(slurp(net), "/usr/share/mricron/") &&
            !fs::exists("/usr/share/mricron/templates/ch2.nii.gz"))
            continue;  // mricron-data not installed
        // Every <Vary> multiplies the number of configurations (cartesian product).
        std::size_t configs = 1;
        for (auto it = std::sregex_iterator(text.begin(), text.end(), valuesAttr);
             it != std::sregex_iterator(); ++it) {
            std::string values = (*it)[1].str();
            configs *= std::count(values.begin(), values.end(), ',') + 1;
        }
        ASSERT_GT(configs, 1u) << e.path();
        auto dir = freshDir("sweep-shipped-" + e.path().stem().string());
        auto r = runLucent("sweep " + quoted(e.path()) + " --size 24x24 --frames 1 --out " + quoted(dir));
        ASSERT_EQ(r.exitCode, 0) << e.path() << "\n" << r.out;
        EXPECT_EQ(readCsv(dir / "sweep.csv").size(), configs + 1) << e.path();
        fs::remove_all(dir);
    }
}
