#pragma once
// "processor.property=value" assignments, as given to `lucent run --set`: parsed and applied
// here so the CLI and the fuzz target (tests/fuzz/fuzz_setvalue.cpp) run the same code.
#include <string>

#include "core/error.h"

namespace lucent {

class Network;
class Property;

/// The text has no '=': "'<spec>': expected processor.property=value".
class SettingSyntaxError : public ValueError {
public:
    using ValueError::ValueError;
};

/// Splits `spec` at its first '=', finds the property (Error naming the processor or the
/// property ids when it does not exist) and sets it from the text after '=' (ValueError naming
/// the property, the value and, after "allowed: ", its constraints). Returns the property.
Property& applySetting(Network& network, const std::string& spec);

}  // namespace lucent
