#pragma once
// The processor: a node of the dataflow network. It declares its ports and properties as
// members, registers them in its constructor, and implements process(). It knows nothing of
// the editor or the command line.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/invalidation.h"
#include "core/port.h"
#include "core/property.h"

namespace lucent {

class FileProperty;

class GLContext;
class ShaderManager;
class Network;

struct ProcessorInfo {
    std::string type;         // unique type name used in network files ("Raycaster")
    std::string category;     // palette group ("Data Input", "Rendering", "Data Output", ...)
    std::string description;  // one line
};

/// Everything a processor may use while it runs.
struct ProcessContext {
    GLContext* gl = nullptr;          // null when evaluating without GL (pure CPU networks)
    ShaderManager* shaders = nullptr;
    glm::ivec2 imageSize{512, 512};   // size of the images this evaluation renders
    /// The level the processor had when it was scheduled (>= InvalidProgram: rebuild shaders).
    InvalidationLevel level = InvalidationLevel::InvalidResult;
    std::uint64_t evaluation = 0;     // index of this evaluation, from 1
    /// A processor that finds its result unchanged (same file, same parameters) sets this to
    /// false, so downstream processors are not re-run for it.
    bool outputsChanged = true;
    /// Sinks append every file they wrote; the evaluator reports them.
    std::vector<std::filesystem::path> writtenFiles;
    /// Counters a processor measured while it ran ("samples": volume samples taken, ...);
    /// reported per processor by the evaluator and `lucent run --json`.
    std::map<std::string, double> stats;
    /// What a processor wants its user told although it produced a result (a limit of the
    /// platform that changed it, ...): one sentence each, without the processor's name,
    /// which the evaluator adds. `lucent run` prints them; they are no errors.
    std::vector<std::string> warnings;
    /// Long steps (preprocessing) report their finished fraction in [0,1] here, from the
    /// thread that runs process(); the evaluator forwards it to its progress callback (a
    /// bar in `lucent run`, the editor's status bar). Empty when nobody listens.
    std::function<void(double fraction)> progress;
    void reportProgress(double fraction) const {
        if (progress) progress(fraction);
    }
};

/// Declares the static metadata of a processor class:
///   LUCENT_PROCESSOR(Raycaster, "Raycaster", "Rendering", "Front-to-back direct volume rendering")
#define LUCENT_PROCESSOR(Class, Type, Category, Description)                               \
public:                                                                                    \
    static const ::lucent::ProcessorInfo& staticInfo() {                                   \
        static const ::lucent::ProcessorInfo info{Type, Category, Description};           \
        return info;                                                                       \
    }                                                                                      \
    const ::lucent::ProcessorInfo& info() const override { return staticInfo(); }          \
                                                                                           \
private:

class Processor {
public:
    Processor();
    virtual ~Processor();
    Processor(const Processor&) = delete;
    Processor& operator=(const Processor&) = delete;

    virtual const ProcessorInfo& info() const = 0;
    const std::string& name() const { return name_; }
    /// "name (Type)", used in every message about this processor.
    std::string label() const;

    const std::vector<InportBase*>& inports() const { return inports_; }
    const std::vector<OutportBase*>& outports() const { return outports_; }
    const std::vector<Property*>& properties() const { return properties_; }
    InportBase* inport(const std::string& name) const;
    OutportBase* outport(const std::string& name) const;
    Port* port(const std::string& name) const;
    Property* property(const std::string& id) const;

    /// Sinks are where evaluation starts (writers, canvases). A processor reaching no sink is
    /// neither initialized nor run.
    virtual bool isSink() const { return false; }
    /// True when every required inport has data.
    virtual bool isReady() const;
    /// Whether the current property values read this inport. The evaluator neither runs
    /// what feeds an unused inport (for this processor) nor re-runs this processor when that
    /// data changes: a Raycaster without shadows leaves its shadow-map producer idle. A
    /// property change that makes an inport used must invalidate the processor.
    virtual bool usesInport(const InportBase&) const { return true; }
    /// Whether process() reads ProcessContext::imageSize. A change of the image size (the
    /// network's, or the evaluator's interactive scale) re-runs only these and what their
    /// new data reaches: a volume-side processor (gradients, shadow volume, histograms)
    /// answers false and keeps its result. Default true, the safe answer for a plugin.
    virtual bool usesImageSize() const { return true; }
    /// What a run would find wrong with the files this processor reads, seen without running
    /// it (Network::checkInputFiles, `lucent validate`): by default, each non-empty Open-mode
    /// FileProperty whose file does not exist or is not a regular file. A processor that
    /// reads a file only in some modes (VolumeSource) overrides it.
    virtual std::vector<std::string> inputFileProblems() const;

    /// GL resources. initialize() runs once before the first process(), with a current context.
    virtual void initialize(ProcessContext&) {}
    virtual void deinitialize() {}
    virtual void process(ProcessContext& ctx) = 0;

    InvalidationLevel invalidationLevel() const { return level_; }
    bool isValid() const { return level_ == InvalidationLevel::Valid; }
    /// Raises the level (never lowers it) and tells the network's observers.
    void invalidate(InvalidationLevel level);
    /// Called by the evaluator after a successful process().
    void setValid() { level_ = InvalidationLevel::Valid; }
    bool isInitialized() const { return initialized_; }
    void setInitialized(bool v) { initialized_ = v; }

    Network* network() const { return network_; }
    /// Line of the <Processor> element this processor was loaded from (0 if not from a file),
    /// so problems found later can point at the file.
    int sourceLine() const { return sourceLine_; }
    void setSourceLine(int line) { sourceLine_ = line; }
    /// Editor metadata (node position, ...) kept verbatim on XML round trips, in order.
    std::vector<std::pair<std::string, std::string>>& metaData() { return metaData_; }
    const std::vector<std::pair<std::string, std::string>>& metaData() const { return metaData_; }

protected:
    void addPort(InportBase& p);
    void addPort(OutportBase& p);
    void addProperty(Property& p);

private:
    friend class Network;
    friend class Property;
    void propertyChanged(Property& p);

    std::string name_;
    Network* network_ = nullptr;
    std::vector<InportBase*> inports_;
    std::vector<OutportBase*> outports_;
    std::vector<Property*> properties_;
    InvalidationLevel level_ = InvalidationLevel::InvalidPorts;
    bool initialized_ = false;
    int sourceLine_ = 0;
    std::vector<std::pair<std::string, std::string>> metaData_;
};

/// The problem with an Open-mode file property's file ("" when none, or when it is empty):
/// what Processor::inputFileProblems reports per property.
std::string inputFileProblem(const FileProperty& file);

}  // namespace lucent
