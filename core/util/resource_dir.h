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

// A scenario given by file, or by the name of a shipped one ("look_at_cup" or "look_at_cup.json":
// `resource_dir`/scenarios/look_at_cup.json) when no such file exists and the name has no '/'.
// Anything else is returned as given (its reader names it when it is missing).
std::string ScenarioFile(const std::string& given, const std::string& resource_dir);

}  // namespace ag
