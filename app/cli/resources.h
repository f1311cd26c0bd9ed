// Where activegaze-cli finds shipped resources: $AG_RESOURCE_DIR if set, else the installed
// share/activegaze/resources beside bin/, else the source tree's resources/ (the build records
// it), so the binary works from build/ without installing (core/util/resource_dir.h).
#pragma once

#include <string>

#include "core/util/resource_dir.h"

namespace ag::cli {

inline std::string ResourceDir() {
  static const std::string dir = FindResourceDir(AG_RESOURCE_DIR);
  return dir;
}
inline std::string FaceTexturePath() { return ResourceDir() + "/faces/astronaut.png"; }
// A scenario given by file, or by a shipped scenario's name (core/util/resource_dir.h).
inline std::string ScenarioPath(const std::string& given) {
  return ScenarioFile(given, ResourceDir());
}

}  // namespace ag::cli
