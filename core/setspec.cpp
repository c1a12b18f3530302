#include "core/setspec.h"

#include "core/network.h"
#include "core/property.h"

namespace lucent {

Property& applySetting(Network& network, const std::string& spec) {
    auto eq = spec.find('=');
    if (eq == std::string::npos)
        throw SettingSyntaxError("'" + spec + "': expected processor.property=value");
    Property& prop = network.findProperty(spec.substr(0, eq));
    try {
        prop.fromString(spec.substr(eq + 1));
    } catch (const ValueError& e) {
        throw ValueError(std::string(e.what()) + " (allowed: " + prop.constraints() + ")");
    }
    return prop;
}

}  // namespace lucent
