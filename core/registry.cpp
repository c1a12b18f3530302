#include "core/registry.h"

#include <algorithm>

#include "core/error.h"
#include "core/strutil.h"

namespace lucent {

void ProcessorRegistry::add(ProcessorFactory f) {
    if (f.info.type.empty()) throw Error("a processor type needs a name");
    if (auto* old = find(f.info.type))
        throw Error("processor type '" + f.info.type + "' from " + f.origin +
                    " is already registered by " + old->origin);
    if (f.origin.empty() || f.origin == "builtin") f.origin = defaultOrigin_;
    factories_.push_back(std::move(f));
}

bool ProcessorRegistry::has(const std::string& type) const { return find(type) != nullptr; }

const ProcessorFactory* ProcessorRegistry::find(const std::string& type) const {
    for (auto& f : factories_)
        if (f.info.type == type) return &f;
    return nullptr;
}

std::unique_ptr<Processor> ProcessorRegistry::create(const std::string& type) const {
    const ProcessorFactory* f = find(type);
    if (!f) {
        std::vector<std::string> names;
        for (auto* e : entries()) names.push_back(e->info.type);
        throw Error("unknown processor type '" + type + "' (known: " + join(names, ", ") + ")");
    }
    return f->create();
}

std::vector<const ProcessorFactory*> ProcessorRegistry::entries() const {
    std::vector<const ProcessorFactory*> out;
    for (auto& f : factories_) out.push_back(&f);
    std::sort(out.begin(), out.end(), [](auto* a, auto* b) {
        return std::tie(a->info.category, a->info.type) < std::tie(b->info.category, b->info.type);
    });
    return out;
}

}  // namespace lucent
