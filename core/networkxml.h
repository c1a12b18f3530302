#pragma once
// Network files (XML, see docs/network-format.md). Loading reports every problem with the
// file and line; saving is deterministic (load -> save -> load -> save gives identical bytes)
// and atomic.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/network.h"
#include "core/registry.h"

namespace lucent {

/// The version written by this Lucent; files with a higher version are refused.
constexpr int kNetworkFormatVersion = 1;
/// loadNetwork refuses larger files (and anything but a regular file) before reading them.
constexpr std::uintmax_t kMaxNetworkFileBytes = std::uintmax_t(64) << 20;

struct NetworkIssue {
    std::string file;
    int line = 0;
    std::string message;
    /// "file:line: message", or "file: message" when line is 0
    std::string str() const;
};

class NetworkLoadError : public Error {
public:
    explicit NetworkLoadError(std::vector<NetworkIssue> issues);
    const std::vector<NetworkIssue>& issues() const { return issues_; }

private:
    std::vector<NetworkIssue> issues_;
};

/// Parses a network. Without `issues`, the first problems throw NetworkLoadError (all of them
/// listed). With `issues`, loading goes on past problems that affect one element only and
/// collects them; a network is returned unless the document itself is unreadable.
/// `fileName` names the source in messages and sets the network's file path.
std::unique_ptr<Network> parseNetwork(const std::string& xml, const std::string& fileName,
                                      const ProcessorRegistry& registry,
                                      std::vector<NetworkIssue>* issues = nullptr);
std::unique_ptr<Network> loadNetwork(const std::filesystem::path& file,
                                     const ProcessorRegistry& registry,
                                     std::vector<NetworkIssue>* issues = nullptr);

std::string serializeNetwork(const Network& network);
/// Atomic: writes a temporary file, then renames it over `file`.
void saveNetwork(const Network& network, const std::filesystem::path& file);

}  // namespace lucent
