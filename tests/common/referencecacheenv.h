#pragma once
// A gtest environment that points the CPU reference's disk cache at a private temporary
// folder for the whole test binary, so tests never read or fill the user's cache.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace lucent::test {

class ReferenceCacheEnvironment : public ::testing::Environment {
public:
    explicit ReferenceCacheEnvironment(std::string tag) : tag_(std::move(tag)) {}
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("lucent-reference-" + tag_ + "-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir_);
        ::setenv("LUCENT_CACHE_DIR", dir_.c_str(), 1);
        ::unsetenv("LUCENT_NO_REFERENCE_CACHE");
    }
    void TearDown() override {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }

private:
    std::string tag_;
    std::filesystem::path dir_;
};

}  // namespace lucent::test
