#pragma once
// Properties: the typed, documented parameters of a processor. Each declares the invalidation
// level a change triggers, serializes to an exact string (network files, --set, links) and
// validates what it is given.
#include <functional>
#include <string>
#include <vector>

#include "core/invalidation.h"

namespace lucent {

class Processor;

class Property {
public:
    Property(std::string id, std::string label, std::string description,
             InvalidationLevel level);
    virtual ~Property() = default;
    Property(const Property&) = delete;
    Property& operator=(const Property&) = delete;

    const std::string& id() const { return id_; }
    const std::string& label() const { return label_; }
    const std::string& description() const { return description_; }
    InvalidationLevel invalidationLevel() const { return level_; }
    Processor* processor() const { return processor_; }
    /// "processor.property", as in network files, links and --set.
    std::string path() const;

    /// Type name as shown by `lucent list` and checked by links ("float", "camera", ...).
    virtual const char* typeName() const = 0;
    /// Exact text form of the value; fromString(toString()) restores the value bit for bit.
    virtual std::string toString() const = 0;
    /// Parses and sets; throws ValueError naming this property and what is allowed.
    virtual void fromString(const std::string& s) = 0;
    /// A short description of the allowed values ("float in [0.01, 64]").
    virtual std::string constraints() const { return typeName(); }
    virtual void resetToDefault() = 0;
    virtual bool isDefault() const = 0;

    /// A quality knob sets how finely a processor approximates its model (a sampling rate, a
    /// map's resolution, an error bound), not what the model is: the converged reference is
    /// the same for every value, so `lucent sweep` renders it once for all of them.
    bool isQualityKnob() const { return qualityKnob_; }
    void setQualityKnob(bool on = true) { qualityKnob_ = on; }

    /// Links copy values by their exact text form; only equal types link.
    virtual bool canLinkTo(const Property& other) const;
    void setFrom(const Property& other) { fromString(other.toString()); }

    /// Called after every change (editors refresh widgets with it).
    int addObserver(std::function<void(Property&)> f);
    void removeObserver(int handle);

protected:
    /// Subclasses call this after the value changed: invalidates the owner and notifies
    /// observers and the network (which propagates links).
    void changed();
    std::string what() const { return "property '" + path() + "'"; }

private:
    friend class Processor;
    std::string id_;
    std::string label_;
    std::string description_;
    InvalidationLevel level_;
    Processor* processor_ = nullptr;
    bool qualityKnob_ = false;
    std::vector<std::pair<int, std::function<void(Property&)>>> observers_;
    int nextObserver_ = 1;
};

/// A property holding a value of type T with equality; subclasses add validation and text form.
template <class T> class ValueProperty : public Property {
public:
    ValueProperty(std::string id, std::string label, std::string description, T value,
                  InvalidationLevel level)
        : Property(std::move(id), std::move(label), std::move(description), level),
          value_(value), default_(value) {}

    const T& get() const { return value_; }
    /// Validates (throws ValueError) and sets; no notification when the value is unchanged.
    void set(const T& v) {
        validate(v);
        if (v == value_) return;
        value_ = v;
        changed();
    }
    const T& defaultValue() const { return default_; }
    void resetToDefault() override { set(default_); }
    bool isDefault() const override { return value_ == default_; }

protected:
    virtual void validate(const T&) const {}

private:
    T value_;
    T default_;
};

}  // namespace lucent
