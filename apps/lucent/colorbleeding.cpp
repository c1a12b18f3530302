// lucent colorbleeding: the measurements of docs/colorbleeding.md in one command.
//   1. LocalHistograms preprocessing time and memory against the volume size (Cornell box
//      64^3, 128^3, 256^3), with the Raycaster's frame time for Phong and for color bleeding
//      (nearest and trilinear lookup) on the same volume;
//   2. the clustering error (RMSE of E_env and O_env per cell against the exact per-cell
//      reference, core/reference/referencecolorbleeding.h) against n_c and r, with time and
//      memory of the clustered result and of the exact reference.
// Markdown tables on stdout; progress on stderr.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "apps/lucent/cli.h"
#include "core/error.h"
#include "core/evaluator.h"
#include "core/gl/glcontext.h"
#include "core/gl/shadermanager.h"
#include "core/network.h"
#include "core/reference/referencecolorbleeding.h"
#include "processors/colorbleeding.h"
#include "processors/entryexitpoints.h"
#include "processors/localhistograms.h"
#include "processors/raycaster.h"
#include "processors/transferfunctionsource.h"
#include "processors/volumesource.h"

namespace lucent::cli {

namespace {

const char* kHelp =
    "usage: lucent colorbleeding [--quick] [--sizes 64,128,256] [--frames N] [--gl osmesa|egl]\n"
    "                           [--sweep-volume FILE] [--sweep-resolution N]\n"
    "\n"
    "Measures color bleeding (docs/colorbleeding.md) on the procedural Cornell box and prints\n"
    "markdown tables: LocalHistograms preprocessing time and memory per volume size (r = 2,\n"
    "b = 4, n_c = 256, one cell per voxel), the Raycaster's frame time (256x256) with Phong and\n"
    "with color bleeding, and the clustering error against the exact per-cell reference over\n"
    "n_c = 16..4096 and r = 2, 4, 8 (64^3). The disk cache is not used.\n"
    "  --quick      sizes 32,48,64 and the error sweep on 32^3 (a smoke test)\n"
    "  --sizes L    volume sizes for the first table\n"
    "  --frames N   frames per shading mode (median; default 5)\n"
    "  --sweep-volume FILE       the error sweep on a volume file instead of the Cornell box\n"
    "  --sweep-resolution N      its LocalHistograms resolution (0: one cell per voxel)\n";

const char* kTF =
    "0 0 0 0 0; 0.15 0 0 0 0; 0.2 1 0.1 0.08 0.9; 0.3 1 0.1 0.08 0.9; 0.4 0.1 0.9 0.15 0.9; "
    "0.6 0.1 0.9 0.15 0.9; 0.7 0.9 0.9 0.9 0.9; 0.85 0.9 0.9 0.9 0.9; 0.95 1 1 1 0.35; 1 1 1 1 0.35";

template <class T> T& add(Network& n, const std::string& name) {
    return static_cast<T&>(n.addProcessor(std::make_unique<T>(), name));
}

/// source -> histograms -> colorbleeding -> raycaster, with tf and eep.
struct Bench {
    std::unique_ptr<Network> net = std::make_unique<Network>();
    VolumeSource* source;
    TransferFunctionSource* tf;
    LocalHistograms* lh;
    ColorBleeding* cb;
    EntryExitPoints* eep;
    Raycaster* rc;
    std::unique_ptr<Evaluator> ev;

    Bench(GLContext* gl, ShaderManager* shaders, int size) {
        source = &add<VolumeSource>(*net, "source");
        tf = &add<TransferFunctionSource>(*net, "tf");
        lh = &add<LocalHistograms>(*net, "histograms");
        cb = &add<ColorBleeding>(*net, "colorbleeding");
        eep = &add<EntryExitPoints>(*net, "eep");
        rc = &add<Raycaster>(*net, "raycaster");
        net->connect(source->volume, eep->volume);
        net->connect(source->volume, rc->volume);
        net->connect(source->volume, lh->volume);
        net->connect(lh->histograms, cb->histograms);
        net->connect(tf->tf, cb->tf);
        net->connect(tf->tf, rc->tf);
        net->connect(cb->colorBleeding, rc->colorBleeding);
        net->connect(eep->entry, rc->entry);
        net->connect(eep->exit, rc->exit);
        net->link(eep->camera, rc->camera);
        net->setImageSize({256, 256});
        source->generator.fromString("cornell");
        source->size.set(size);
        tf->keys.fromString(kTF);
        lh->cache.set(false);
        cb->strength.set(4.0f);
        eep->camera.fromString("eye=0.3 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38");
        rc->samplingRate.set(2.0f);
        rc->light.fromString("type=point;position=-0.2 0.7 0.4;ambient=0.35 0.35 0.35");
        ev = std::make_unique<Evaluator>(*net, gl, shaders);
    }
    EvaluationReport run() {
        EvaluationReport rep = ev->evaluate({rc});
        if (!rep.ok()) throw Error(rep.errors.front());
        return rep;
    }
    double stat(const EvaluationReport& rep, const char* name) const {
        const ProcessorRun* r = rep.find("histograms");
        if (!r || !r->ran) return 0.0;
        auto it = r->stats.find(name);
        return it == r->stats.end() ? 0.0 : it->second;
    }
    /// Median Raycaster time per shading mode over `frames` camera positions, the modes
    /// interleaved frame by frame (so a load beside this process hits all alike), after one
    /// warm-up frame each (shader builds).
    std::vector<double> frameMs(int frames) {
        const char* modes[3][2] = {{"phong", "nearest"}, {"colorBleeding", "nearest"}, {"colorBleeding", "trilinear"}};
        std::vector<std::vector<double>> ms(3);
        for (int f = -1; f < frames; ++f)
            for (int m = 0; m < 3; ++m) {
                rc->shading.fromString(modes[m][0]);
                cb->filter.fromString(modes[m][1]);
                eep->camera.fromString("eye=" + std::to_string(0.3 + 0.02 * (f + 1)) +
                                       " 0.4 3.4;center=0 0 0;up=0 1 0;fovy=38");
                EvaluationReport rep = run();
                if (const ProcessorRun* r = rep.find("raycaster"); f >= 0 && r && r->ran) ms[m].push_back(r->cpuMs);
            }
        std::vector<double> out;
        for (auto& v : ms) {
            std::sort(v.begin(), v.end());
            out.push_back(v.empty() ? 0.0 : v[v.size() / 2]);
        }
        return out;
    }
};

std::string mib(double bytes) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", bytes / (1024.0 * 1024.0));
    return b;
}

std::vector<int> parseSizes(const std::string& s) {
    std::vector<int> out;
    std::size_t p = 0;
    while (p <= s.size()) {
        std::size_t q = s.find(',', p);
        if (q == std::string::npos) q = s.size();
        out.push_back(parsePositiveInt(s.substr(p, q - p), "--sizes", 1024));
        p = q + 1;
    }
    return out;
}

}  // namespace

int colorBleedingCommand(Args& args) {
    std::vector<int> sizes = {64, 128, 256};
    int sweepSize = 64;
    int frames = 5;
    std::string sweepVolume;
    int sweepResolution = 0;
    GLBackend backend = GLBackend::OSMesa;
    while (!args.done()) {
        if (args.toggle("--help") || args.toggle("-h")) {
            std::cout << kHelp;
            return 0;
        } else if (args.toggle("--quick")) {
            sizes = {32, 48, 64};
            sweepSize = 32;
        } else if (args.flag("--sizes")) sizes = parseSizes(args.value("--sizes"));
        else if (args.flag("--frames")) frames = parsePositiveInt(args.value("--frames"), "--frames", 1000);
        else if (args.flag("--sweep-volume")) sweepVolume = args.value("--sweep-volume");
        else if (args.flag("--sweep-resolution"))
            sweepResolution = parsePositiveInt(args.value("--sweep-resolution"), "--sweep-resolution", 1024);
        else if (args.flag("--gl")) backend = parseGLOption(args.value("--gl"));
        else args.unknown();
    }
    Runtime rt;
    rt.loadPlugins({});
    rt.startGL(backend);
    std::cout << "renderer: " << rt.gl->renderer() << "\n\n";

    std::cout << "## Preprocessing and frame time against volume size\n\n"
              << "Cornell box, r = 2, b = 4 (16 bins), n_c = 256, one cell per voxel; frames "
                 "256x256, samplingRate 2, median of "
              << frames << ".\n\n"
              << "| volume | distinct histograms | clusters | histograms ms CPU / GPU | "
                 "clustering ms CPU / GPU | preprocess ms CPU / GPU | result MiB | working MiB | "
                 "Phong ms | bleeding ms (nearest) | ratio | bleeding ms (trilinear) | ratio |\n"
              << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (int n : sizes) {
        std::cerr << "colorbleeding: " << n << "^3 ...\n";
        Bench b(rt.gl.get(), rt.shaders.get(), n);
        b.lh->radius.set(2.0f);
        b.lh->clusters.set(256);
        b.rc->shading.set("colorBleeding");
        b.lh->device.set("gpu");
        EvaluationReport gpu = b.run();
        b.lh->device.set("cpu");
        EvaluationReport cpu = b.run();
        std::vector<double> ms = b.frameMs(frames);
        char line[640];
        std::snprintf(line, sizeof line,
                      "| %d^3 | %.0f | %.0f | %.0f / %.0f | %.0f / %.0f | %.0f / %.0f | %s | %s | %.1f | %.1f | "
                      "%.2f | %.1f | %.2f |\n",
                      n, b.stat(cpu, "uniqueHistograms"), b.stat(cpu, "clusters"), b.stat(cpu, "histogramMs"),
                      b.stat(gpu, "histogramMs"), b.stat(cpu, "clusterMs"), b.stat(gpu, "clusterMs"),
                      b.stat(cpu, "preprocessMs"), b.stat(gpu, "preprocessMs"), mib(b.stat(cpu, "bytes")).c_str(),
                      mib(b.stat(cpu, "workingBytes")).c_str(), ms[0], ms[1], ms[0] > 0 ? ms[1] / ms[0] : 0.0,
                      ms[2], ms[0] > 0 ? ms[2] / ms[0] : 0.0);
        std::cout << line << std::flush;
    }

    Bench b(rt.gl.get(), rt.shaders.get(), sweepSize);
    if (!sweepVolume.empty()) {
        b.source->generator.fromString("file");
        b.source->file.fromString(sweepVolume);
    }
    b.lh->resolution.set(sweepResolution);
    std::cout << "\n## Clustering error against n_c and r\n\n"
              << (sweepVolume.empty() ? "Cornell box " + std::to_string(sweepSize) + "^3" : sweepVolume)
              << ", b = 4, " << (sweepResolution ? std::to_string(sweepResolution) + " cells along the longest axis" : "one cell per voxel") << ". RMSE and max of E_env (per channel) and O_env "
                 "per cell against the exact per-cell reference (double, no quantization, no "
                 "clustering); exact MiB = what storing the exact histograms would take on the "
                 "GPU (16 bits per bin per cell).\n\n"
              << "| r | n_c | clusters | RMSE E | max E | RMSE O | max O | preprocess ms | "
                 "result MiB | reference ms | exact MiB |\n"
              << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    b.rc->shading.set("colorBleeding");
    b.run();
    auto volume = b.source->volume.data();
    auto tf = b.tf->tf.data();
    for (float r : {2.0f, 4.0f, 8.0f}) {
        b.lh->radius.set(r);
        LocalHistogramParams p = b.lh->params();
        auto start = std::chrono::steady_clock::now();
        std::cerr << "colorbleeding: exact reference r = " << r << " ...\n";
        ReferenceLocalHistograms exact = referenceLocalHistograms(*volume, p);
        auto env = referenceEnvironment(exact, *tf);
        double refMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        double exactBytes = double(exact.histograms.size()) * 2.0;
        for (int nc : {16, 64, 256, 1024, 4096}) {
            std::cerr << "colorbleeding: r = " << r << ", n_c = " << nc << " ...\n";
            b.lh->clusters.set(nc);
            EvaluationReport rep = b.run();
            auto data = b.lh->histograms.data();
            ColorBleedingError e = compareColorBleeding(*data, env, *tf);
            char line[512];
            std::snprintf(line, sizeof line,
                          "| %g | %d | %d | %.5f | %.4f | %.5f | %.4f | %.0f | %s | %.0f | %s |\n", r, nc,
                          data->clusters, e.rmseColor, e.maxColor, e.rmseOcclusion, e.maxOcclusion,
                          b.stat(rep, "preprocessMs"), mib(b.stat(rep, "bytes")).c_str(), refMs,
                          mib(exactBytes).c_str());
            std::cout << line << std::flush;
        }
    }
    return 0;
}

}  // namespace lucent::cli
