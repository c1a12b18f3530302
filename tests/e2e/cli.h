#pragma once
// Runs the lucent tool and captures its output.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>

namespace lucent::test {

struct CliResult {
    int exitCode = -1;
    std::string out;  // stdout and stderr together
};

/// `env` is put before the command, e.g. "LUCENT_MEMORY_BUDGET=1G ".
inline CliResult runLucent(const std::string& args, const std::string& env = "") {
    std::string cmd = env + std::string(LUCENT_CLI) + " " + args + " 2>&1";
    CliResult r;
    FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf;
    std::size_t n;
    while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
    int status = ::pclose(p);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

inline std::filesystem::path freshDir(const std::string& name) {
    auto d = std::filesystem::temp_directory_path() /
             ("lucent-e2e-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

inline std::string network(const std::string& name) {
    return std::string(LUCENT_SOURCE_DIR) + "/networks/" + name;
}

inline std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

/// A file under tests/data/.
inline std::string data(const std::string& f) {
    return std::string(LUCENT_SOURCE_DIR) + "/tests/data/" + f;
}
inline bool contains(const std::string& s, const std::string& what) {
    return s.find(what) != std::string::npos;
}
/// The whole file, or "" when it cannot be read (tests assert on the content).
inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace lucent::test
