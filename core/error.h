#pragma once
#include <stdexcept>
#include <string>

namespace lucent {

/// A user-facing error: the message names the file, line, processor or field concerned.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A property value that could not be parsed or is out of range; the message names the value
/// and what is allowed.
class ValueError : public Error {
public:
    using Error::Error;
};

}  // namespace lucent
