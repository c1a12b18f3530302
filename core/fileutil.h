#pragma once
#include <filesystem>
#include <string>

namespace lucent {

/// Writes `contents` to a temporary file beside `path`, flushes it, then renames it over
/// `path`, so a reader never sees a partial file and a failed write leaves the old file.
/// Throws Error naming the path and the system's reason.
void writeFileAtomic(const std::filesystem::path& path, const std::string& contents);
/// A temporary name in the same folder as `path` (same file system, so rename is atomic).
/// The name is remembered as pending until commitTemporary or discardTemporary. `suffix` is
/// appended (image writers keep the extension, which picks the format).
std::filesystem::path temporarySibling(const std::filesystem::path& path, const std::string& suffix = {});
/// Renames tmp over path; on failure removes tmp and throws Error.
void commitTemporary(const std::filesystem::path& tmp, const std::filesystem::path& path);
/// Removes tmp (a failed write) and forgets it.
void discardTemporary(const std::filesystem::path& tmp);
/// Removes every pending temporary file (the watchdog calls it before ending the process).
/// Never blocks for long: gives up after about 100 ms if another thread holds the list.
void removePendingTemporaries();
std::string readFile(const std::filesystem::path& path);
/// The folder of one of Lucent's on-disk caches, `kind` ("reference", "colorbleeding"):
/// $LUCENT_CACHE_DIR/kind, else $XDG_CACHE_HOME/lucent/kind, else $HOME/.cache/lucent/kind;
/// empty when none of them is set. Every cache lives under the one root.
std::filesystem::path cacheDirectory(const std::string& kind);

}  // namespace lucent
