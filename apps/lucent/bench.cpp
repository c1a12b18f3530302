// lucent bench: frame times of a network, per processor, with the warm-up left out
// (docs/performance.md). Reported as medians and spreads, never as single timings.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "apps/lucent/cli.h"
#include "apps/lucent/frames.h"
#include "core/error.h"
#include "core/evaluator.h"
#include "core/fileutil.h"
#include "core/json.h"
#include "core/networkxml.h"
#include "core/properties.h"
#include "core/setspec.h"
#include "core/strutil.h"
#include "core/volume.h"

namespace lucent::cli {

namespace fs = std::filesystem;

namespace {

const char* kBenchHelp =
    "usage: lucent bench NETWORK [options]\n"
    "\n"
    "Times NETWORK's frames: each frame re-runs what a camera move re-runs (or what --orbit\n"
    "and --light-orbit change) up to the sinks' inputs, so files are not written. Warm-up\n"
    "frames are left out; medians and the 10%-90% spread are reported per configuration and\n"
    "per processor, with the GPU memory the processors hold and its ratio to the bytes of\n"
    "the volumes on the network's ports. The --vary configurations are all set up first and\n"
    "their timed frames interleaved, so their ratios hold on a busy machine.\n"
    "\n"
    "options:\n"
    "  --size WxH                image size (default: the network's)\n"
    "  --frames N                timed frames per configuration (default 10)\n"
    "  --warmup N                untimed frames first (default 2; shaders compile, caches fill)\n"
    "  --orbit DEG               turn the cameras by DEG before every frame\n"
    "  --light-orbit DEG         turn the lights by DEG about the camera's up axis before\n"
    "                            every frame (light-dependent caches are rebuilt every frame)\n"
    "  --vary PROC.PROP=V1,V2    benchmark each value (repeatable; the product is run)\n"
    "  --set PROC.PROP=VALUE     set a property first (repeatable)\n"
    "  --count-samples           switch on countSamples where a processor has it and report\n"
    "                            samples per second of GPU time (adds one atomic per ray)\n"
    "  --gl osmesa|egl           headless GL backend (default: osmesa)\n"
    "  --json                    print one JSON object instead of the table\n"
    "  --out FILE                also write the JSON to FILE\n"
    "  --plugin-dir DIR          also load plugins from DIR (repeatable)\n"
    "\n"
    "JSON: network, gl, renderer, size, frames, warmup, orbit_deg, light_orbit_deg, configs[\n"
    "{values{PROC.PROP: V}, frame_ms_median, frame_ms_p10, frame_ms_p90, gpu_ms_median,\n"
    "samples, samples_per_s, gpu_bytes, volume_bytes, processors[{name, type, runs, cpu_ms, gpu_ms,\n"
    "gpu_bytes, stats}], warnings[], error}]. Warnings (each once per configuration) also go\n"
    "to stderr with the table.\n";

constexpr int kMaxFrames = 100000;
constexpr long long kMaxConfigs = 10000;

struct ProcessorTimes {
    int runs = 0;
    std::vector<double> cpu, gpu;
    std::int64_t gpuBytes = 0;
    std::map<std::string, std::vector<double>> stats;
};

struct ConfigResult {
    std::vector<std::string> values;
    std::vector<double> frameMs, gpuMs;
    std::map<Processor*, ProcessorTimes> perProcessor;
    std::vector<std::pair<std::string, std::string>> processors;  // name, type in file order
    std::vector<Processor*> order;
    double samples = std::nan("");
    double samplesPerSecond = std::nan("");
    std::int64_t gpuBytes = 0;
    std::int64_t volumeBytes = 0;  // the volumes on the network's outports, each once
    std::string error;
    std::vector<std::string> warnings;  // ProcessContext::warnings of its frames, each once
};

/// Bytes of the distinct volumes on the network's outports (host copies; the GPU holds the
/// same bytes per volume texture): the loaded ones, and any a processor derives.
std::int64_t volumeBytesOf(const Network& net) {
    std::set<const Volume*> seen;
    std::int64_t bytes = 0;
    for (auto& p : net.processors())
        for (auto* out : p->outports())
            if (auto* v = dynamic_cast<Outport<Volume>*>(out))
                if (auto data = v->data(); data && seen.insert(data.get()).second)
                    bytes += static_cast<std::int64_t>(data->byteSize());
    return bytes;
}

std::string ms(double v) {
    if (!std::isfinite(v)) return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

}  // namespace

int benchCommand(Args& args) {
    std::string networkPath;
    std::optional<glm::ivec2> size;
    int frames = 10, warmup = 2;
    double orbit = 0.0, lightOrbit = 0.0;
    std::vector<Vary> varies;
    std::vector<std::string> sets;
    bool countSamples = false, json = false;
    fs::path outFile;
    GLBackend backend = GLBackend::OSMesa;
    std::vector<fs::path> pluginDirs;

    while (!args.done()) {
        if (args.toggle("--help") || args.toggle("-h")) {
            std::cout << kBenchHelp;
            return 0;
        } else if (args.flag("--size")) size = parseSize(args.value("--size"));
        else if (args.flag("--frames")) frames = parsePositiveInt(args.value("--frames"), "--frames", kMaxFrames);
        else if (args.flag("--warmup")) {
            std::string v = args.value("--warmup");
            warmup = v == "0" ? 0 : parsePositiveInt(v, "--warmup", kMaxFrames);
        } else if (args.flag("--orbit")) orbit = parseNumber(args.value("--orbit"), "--orbit");
        else if (args.flag("--light-orbit")) lightOrbit = parseNumber(args.value("--light-orbit"), "--light-orbit");
        else if (args.flag("--vary")) varies.push_back(parseVaryOption(args.value("--vary")));
        else if (args.flag("--set")) sets.push_back(args.value("--set"));
        else if (args.toggle("--count-samples")) countSamples = true;
        else if (args.flag("--gl")) backend = parseGLOption(args.value("--gl"));
        else if (args.toggle("--json")) json = true;
        else if (args.flag("--out")) {
            outFile = args.value("--out");
            if (outFile.empty()) throw UsageError("--out needs a file name");
        } else if (args.flag("--plugin-dir")) pluginDirs.emplace_back(args.value("--plugin-dir"));
        else if (args.peek().rfind("-", 0) == 0 && args.peek() != "-") args.unknown();
        else if (networkPath.empty()) networkPath = args.positional();
        else args.unknown();
    }
    if (networkPath.empty()) throw UsageError("missing NETWORK");

    Runtime rt;
    rt.loadPlugins(pluginDirs);
    auto prepare = [&]() {
        auto net = loadNetwork(networkPath, rt.registry);
        for (auto& s : sets) {
            try {
                applySetting(*net, s);
            } catch (const Error& e) {
                throw UsageError(std::string("--set ") + e.what());
            }
        }
        if (countSamples)
            for (auto& p : net->processors())
                if (Property* c = p->property("countSamples")) c->fromString("true");
        if (size) net->setImageSize(*size);
        return net;
    };

    // Every property and value is checked before anything is timed.
    auto base = prepare();
    for (auto& v : varies) checkVary(*base, v);
    long long combos = 1;
    for (auto& v : varies) {
        combos *= static_cast<long long>(v.values.size());
        if (combos > kMaxConfigs)
            throw UsageError("more than " + std::to_string(kMaxConfigs) + " configurations");
    }
    auto problems = base->validate();
    if (!problems.empty()) {
        for (auto& p : problems)
            std::cerr << networkPath << ":" << (p.processor ? p.processor->sourceLine() : 0) << ": "
                      << p.message << "\n";
        return 1;
    }
    const glm::ivec2 imageSize = base->imageSize();
    base.reset();

    rt.startGL(backend);
    // Every configuration is set up and warmed up first; then the timed frames go round the
    // configurations in turn, so that load from elsewhere on the machine falls on all of
    // them alike and their ratios hold.
    struct Live {
        std::unique_ptr<Network> net;
        std::unique_ptr<Evaluator> ev;
        FramePlan plan;
        glm::vec3 lightAxis{0.0f, 0.0f, 1.0f};
    };
    std::vector<ConfigResult> results(static_cast<std::size_t>(combos));
    std::vector<Live> live(static_cast<std::size_t>(combos));
    std::vector<std::size_t> idx(varies.size(), 0);
    auto step = [&](std::size_t c, bool timed) {
        ConfigResult& r = results[c];
        Live& l = live[c];
        if (!r.error.empty()) return;
        if (orbit != 0.0) orbitCameras(*l.net, float(orbit));
        else for (auto* p : l.plan.moving) p->invalidate(InvalidationLevel::InvalidResult);
        if (lightOrbit != 0.0) orbitLights(*l.net, float(lightOrbit), l.lightAxis);
        EvaluationReport rep = l.ev->evaluate(l.plan.targets);
        for (auto& e : rep.warnings) appendUnique(r.warnings, e);
        if (!rep.ok()) {
            r.error = rep.errors.front();
            return;
        }
        if (!timed) return;
        r.frameMs.push_back(rep.wallMs);
        for (auto& run : rep.runs) {
            ProcessorTimes& t = r.perProcessor[run.processor];
            t.gpuBytes = run.gpuBytes;
            if (!run.ran) continue;
            ++t.runs;
            t.cpu.push_back(run.cpuMs);
            if (std::isfinite(run.gpuMs)) t.gpu.push_back(run.gpuMs);
            for (auto& [k, v] : run.stats) t.stats[k].push_back(v);
        }
        if (auto gpu = rep.gpuMs()) r.gpuMs.push_back(*gpu);
    };
    for (std::size_t c = 0; c < results.size(); ++c) {
        ConfigResult& r = results[c];
        Live& l = live[c];
        for (std::size_t k = 0; k < varies.size(); ++k) r.values.push_back(varies[k].values[idx[k]]);
        for (std::size_t k = varies.size(); k-- > 0;) {
            if (++idx[k] < varies[k].values.size()) break;
            idx[k] = 0;
        }
        l.net = prepare();
        for (std::size_t k = 0; k < varies.size(); ++k) l.net->findProperty(varies[k].path).fromString(r.values[k]);
        for (auto& p : l.net->processors()) {
            r.processors.emplace_back(p->name(), p->info().type);
            r.order.push_back(p.get());
        }
        l.ev = std::make_unique<Evaluator>(*l.net, rt.gl.get(), rt.shaders.get());
        l.plan = planFrames(*l.net, *l.ev);
        l.lightAxis = firstCameraUp(*l.net);
        // The first evaluation runs everything the frames need (sources, caches).
        EvaluationReport first = l.ev->evaluate(l.plan.targets);
        for (auto& e : first.warnings) appendUnique(r.warnings, e);
        if (!first.ok()) r.error = first.errors.front();
        r.volumeBytes = volumeBytesOf(*l.net);
        for (int f = 0; f < warmup; ++f) step(c, false);
    }
    for (int f = 0; f < frames; ++f) {
        for (std::size_t c = 0; c < results.size(); ++c) step(c, true);
        if (!json) std::fprintf(stderr, "bench: frame %d/%d\n", f + 1, frames);
    }
    for (auto& r : results) {
        // Samples per second of the GPU time of the processors that count them.
        double samples = 0.0, samplesMs = 0.0;
        bool counted = false;
        for (auto& [p, t] : r.perProcessor) {
            r.gpuBytes += t.gpuBytes;
            auto s = t.stats.find("samples");
            if (s == t.stats.end()) continue;
            counted = true;
            samples += median(s->second);
            double tm = median(t.gpu);
            samplesMs += std::isfinite(tm) ? tm : median(t.cpu);
        }
        if (counted) {
            r.samples = samples;
            if (samplesMs > 0.0) r.samplesPerSecond = samples / (samplesMs * 1e-3);
        }
    }

    JsonWriter w;
    w.beginObject();
    w.key("network").value(fs::absolute(networkPath).string());
    w.key("gl").value(std::string(glBackendName(backend)));
    w.key("renderer").value(rt.gl->renderer());
    w.key("size").beginArray().value(imageSize.x).value(imageSize.y).endArray();
    w.key("frames").value(frames);
    w.key("warmup").value(warmup);
    w.key("orbit_deg").value(orbit);
    w.key("light_orbit_deg").value(lightOrbit);
    w.key("configs").beginArray();
    for (auto& r : results) {
        w.beginObject();
        w.key("values").beginObject();
        for (std::size_t k = 0; k < varies.size(); ++k) w.key(varies[k].path).value(r.values[k]);
        w.endObject();
        w.key("frame_ms_median").value(median(r.frameMs));
        w.key("frame_ms_p10").value(quantile(r.frameMs, 0.1));
        w.key("frame_ms_p90").value(quantile(r.frameMs, 0.9));
        w.key("gpu_ms_median").value(median(r.gpuMs));
        w.key("samples").value(r.samples);
        w.key("samples_per_s").value(r.samplesPerSecond);
        w.key("gpu_bytes").value(static_cast<long long>(r.gpuBytes));
        w.key("volume_bytes").value(static_cast<long long>(r.volumeBytes));
        w.key("processors").beginArray();
        for (std::size_t i = 0; i < r.order.size(); ++i) {
            ProcessorTimes& t = r.perProcessor[r.order[i]];
            w.beginObject();
            w.key("name").value(r.processors[i].first);
            w.key("type").value(r.processors[i].second);
            w.key("runs").value(t.runs);
            w.key("cpu_ms").value(median(t.cpu));
            w.key("gpu_ms").value(median(t.gpu));
            w.key("gpu_bytes").value(static_cast<long long>(t.gpuBytes));
            if (!t.stats.empty()) {
                w.key("stats").beginObject();
                for (auto& [k, v] : t.stats) w.key(k).value(median(v));
                w.endObject();
            }
            w.endObject();
        }
        w.endArray();
        w.key("warnings").beginArray();
        for (auto& e : r.warnings) w.value(e);
        w.endArray();
        if (!r.error.empty()) w.key("error").value(r.error);
        w.endObject();
    }
    w.endArray();
    w.endObject();
    if (!outFile.empty()) writeFileAtomic(outFile, w.str() + "\n");

    bool failed = false;
    for (auto& r : results) failed = failed || !r.error.empty();
    if (json) {
        std::cout << w.str() << "\n";
    } else {
        std::printf("%s, %dx%d, %d frames after %d warm-up, %s\n", networkPath.c_str(), imageSize.x,
                    imageSize.y, frames, warmup, rt.gl->renderer().c_str());
        for (auto& r : results) {
            std::string label;
            for (std::size_t k = 0; k < varies.size(); ++k)
                label += (label.empty() ? "" : ", ") + varies[k].path + "=" + r.values[k];
            if (!label.empty()) std::printf("\n[%s]\n", label.c_str());
            std::fflush(stdout);  // next to its configuration's heading where both go to one pipe
            for (auto& e : r.warnings) std::fprintf(stderr, "lucent bench: warning: %s\n", e.c_str());
            if (!r.error.empty()) {
                std::printf("  error: %s\n", r.error.c_str());
                continue;
            }
            std::printf("  frame %s ms median (p10 %s, p90 %s), GPU %s ms, GPU memory %.1f MiB",
                        ms(median(r.frameMs)).c_str(), ms(quantile(r.frameMs, 0.1)).c_str(),
                        ms(quantile(r.frameMs, 0.9)).c_str(), ms(median(r.gpuMs)).c_str(),
                        double(r.gpuBytes) / 1048576.0);
            if (r.volumeBytes > 0)
                std::printf(" (%.2fx the volumes' %.1f MiB)", double(r.gpuBytes) / double(r.volumeBytes),
                            double(r.volumeBytes) / 1048576.0);
            if (std::isfinite(r.samplesPerSecond))
                std::printf(", %.1f M samples/s", r.samplesPerSecond / 1e6);
            std::printf("\n  %-18s %-20s %5s %10s %10s %10s\n", "processor", "type", "runs",
                        "cpu_ms", "gpu_ms", "gpu_MiB");
            for (std::size_t i = 0; i < r.order.size(); ++i) {
                ProcessorTimes& t = r.perProcessor[r.order[i]];
                std::printf("  %-18s %-20s %5d %10s %10s %10.1f\n", r.processors[i].first.c_str(),
                            r.processors[i].second.c_str(), t.runs, ms(median(t.cpu)).c_str(),
                            ms(median(t.gpu)).c_str(), double(t.gpuBytes) / 1048576.0);
            }
        }
    }
    for (auto& r : results)
        if (!r.error.empty()) std::cerr << "lucent bench: error: " << r.error << "\n";
    return failed ? 1 : 0;
}

}  // namespace lucent::cli
