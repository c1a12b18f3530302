#include "core/processor.h"

#include <filesystem>
#include <system_error>

#include "core/error.h"
#include "core/network.h"
#include "core/properties.h"

namespace lucent {

const char* invalidationLevelName(InvalidationLevel l) {
    switch (l) {
        case InvalidationLevel::Valid: return "valid";
        case InvalidationLevel::InvalidResult: return "result";
        case InvalidationLevel::InvalidParameters: return "parameters";
        case InvalidationLevel::InvalidProgram: return "program";
        case InvalidationLevel::InvalidPorts: return "ports";
    }
    return "?";
}

Port::Port(std::string name, std::string description)
    : name_(std::move(name)), description_(std::move(description)) {}

std::string Port::path() const {
    return (processor_ ? processor_->name() : std::string("?")) + "." + name_;
}

bool InportBase::accepts(const OutportBase& out) const {
    return std::string(dataTypeName()) == out.dataTypeName();
}

Processor::Processor() = default;
Processor::~Processor() = default;

std::string Processor::label() const { return "'" + name_ + "' (" + info().type + ")"; }

InportBase* Processor::inport(const std::string& name) const {
    for (auto* p : inports_)
        if (p->name() == name) return p;
    return nullptr;
}

OutportBase* Processor::outport(const std::string& name) const {
    for (auto* p : outports_)
        if (p->name() == name) return p;
    return nullptr;
}

Port* Processor::port(const std::string& name) const {
    if (auto* p = inport(name)) return p;
    return outport(name);
}

std::string inputFileProblem(const FileProperty& f) {
    if (f.get().empty()) return {};
    const std::filesystem::path path = f.resolved();
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status))
        return "property '" + f.id() + "': file '" + path.string() + "' does not exist";
    if (!std::filesystem::is_regular_file(status))
        return "property '" + f.id() + "': '" + path.string() + "' is not a regular file";
    return {};
}

std::vector<std::string> Processor::inputFileProblems() const {
    std::vector<std::string> problems;
    for (Property* p : properties_)
        if (auto* f = dynamic_cast<const FileProperty*>(p); f && f->mode() == FileProperty::Mode::Open)
            if (auto m = inputFileProblem(*f); !m.empty()) problems.push_back(std::move(m));
    return problems;
}

Property* Processor::property(const std::string& id) const {
    for (auto* p : properties_)
        if (p->id() == id) return p;
    return nullptr;
}

bool Processor::isReady() const {
    for (auto* in : inports_)
        if (!in->isOptional() && !in->hasData()) return false;
    return true;
}

void Processor::invalidate(InvalidationLevel level) {
    auto before = level_;
    level_ = maxLevel(level_, level);
    if (network_ && level_ != before) network_->onInvalidated(*this);
}

void Processor::addPort(InportBase& p) {
    if (port(p.name())) throw Error("duplicate port name '" + p.name() + "'");
    p.processor_ = this;
    inports_.push_back(&p);
}

void Processor::addPort(OutportBase& p) {
    if (port(p.name())) throw Error("duplicate port name '" + p.name() + "'");
    p.processor_ = this;
    outports_.push_back(&p);
}

void Processor::addProperty(Property& p) {
    if (property(p.id())) throw Error("duplicate property id '" + p.id() + "'");
    p.processor_ = this;
    properties_.push_back(&p);
}

void Processor::propertyChanged(Property& p) {
    invalidate(p.invalidationLevel());
    if (network_) network_->onPropertyChanged(p);
}

}  // namespace lucent
