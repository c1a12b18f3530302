#pragma once
// Typed ports. A processor declares Inport<T>/Outport<T> members and registers them in its
// constructor. Connections are checked by data type name at connect time, so plugins can add
// data types by specializing PortTraits for their own type.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lucent {

class Processor;
class OutportBase;

/// Specialize for every port data type: a unique name and a display color for the editor.
/// template <> struct PortTraits<Volume> { static constexpr const char* name = "Volume";
///                                          static constexpr const char* color = "#4c9be8"; };
template <class T> struct PortTraits;

class Port {
public:
    Port(std::string name, std::string description);
    virtual ~Port() = default;
    Port(const Port&) = delete;
    Port& operator=(const Port&) = delete;

    const std::string& name() const { return name_; }
    const std::string& description() const { return description_; }
    Processor* processor() const { return processor_; }
    /// "processor.port", as written in network files and error messages.
    std::string path() const;
    virtual bool isInport() const = 0;
    virtual const char* dataTypeName() const = 0;
    virtual const char* dataTypeColor() const = 0;

private:
    friend class Processor;
    std::string name_;
    std::string description_;
    Processor* processor_ = nullptr;
};

class InportBase;

class OutportBase : public Port {
public:
    using Port::Port;
    bool isInport() const override { return false; }
    const std::vector<InportBase*>& connections() const { return connections_; }
    virtual bool hasData() const = 0;
    virtual void clearData() = 0;
    /// Incremented whenever the owning processor produced new output; inports compare it with
    /// the generation they last consumed to decide whether their processor must re-run.
    std::uint64_t generation() const { return generation_; }
    void bumpGeneration() { ++generation_; }

private:
    friend class Network;
    std::vector<InportBase*> connections_;
    std::uint64_t generation_ = 0;
};

class InportBase : public Port {
public:
    InportBase(std::string name, std::string description, bool optional)
        : Port(std::move(name), std::move(description)), optional_(optional) {}
    bool isInport() const override { return true; }
    bool isOptional() const { return optional_; }
    bool isConnected() const { return connected_ != nullptr; }
    OutportBase* connectedOutport() const { return connected_; }
    bool hasData() const { return connected_ && connected_->hasData(); }
    /// True when the connected outport produced data this inport has not consumed yet; always
    /// after a (re)connection, until the next evaluation consumes it.
    bool hasChanged() const {
        return connected_ && connected_->generation() != consumedGeneration_;
    }
    void markConsumed() { consumedGeneration_ = connected_ ? connected_->generation() : 0; }
    virtual bool accepts(const OutportBase& out) const;

private:
    friend class Network;
    bool optional_;
    OutportBase* connected_ = nullptr;
    std::uint64_t consumedGeneration_ = ~std::uint64_t(0);
};

template <class T> class Outport : public OutportBase {
public:
    explicit Outport(std::string name, std::string description = {})
        : OutportBase(std::move(name), std::move(description)) {}
    const char* dataTypeName() const override { return PortTraits<T>::name; }
    const char* dataTypeColor() const override { return PortTraits<T>::color; }
    bool hasData() const override { return data_ != nullptr; }
    void clearData() override { data_.reset(); }
    void setData(std::shared_ptr<const T> d) { data_ = std::move(d); }
    std::shared_ptr<const T> data() const { return data_; }

private:
    std::shared_ptr<const T> data_;
};

template <class T> class Inport : public InportBase {
public:
    explicit Inport(std::string name, std::string description = {}, bool optional = false)
        : InportBase(std::move(name), std::move(description), optional) {}
    const char* dataTypeName() const override { return PortTraits<T>::name; }
    const char* dataTypeColor() const override { return PortTraits<T>::color; }
    /// The connected outport's data, or null when unconnected or empty.
    std::shared_ptr<const T> data() const {
        // accepts() guarantees equal type names, so the outport is an Outport<T>.
        auto* out = static_cast<const Outport<T>*>(connectedOutport());
        return out ? out->data() : nullptr;
    }
};

}  // namespace lucent
