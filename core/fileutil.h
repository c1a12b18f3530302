#pragma once
#include <filesystem>
#include <string>

namespace lucent {

/// Writes `contents` to a temporary file beside `path`, flushes it, then renames it over
/// `path`, so a reader never sees a partial file and a failed write leaves the old file.
/// Throws Error naming the path and the system's reason.
void writeFileAtomic(const std::filesystem::path& path, const std::string& contents);
/// A temporary name in the same folder as `path` (same file system, so rename is atomic).
std::filesystem::path temporarySibling(const std::filesystem::path& path);
/// Renames tmp over path; on failure removes tmp and throws Error.
void commitTemporary(const std::filesystem::path& tmp, const std::filesystem::path& path);
std::string readFile(const std::filesystem::path& path);

}  // namespace lucent
