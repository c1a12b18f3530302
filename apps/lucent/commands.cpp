#include <algorithm>
#include <mutex>
#include <optional>
#include <cmath>
#include <map>
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "apps/lucent/cli.h"
#include "apps/lucent/frames.h"
#include "core/error.h"
#include "core/evaluator.h"
#include "core/io/volumeio.h"
#include "core/json.h"
#include "core/memorybudget.h"
#include "core/networkxml.h"
#include "core/properties.h"
#include "core/setspec.h"
#include "core/strutil.h"
#include "core/watchdog.h"

namespace lucent::cli {

namespace {

/// The median, 0 without values: what `run --json` has always written for processors that
/// did not run (frames.h's median gives NaN, which bench and sweep write as null).
double medianOrZero(std::vector<double> v) { return v.empty() ? 0.0 : median(std::move(v)); }

std::string fixed(double v, int digits = 2) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

/// Applies "--set processor.property=value" (or --then-set's: `flag` names it in errors).
void applySet(Network& net, const std::string& spec, const std::string& flag = "--set") {
    try {
        applySetting(net, spec);
    } catch (const SettingSyntaxError& e) {
        throw UsageError(flag + " " + e.what());
    } catch (const Error& e) {
        throw UsageError(flag + ": " + e.what());
    }
}


const char* kRunHelp =
    "usage: lucent run NETWORK [options]\n"
    "\n"
    "Evaluates NETWORK headless; every sink (ImageWriter, ...) that the network feeds runs.\n"
    "\n"
    "options:\n"
    "  --set PROC.PROP=VALUE  set a property before running (repeatable)\n"
    "  --then-set PROC.PROP=VALUE  set a property before the second frame (repeatable; needs\n"
    "                         --frames 2 or more): the runs per processor then show what the\n"
    "                         change re-ran, e.g. a transfer-function edit\n"
    "  --output DIR           folder for writers' relative paths (created; default: .)\n"
    "  --size WxH             image size (default: the network's, else 512x512)\n"
    "  --gl osmesa|egl        headless GL backend (default: osmesa)\n"
    "  --frames N             evaluate N times and report the median frame time (default 1)\n"
    "  --orbit DEGREES        turn the cameras by this angle before each frame after the first\n"
    "  --timing               print per-processor CPU and GPU times\n"
    "  --json                 print one JSON object: outputs, processors (name, type, runs,\n"
    "                         cpu_ms, gpu_ms, gpu_bytes, stats), frame_ms_median, frames,\n"
    "                         memory_budget_bytes, gpu_memory_budget_bytes, errors, warnings\n"
    "                         (times and stats are medians over the runs)\n"
    "  --plugin-dir DIR       also load plugins from DIR (repeatable)\n"
    "  --memory-budget SIZE   host memory for volumes, e.g. 512M or 2G (default: half of\n"
    "                         physical memory, or $LUCENT_MEMORY_BUDGET); larger volumes are\n"
    "                         refused before they are read\n"
    "  --gpu-memory-budget SIZE  GPU memory for textures and render targets (default: what the\n"
    "                         driver reports, else as --memory-budget, or $LUCENT_GPU_MEMORY_BUDGET)\n"
    "  --timeout SECONDS      give up after this long: print what was running and exit 1\n"
    "                         (GL work cannot be interrupted, so the process ends at once)\n";

/// --memory-budget / --gpu-memory-budget values.
std::uint64_t parseBudget(const std::string& s, const std::string& flag) {
    try {
        return parseMemorySize(s, flag);
    } catch (const ValueError& e) {
        throw UsageError(e.what());
    }
}

/// --timeout: positive seconds, at most a week.
double parseTimeout(const std::string& s) {
    double t = parseNumber(s, "--timeout");
    if (!(t > 0.0) || t > 604800.0)
        throw UsageError("--timeout: " + s + " is out of range (0, 604800] seconds");
    return t;
}

}  // namespace

int runCommand(Args& args) {
    std::string networkPath;
    std::vector<std::string> sets;
    std::vector<std::string> thenSets;  // applied before the second frame
    std::filesystem::path outputDir;
    std::optional<glm::ivec2> size;
    GLBackend backend = GLBackend::OSMesa;
    int frames = 1;
    double orbit = 0.0;
    bool timing = false, json = false;
    double timeout = 0.0;
    std::vector<std::filesystem::path> pluginDirs;

    while (!args.done()) {
        if (args.toggle("--help") || args.toggle("-h")) {
            std::cout << kRunHelp;
            return 0;
        } else if (args.flag("--set")) sets.push_back(args.value("--set"));
        else if (args.flag("--then-set")) thenSets.push_back(args.value("--then-set"));
        else if (args.flag("--output")) outputDir = args.value("--output");
        else if (args.flag("--size")) size = parseSize(args.value("--size"));
        else if (args.flag("--gl")) backend = parseGLOption(args.value("--gl"));
        else if (args.flag("--frames")) frames = parsePositiveInt(args.value("--frames"), "--frames", 100000);
        else if (args.flag("--orbit")) orbit = parseNumber(args.value("--orbit"), "--orbit");
        else if (args.toggle("--timing")) timing = true;
        else if (args.toggle("--json")) json = true;
        else if (args.flag("--plugin-dir")) pluginDirs.emplace_back(args.value("--plugin-dir"));
        else if (args.flag("--memory-budget"))
            setHostMemoryBudget(parseBudget(args.value("--memory-budget"), "--memory-budget"));
        else if (args.flag("--gpu-memory-budget"))
            setGpuMemoryBudget(parseBudget(args.value("--gpu-memory-budget"), "--gpu-memory-budget"));
        else if (args.flag("--timeout")) timeout = parseTimeout(args.value("--timeout"));
        else if (args.peek().rfind("-", 0) == 0 && args.peek() != "-") args.unknown();
        else if (networkPath.empty()) networkPath = args.positional();
        else args.unknown();
    }
    if (networkPath.empty()) throw UsageError("missing NETWORK");
    // A malformed LUCENT_MEMORY_BUDGET is a usage error too, reported before any work.
    try {
        (void)hostMemoryBudget();
        (void)gpuMemoryBudget();
    } catch (const ValueError& e) {
        throw UsageError(e.what());
    }

    // The watchdog covers everything from here on: loading, GL start-up, every frame.
    std::mutex runningMutex;  // guards `running` against the evaluator's destruction
    Evaluator* running = nullptr;
    bool evaluated = false;
    std::optional<Watchdog> watchdog;
    if (timeout > 0.0)
        watchdog.emplace(timeout, [&]() -> std::string {
            std::lock_guard<std::mutex> lock(runningMutex);
            if (!running)
                return evaluated ? "finishing (no processor was running)"
                                 : "loading the network (no processor was running)";
            std::string a = running->activity();
            return a.empty() ? "no processor was running (between processors or frames)" : a;
        }, "lucent run");

    Runtime rt;
    rt.loadPlugins(pluginDirs);
    auto net = loadNetwork(networkPath, rt.registry);
    for (auto& s : sets) applySet(*net, s);
    if (!thenSets.empty() && frames < 2)
        throw UsageError("--then-set applies before the second frame: it needs --frames 2 or more");
    // Checked now, so that a mistake stops the run before anything is rendered: each value is
    // set and the old one put back.
    for (auto& s : thenSets) {
        auto eq = s.find('=');
        std::string old;
        try {
            if (eq != std::string::npos) old = net->findProperty(s.substr(0, eq)).toString();
        } catch (const Error&) {
        }
        applySet(*net, s, "--then-set");
        net->findProperty(s.substr(0, eq)).fromString(old);
    }
    if (size) net->setImageSize(*size);
    if (!outputDir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(outputDir, ec);
        if (ec) throw Error("--output: cannot create folder '" + outputDir.string() + "': " + ec.message());
        net->setOutputDirectory(std::filesystem::absolute(outputDir));
    }
    auto problems = net->validate();
    if (!problems.empty()) {
        for (auto& p : problems)
            std::cerr << networkPath << ":" << (p.processor ? p.processor->sourceLine() : 0)
                      << ": " << p.message << "\n";
        return 1;
    }

    rt.startGL(backend);
    Evaluator evaluator(*net, rt.gl.get(), rt.shaders.get());
    struct Running {  // published to the watchdog for the evaluator's lifetime
        std::mutex& m;
        Evaluator*& r;
        bool& done;
        Running(std::mutex& m_, Evaluator*& r_, bool& d_, Evaluator* e) : m(m_), r(r_), done(d_) {
            std::lock_guard<std::mutex> lock(m);
            r = e;
        }
        ~Running() {
            std::lock_guard<std::mutex> lock(m);
            r = nullptr;
            done = true;
        }
    } published(runningMutex, running, evaluated, &evaluator);
    if (evaluator.sinks().empty())
        std::cerr << "lucent run: warning: the network has no sink; nothing will run\n";
    // Long preprocessing (LocalHistograms) reports its progress: a bar on a terminal only.
    if (::isatty(STDERR_FILENO))
        evaluator.setProgressCallback([](const Processor& p, double fraction) {
            constexpr int width = 30;
            fraction = std::clamp(fraction, 0.0, 1.0);
            std::string bar(std::size_t(fraction * width + 0.5), '#');
            bar.resize(width, ' ');
            std::fprintf(stderr, "\r%s [%s] %3d%%%s", p.name().c_str(), bar.c_str(),
                         int(fraction * 100.0 + 0.5), fraction >= 1.0 ? "\n" : "");
            std::fflush(stderr);
        });

    struct Stats {
        int runs = 0;
        std::vector<double> cpu, gpu;
        std::int64_t gpuBytes = 0;
        std::map<std::string, std::vector<double>> stats;
    };
    std::map<Processor*, Stats> stats;
    std::vector<double> frameMs;
    std::vector<std::string> errors;
    std::vector<std::string> warnings;
    std::vector<std::string> outputs;
    for (int f = 0; f < frames; ++f) {
        if (f > 0 && orbit != 0.0) orbitCameras(*net, float(orbit));
        if (f == 1)
            for (auto& s : thenSets) applySet(*net, s, "--then-set");
        EvaluationReport rep = evaluator.evaluate();
        frameMs.push_back(rep.wallMs);
        for (auto& e : rep.errors) appendUnique(errors, e);
        for (auto& e : rep.warnings) appendUnique(warnings, e);
        for (auto& o : rep.outputs) appendUnique(outputs, o.string());
        for (auto& r : rep.runs) {
            Stats& s = stats[r.processor];
            s.gpuBytes = r.gpuBytes;
            if (!r.ran) continue;
            ++s.runs;
            s.cpu.push_back(r.cpuMs);
            if (std::isfinite(r.gpuMs)) s.gpu.push_back(r.gpuMs);
            for (auto& [k, v] : r.stats) s.stats[k].push_back(v);
        }
    }

    if (json) {
        JsonWriter w;
        w.beginObject();
        w.key("network").value(std::filesystem::absolute(networkPath).string());
        w.key("gl").value(std::string(glBackendName(backend)));
        w.key("renderer").value(rt.gl->renderer());
        w.key("size").beginArray().value(net->imageSize().x).value(net->imageSize().y).endArray();
        w.key("frames").value(frames);
        w.key("frame_ms_median").value(medianOrZero(frameMs));
        w.key("memory_budget_bytes").value(static_cast<long long>(hostMemoryBudget()));
        w.key("gpu_memory_budget_bytes").value(static_cast<long long>(gpuMemoryBudget()));
        w.key("outputs").beginArray();
        for (auto& o : outputs) w.value(o);
        w.endArray();
        w.key("processors").beginArray();
        for (auto& p : net->processors()) {
            Stats& s = stats[p.get()];
            w.beginObject();
            w.key("name").value(p->name());
            w.key("type").value(p->info().type);
            w.key("runs").value(s.runs);
            w.key("cpu_ms").value(medianOrZero(s.cpu));
            w.key("gpu_ms").value(medianOrZero(s.gpu));
            w.key("gpu_bytes").value(static_cast<long long>(s.gpuBytes));
            if (!s.stats.empty()) {
                w.key("stats").beginObject();
                for (auto& [k, v] : s.stats) w.key(k).value(medianOrZero(v));
                w.endObject();
            }
            w.endObject();
        }
        w.endArray();
        w.key("errors").beginArray();
        for (auto& e : errors) w.value(e);
        w.endArray();
        w.key("warnings").beginArray();
        for (auto& e : warnings) w.value(e);
        w.endArray();
        w.endObject();
        std::cout << w.str() << "\n";
    } else {
        for (auto& o : outputs) std::cout << "wrote " << o << "\n";
        if (timing || frames > 1) {
            std::printf("%-20s %-18s %5s %10s %10s\n", "processor", "type", "runs", "cpu_ms",
                        "gpu_ms");
            for (auto& p : net->processors()) {
                Stats& s = stats[p.get()];
                std::printf("%-20s %-18s %5d %10s %10s", p->name().c_str(),
                            p->info().type.c_str(), s.runs, fixed(medianOrZero(s.cpu)).c_str(),
                            fixed(medianOrZero(s.gpu)).c_str());
                auto samples = s.stats.find("samples");
                if (samples != s.stats.end() && medianOrZero(s.cpu) > 0.0) {
                    double n = medianOrZero(samples->second);
                    std::printf("  %.0f samples, %.1f M samples/s", n, n / medianOrZero(s.cpu) / 1e3);
                }
                std::printf("\n");
            }
            std::printf("frame median: %s ms over %d frame(s)\n", fixed(medianOrZero(frameMs)).c_str(),
                        frames);
        }
    }
    for (auto& e : warnings) std::cerr << "lucent run: warning: " << e << "\n";
    for (auto& e : errors) std::cerr << "lucent run: error: " << e << "\n";
    return errors.empty() ? 0 : 1;
}

int validateCommand(Args& args) {
    std::string networkPath;
    std::vector<std::filesystem::path> pluginDirs;
    while (!args.done()) {
        if (args.toggle("--help") || args.toggle("-h")) {
            std::cout << "usage: lucent validate NETWORK [--plugin-dir DIR]...\n\n"
                         "Checks a network file: XML, processor types, properties and their\n"
                         "values, connections (types, cycles), links, required inports, and\n"
                         "that the files it reads exist.\n"
                         "Prints each problem as file:line: message. Exit 0 when valid, 1 if not.\n";
            return 0;
        } else if (args.flag("--plugin-dir")) pluginDirs.emplace_back(args.value("--plugin-dir"));
        else if (args.peek().rfind("-", 0) == 0) args.unknown();
        else if (networkPath.empty()) networkPath = args.positional();
        else args.unknown();
    }
    if (networkPath.empty()) throw UsageError("missing NETWORK");
    Runtime rt;
    rt.loadPlugins(pluginDirs);
    std::vector<NetworkIssue> issues;
    auto net = loadNetwork(networkPath, rt.registry, &issues);
    if (net) {
        for (auto& p : net->validate())
            issues.push_back({networkPath, p.processor ? p.processor->sourceLine() : 0, p.message});
        for (auto& p : net->checkInputFiles())
            issues.push_back({networkPath, p.processor ? p.processor->sourceLine() : 0, p.message});
    }
    for (auto& i : issues) std::cerr << i.str() << "\n";
    if (issues.empty()) {
        std::cout << networkPath << ": valid (" << net->processors().size() << " processors, "
                  << net->connections().size() << " connections, " << net->links().size()
                  << " links)\n";
        return 0;
    }
    return 1;
}

int listCommand(Args& args) {
    bool json = false;
    std::vector<std::filesystem::path> pluginDirs;
    while (!args.done()) {
        if (args.toggle("--help") || args.toggle("-h")) {
            std::cout << "usage: lucent list [--json] [--plugin-dir DIR]...\n\n"
                         "Lists processor types (built-in and from plugins) with their ports and\n"
                         "properties.\n";
            return 0;
        } else if (args.toggle("--json")) json = true;
        else if (args.flag("--plugin-dir")) pluginDirs.emplace_back(args.value("--plugin-dir"));
        else args.unknown();
    }
    Runtime rt;
    rt.loadPlugins(pluginDirs);
    JsonWriter w;
    if (json) w.beginObject().key("processors").beginArray();
    for (auto* f : rt.registry.entries()) {
        auto p = f->create();
        if (json) {
            w.beginObject();
            w.key("type").value(f->info.type);
            w.key("category").value(f->info.category);
            w.key("description").value(f->info.description);
            w.key("origin").value(f->origin);
            w.key("sink").value(p->isSink());
            auto ports = [&](const char* k, auto& list) {
                w.key(k).beginArray();
                for (auto* port : list) {
                    w.beginObject().key("name").value(port->name());
                    w.key("type").value(port->dataTypeName());
                    w.key("description").value(port->description());
                    if constexpr (std::is_same_v<std::decay_t<decltype(*port)>, InportBase>)
                        w.key("optional").value(port->isOptional());
                    w.endObject();
                }
                w.endArray();
            };
            ports("inports", p->inports());
            ports("outports", p->outports());
            w.key("properties").beginArray();
            for (auto* prop : p->properties()) {
                w.beginObject();
                w.key("id").value(prop->id());
                w.key("type").value(prop->typeName());
                w.key("default").value(prop->toString());
                w.key("constraints").value(prop->constraints());
                w.key("invalidates").value(invalidationLevelName(prop->invalidationLevel()));
                w.key("description").value(prop->description());
                w.endObject();
            }
            w.endArray();
            w.endObject();
        } else {
            std::cout << f->info.type << "  [" << f->info.category << "]  " << f->info.description;
            if (f->origin != "builtin") std::cout << "  (plugin: " << f->origin << ")";
            std::cout << "\n";
            for (auto* in : p->inports())
                std::cout << "    in   " << in->name() << " : " << in->dataTypeName()
                          << (in->isOptional() ? " (optional)" : "") << "\n";
            for (auto* out : p->outports())
                std::cout << "    out  " << out->name() << " : " << out->dataTypeName() << "\n";
            for (auto* prop : p->properties())
                std::cout << "    prop " << prop->id() << " : " << prop->constraints() << " = "
                          << prop->toString() << "\n";
        }
    }
    if (json) {
        w.endArray();
        w.key("plugin_errors").beginArray();
        for (auto& e : rt.pluginErrors) w.value(e);
        w.endArray().endObject();
        std::cout << w.str() << "\n";
    }
    return 0;
}

int infoCommand(Args& args) {
    std::string path;
    bool json = false;
    while (!args.done()) {
        if (args.toggle("--help") || args.toggle("-h")) {
            std::cout << "usage: lucent info VOLUME [--json] [--memory-budget SIZE]\n\n"
                         "Prints dimensions, voxel type, spacing, value range and memory size of a\n"
                         "volume file (.dat, .nrrd, .nhdr, .nii, .nii.gz, .mhd, .mha). A volume larger\n"
                         "than the memory budget (default: half of physical memory, or\n"
                         "$LUCENT_MEMORY_BUDGET) is refused before it is read.\n";
            return 0;
        } else if (args.toggle("--json")) json = true;
        else if (args.flag("--memory-budget"))
            setHostMemoryBudget(parseBudget(args.value("--memory-budget"), "--memory-budget"));
        else if (args.peek().rfind("-", 0) == 0) args.unknown();
        else if (path.empty()) path = args.positional();
        else args.unknown();
    }
    if (path.empty()) throw UsageError("missing VOLUME");
    try {
        (void)hostMemoryBudget();
    } catch (const ValueError& e) {
        throw UsageError(e.what());
    }
    auto v = readVolume(path);
    auto r = v->valueRange();
    if (json) {
        JsonWriter w;
        w.beginObject();
        w.key("file").value(path);
        w.key("dims").beginArray().value(v->dims().x).value(v->dims().y).value(v->dims().z).endArray();
        w.key("type").value(voxelTypeName(v->type()));
        w.key("spacing").beginArray().value(double(v->spacing().x)).value(double(v->spacing().y))
            .value(double(v->spacing().z)).endArray();
        w.key("min").value(r.x).key("max").value(r.y);
        w.key("non_finite").value(static_cast<long long>(v->nonFiniteCount()));
        w.key("bytes").value(static_cast<long long>(v->byteSize()));
        w.endObject();
        std::cout << w.str() << "\n";
        return 0;
    }
    std::cout << "file:     " << path << "\n"
              << "dims:     " << v->dims().x << " x " << v->dims().y << " x " << v->dims().z << "\n"
              << "type:     " << voxelTypeName(v->type()) << "\n"
              << "spacing:  " << formatVec(v->spacing()) << "\n"
              << "range:    " << formatDouble(r.x) << " .. " << formatDouble(r.y) << "\n";
    if (v->nonFiniteCount()) std::cout << "non-finite voxels: " << v->nonFiniteCount() << "\n";
    std::cout << "memory:   " << v->byteSize() << " bytes (" << fixed(v->byteSize() / 1048576.0)
              << " MiB)\n";
    return 0;
}

}  // namespace lucent::cli
