// Where the shipped resources (scenarios, the face photo, the skin chart, cameras, heads) are, for
// the executables: $AG_RESOURCE_DIR when set; else, for an installed binary,
// <prefix>/share/activegaze/resources beside its <prefix>/bin; else the source tree's resources/
// that the build recorded (`build_tree_dir`), so a binary in build/ works without installing.
#pragma once

#include <string>

namespace ag {

std::string FindResourceDir(const std::string& build_tree_dir);
// The installed location for an executable at `exe_path`: <exe's dir>/../share/activegaze/resources
// (not checked).
std::string InstalledResourceDir(const std::string& exe_path);

}  // namespace ag
