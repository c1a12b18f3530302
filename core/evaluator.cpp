#include "core/evaluator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include <GL/glew.h>

#include "core/error.h"
#include "core/gl/glcontext.h"
#include "core/gl/gltexture.h"

namespace lucent {

const ProcessorRun* EvaluationReport::find(const std::string& name) const {
    for (auto& r : runs)
        if (r.processor && r.processor->name() == name) return &r;
    return nullptr;
}

std::optional<double> EvaluationReport::gpuMs() const {
    std::optional<double> sum;
    for (auto& r : runs)
        if (r.ran && std::isfinite(r.gpuMs)) sum = sum.value_or(0.0) + r.gpuMs;
    return sum;
}

std::vector<std::string> EvaluationReport::ranNames() const {
    std::vector<std::string> out;
    for (auto& r : runs)
        if (r.ran) out.push_back(r.processor->name());
    return out;
}

Evaluator::Evaluator(Network& network, GLContext* gl, ShaderManager* shaders)
    : network_(network), gl_(gl), shaders_(shaders), gpuTiming_(gl != nullptr) {
    network_.addObserver(this);
}

Evaluator::~Evaluator() {
    network_.removeObserver(this);
    for (auto& p : network_.processors()) {
        if (p->isInitialized()) {
            try {
                p->deinitialize();
            } catch (...) {
                // Destruction must not throw; the resources are released by RAII regardless.
            }
            p->setInitialized(false);
        }
    }
    if (query_ && gl_) glDeleteQueries(1, &query_);
}

void Evaluator::processorRemoving(Processor& p) {
    if (p.isInitialized()) {
        try {
            p.deinitialize();
        } catch (...) {
        }
        p.setInitialized(false);
    }
    std::erase_if(gpuBytes_, [&](const Held& h) { return h.p == &p; });
}

std::vector<Processor*> Evaluator::sinks() const {
    std::vector<Processor*> out;
    for (auto& p : network_.processors())
        if (p->isSink()) out.push_back(p.get());
    return out;
}

std::vector<Processor*> Evaluator::schedule(const std::vector<Processor*>& targets) const {
    // Depth-first post-order from the targets over inport connections: sources come first.
    std::vector<Processor*> order;
    std::set<Processor*> done, active;
    std::function<void(Processor*)> visit = [&](Processor* p) {
        if (done.count(p)) return;
        if (active.count(p)) throw Error("the network has a cycle through " + p->label());
        active.insert(p);
        for (auto* in : p->inports())
            if (in->connectedOutport() && p->usesInport(*in)) visit(in->connectedOutport()->processor());
        active.erase(p);
        done.insert(p);
        order.push_back(p);
    };
    for (auto* t : targets) visit(t);
    return order;
}

void Evaluator::setImageScale(double scale) {
    if (!(scale > 0.0 && scale <= 1.0))
        throw ValueError("image scale " + std::to_string(scale) + " is outside (0, 1]");
    if (scale == imageScale_) return;
    const glm::ivec2 before = imageSize();
    imageScale_ = scale;
    if (imageSize() != before) network_.invalidateImageSized();
}

glm::ivec2 Evaluator::imageSize() const {
    const glm::ivec2 full = network_.imageSize();
    if (imageScale_ == 1.0) return full;
    return glm::max(glm::ivec2(glm::round(glm::dvec2(full) * imageScale_)), glm::ivec2(1));
}

std::string Evaluator::activity() const {
    std::lock_guard<std::mutex> lock(activityMutex_);
    return activity_;
}

void Evaluator::setActivity(std::string a) {
    std::lock_guard<std::mutex> lock(activityMutex_);
    activity_ = std::move(a);
}

EvaluationReport Evaluator::evaluate() { return evaluate(sinks()); }

EvaluationReport Evaluator::evaluate(const std::vector<Processor*>& targets) {
    using clock = std::chrono::steady_clock;
    auto t0 = clock::now();
    EvaluationReport report;
    report.evaluation = ++evaluations_;

    std::vector<Processor*> order;
    try {
        order = schedule(targets);
    } catch (const Error& e) {
        report.errors.push_back(e.what());
        return report;
    }
    std::map<Processor*, std::string> failedUpstream;

    if (gl_ && gpuTiming_ && !query_) {
        glGenQueries(1, &query_);
        // llvmpipe returns a garbage duration for the very first timer query of a context:
        // spend it on an empty one.
        GLuint64 ns = 0;
        glBeginQuery(GL_TIME_ELAPSED, query_);
        glEndQuery(GL_TIME_ELAPSED);
        glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
    }

    std::map<Processor*, ProcessorRun> runs;
    for (Processor* p : order) {
        ProcessorRun run;
        run.processor = p;
        run.scheduled = true;

        std::string upstreamFailure;
        for (auto* in : p->inports()) {
            if (!in->connectedOutport() || !p->usesInport(*in)) continue;
            auto it = failedUpstream.find(in->connectedOutport()->processor());
            if (it != failedUpstream.end()) upstreamFailure = it->second;
        }
        if (!upstreamFailure.empty()) {
            run.note = "upstream failed: " + upstreamFailure;
            failedUpstream[p] = upstreamFailure;
            runs[p] = run;
            continue;
        }

        bool inputsChanged = false;
        for (auto* in : p->inports())
            if (p->usesInport(*in) && in->hasChanged()) inputsChanged = true;
        if (p->isValid() && !inputsChanged) {
            run.note = "valid";
            runs[p] = run;
            continue;
        }
        if (!p->isReady()) {
            run.note = "inputs not ready";
            // New (empty) data: what consumed the old output must see the change.
            for (auto* out : p->outports()) {
                out->clearData();
                out->bumpGeneration();
            }
            runs[p] = run;
            continue;
        }

        ProcessContext ctx;
        ctx.gl = gl_;
        ctx.shaders = shaders_;
        ctx.imageSize = imageSize();
        ctx.level = maxLevel(p->invalidationLevel(), InvalidationLevel::InvalidResult);
        ctx.evaluation = report.evaluation;
        if (progress_) ctx.progress = [this, p](double f) { progress_(*p, f); };
        if (gl_) {
            gl_->setActiveLabel(p->label());
            gl_->checkErrors();  // errors left by others must not be blamed on p
        }

        const char* phase = "initialize";
        std::int64_t bytesBefore = gpuBytesAllocated();
        try {
            if (!p->isInitialized()) {
                setActivity(p->label() + " was in initialize");
                p->initialize(ctx);
                p->setInitialized(true);
            }
            phase = "process";
            setActivity(p->label() + " was in process");
            auto start = clock::now();
            if (query_) glBeginQuery(GL_TIME_ELAPSED, query_);
            p->process(ctx);
            if (query_) {
                glEndQuery(GL_TIME_ELAPSED);
                GLuint64 ns = 0;
                glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
                run.gpuMs = double(ns) * 1e-6;
            }
            if (gl_) glFinish();
            run.cpuMs = std::chrono::duration<double, std::milli>(clock::now() - start).count();
            // The GL work lies inside the wall-clock span; llvmpipe sometimes answers a
            // context's first queries with garbage: report those as unknown (NaN).
            if (query_ && run.gpuMs > run.cpuMs + 1.0) run.gpuMs = std::nan("");
            if (gl_) {
                std::string err = gl_->checkErrors();
                std::string dbg = gl_->takeDebugMessages();
                if (!err.empty()) report.errors.push_back(err);  // names the processor already
                if (!dbg.empty()) report.errors.push_back(dbg);  // each message names the processor
            }
            run.ran = true;
            run.stats = std::move(ctx.stats);
            for (const std::string& w : ctx.warnings) report.warnings.push_back(p->label() + ": " + w);
            p->setValid();
            for (auto* in : p->inports()) in->markConsumed();
            if (ctx.outputsChanged)
                for (auto* out : p->outports()) out->bumpGeneration();
            report.outputs.insert(report.outputs.end(), ctx.writtenFiles.begin(),
                                  ctx.writtenFiles.end());
        } catch (...) {
            std::string what = "unknown exception";
            try {
                throw;
            } catch (const std::exception& e) {
                what = e.what();
            } catch (...) {
            }
            if (query_) {
                GLint active = 0;
                glGetQueryiv(GL_TIME_ELAPSED, GL_CURRENT_QUERY, &active);
                if (active) glEndQuery(GL_TIME_ELAPSED);
            }
            run.failed = true;
            run.note = std::string("failed in ") + phase + ": " + what;
            report.errors.push_back(p->label() + " failed in " + phase + ": " + what);
            failedUpstream[p] = p->name();
            for (auto* out : p->outports()) {
                out->clearData();
                out->bumpGeneration();
            }
            if (gl_) {
                gl_->checkErrors();
                gl_->takeDebugMessages();
            }
        }
        if (gl_) gl_->setActiveLabel({});
        setActivity({});

        std::int64_t delta = gpuBytesAllocated() - bytesBefore;
        auto held = std::find_if(gpuBytes_.begin(), gpuBytes_.end(),
                                 [&](const Held& h) { return h.p == p; });
        if (held == gpuBytes_.end()) gpuBytes_.push_back({p, delta});
        else held->bytes += delta;
        runs[p] = run;
    }

    for (auto& up : network_.processors()) {
        Processor* p = up.get();
        auto it = runs.find(p);
        ProcessorRun run;
        if (it != runs.end()) run = it->second;
        else {
            run.processor = p;
            run.note = "pruned";
        }
        for (auto& h : gpuBytes_)
            if (h.p == p) run.gpuBytes = std::max<std::int64_t>(0, h.bytes);
        report.runs.push_back(run);
    }
    // Present scheduled processors in execution order, then the pruned ones.
    std::stable_sort(report.runs.begin(), report.runs.end(),
                     [&](const ProcessorRun& a, const ProcessorRun& b) {
                         auto ia = std::find(order.begin(), order.end(), a.processor);
                         auto ib = std::find(order.begin(), order.end(), b.processor);
                         return ia < ib;
                     });
    report.wallMs = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
    return report;
}

}  // namespace lucent
