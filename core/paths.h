#pragma once
// Where Lucent's own files are, found at run time so an installed tree can be moved: the
// prefix is derived from the location of liblucent_core itself.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lucent {

/// The folder holding liblucent_core (build/lib in a build tree, PREFIX/lib when installed).
std::filesystem::path coreLibraryDirectory();
/// True when this liblucent_core is the one in its build tree (not an installed copy).
bool runningFromBuildTree();
/// PREFIX for an installed Lucent (the parent of coreLibraryDirectory()); empty in a build tree.
std::filesystem::path installPrefix();

/// The value of environment variable `name`; empty when it is unset.
std::string environmentValue(const char* name);
/// A colon-separated list of folders in environment variable `name` (LUCENT_SHADER_PATH,
/// LUCENT_PLUGIN_PATH), in order; empty entries are dropped.
std::vector<std::filesystem::path> environmentPathList(const char* name);

}  // namespace lucent
