#pragma once
// Where Lucent's own files are, found at run time so an installed tree can be moved: the
// prefix is derived from the location of liblucent_core itself.
#include <filesystem>
#include <optional>

namespace lucent {

/// The folder holding liblucent_core (build/lib in a build tree, PREFIX/lib when installed).
std::filesystem::path coreLibraryDirectory();
/// True when this liblucent_core is the one in its build tree (not an installed copy).
bool runningFromBuildTree();
/// PREFIX for an installed Lucent (the parent of coreLibraryDirectory()); empty in a build tree.
std::filesystem::path installPrefix();

}  // namespace lucent
