#pragma once
// Sets (or, with a null value, unsets) an environment variable for a scope and puts back what
// was there before, also when the scope is left by an exception or a failed ASSERT: a test
// must not leave its setting to the tests after it in the same process.
#include <cstdlib>
#include <optional>
#include <string>

namespace lucent::test {

class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) previous_ = old;
        if (value) ::setenv(name, value, 1);
        else ::unsetenv(name);
    }
    ~ScopedEnv() {
        if (previous_) ::setenv(name_.c_str(), previous_->c_str(), 1);
        else ::unsetenv(name_.c_str());
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    std::string name_;
    std::optional<std::string> previous_;
};

}  // namespace lucent::test
