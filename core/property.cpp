#include "core/property.h"

#include <algorithm>

#include "core/processor.h"

namespace lucent {

Property::Property(std::string id, std::string label, std::string description,
                   InvalidationLevel level)
    : id_(std::move(id)), label_(std::move(label)), description_(std::move(description)),
      level_(level) {}

std::string Property::path() const {
    return (processor_ ? processor_->name() : std::string("?")) + "." + id_;
}

bool Property::canLinkTo(const Property& other) const {
    return std::string(typeName()) == other.typeName();
}

int Property::addObserver(std::function<void(Property&)> f) {
    observers_.emplace_back(nextObserver_, std::move(f));
    return nextObserver_++;
}

void Property::removeObserver(int handle) {
    std::erase_if(observers_, [&](auto& o) { return o.first == handle; });
}

void Property::changed() {
    if (processor_) processor_->propertyChanged(*this);
    // Copy: an observer may remove itself.
    auto obs = observers_;
    for (auto& o : obs) o.second(*this);
}

}  // namespace lucent
