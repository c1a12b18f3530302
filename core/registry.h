#pragma once
// The processor registry: type name -> factory, with where each type came from.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/processor.h"

namespace lucent {

struct ProcessorFactory {
    ProcessorInfo info;
    std::function<std::unique_ptr<Processor>()> create;
    std::string origin;  // "builtin" or the plugin's file path
};

class ProcessorRegistry {
public:
    /// Registers T (which uses LUCENT_PROCESSOR). Throws Error if the type name is taken.
    template <class T> void add(const std::string& origin = "builtin") {
        add({T::staticInfo(), [] { return std::make_unique<T>(); }, origin});
    }
    void add(ProcessorFactory f);
    bool has(const std::string& type) const;
    const ProcessorFactory* find(const std::string& type) const;
    /// Throws Error "unknown processor type 'X'" listing the known types.
    std::unique_ptr<Processor> create(const std::string& type) const;
    /// Sorted by category, then type.
    std::vector<const ProcessorFactory*> entries() const;
    /// Origin given to add<T>() when none is passed (the plugin loader sets the plugin path).
    void setDefaultOrigin(std::string o) { defaultOrigin_ = std::move(o); }
    const std::string& defaultOrigin() const { return defaultOrigin_; }

private:
    std::vector<ProcessorFactory> factories_;
    std::string defaultOrigin_ = "builtin";
};

}  // namespace lucent
