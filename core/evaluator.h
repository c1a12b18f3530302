#pragma once
// The evaluator: schedules the processors that the sinks need in topological order, runs
// only those that are invalid or whose inputs changed, and measures each.
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/network.h"

namespace lucent {

struct ProcessorRun {
    Processor* processor = nullptr;
    bool scheduled = false;  // reaches a sink (else pruned: neither initialized nor run)
    bool ran = false;
    /// Why it did not run: "pruned", "valid", "inputs not ready", "upstream failed: x", or the
    /// error of a failed run.
    std::string note;
    bool failed = false;
    double cpuMs = 0.0;  // wall time of process(), GL finished
    double gpuMs = 0.0;  // GL_TIME_ELAPSED of process(); NaN when the driver gave nonsense
    std::int64_t gpuBytes = 0;  // GPU memory held by resources it allocated so far
    std::map<std::string, double> stats;  // ProcessContext::stats of this run
};

struct EvaluationReport {
    std::uint64_t evaluation = 0;
    std::vector<ProcessorRun> runs;  // every processor of the network, scheduled ones in order
    std::vector<std::string> errors; // one per failure, naming processor and phase
    std::vector<std::string> warnings;  // ProcessContext::warnings, each naming its processor
    std::vector<std::filesystem::path> outputs;  // files written by sinks
    double wallMs = 0.0;
    bool ok() const { return errors.empty(); }
    const ProcessorRun* find(const std::string& name) const;
    std::vector<std::string> ranNames() const;
    /// The GL time of the frame: the sum over the processors that ran and were timed on the
    /// GPU; none when no processor was.
    std::optional<double> gpuMs() const;
};

class Evaluator : public NetworkObserver {
public:
    /// gl and shaders may be null for networks that need no GL.
    Evaluator(Network& network, GLContext* gl, ShaderManager* shaders);
    ~Evaluator() override;

    /// Evaluates what the sinks need (or `targets` when given). Processor exceptions are
    /// caught and reported; the network stays usable.
    EvaluationReport evaluate();
    EvaluationReport evaluate(const std::vector<Processor*>& targets);

    /// Processors the targets need, in topological order (sources first).
    std::vector<Processor*> schedule(const std::vector<Processor*>& targets) const;
    std::vector<Processor*> sinks() const;

    /// Measure GL time with timer queries (default on when a GL context is given).
    void setGpuTiming(bool on) { gpuTiming_ = on; }

    /// Renders at `scale` (0, 1] of the network's image size, without touching the network
    /// (nothing to save): the editor's interactive quality while the camera moves
    /// (core/adaptiveresolution.h). A change re-runs only what depends on the image size.
    void setImageScale(double scale);
    double imageScale() const { return imageScale_; }
    /// The size the next evaluation renders: the network's, scaled, at least 1x1.
    glm::ivec2 imageSize() const;

    /// Hears ProcessContext::reportProgress of every processor while it runs (same thread).
    using ProgressCallback = std::function<void(const Processor&, double fraction)>;
    void setProgressCallback(ProgressCallback cb) { progress_ = std::move(cb); }

    /// What runs right now, e.g. "'rc' (ReferenceRaycaster) was in process", or "" between
    /// processors. Safe to call from any thread (the watchdog of `lucent run --timeout` does).
    std::string activity() const;

    // NetworkObserver
    void processorRemoving(Processor& p) override;

private:
    Network& network_;
    GLContext* gl_;
    ShaderManager* shaders_;
    bool gpuTiming_;
    double imageScale_ = 1.0;
    ProgressCallback progress_;
    std::uint64_t evaluations_ = 0;
    unsigned query_ = 0;
    struct Held {
        Processor* p;
        std::int64_t bytes;
    };
    std::vector<Held> gpuBytes_;
    void setActivity(std::string a);
    mutable std::mutex activityMutex_;
    std::string activity_;
};

}  // namespace lucent
