// Where activegaze-cli finds shipped resources: $AG_RESOURCE_DIR if set, else the installed
// share/activegaze/resources beside bin/, else the source tree's resources/ (the build records
// it), so the binary works from build/ without installing (core/util/resource_dir.h).
#pragma once

#include <filesystem>
#include <string>

#include "core/util/resource_dir.h"

namespace ag::cli {

inline std::string ResourceDir() {
  static const std::string dir = FindResourceDir(AG_RESOURCE_DIR);
  return dir;
}
inline std::string FaceTexturePath() { return ResourceDir() + "/faces/astronaut.png"; }
// A scenario given by file, or by the name of a shipped one ("look_at_cup": an installed package's
// resources/scenarios/look_at_cup.json) when no such file exists and the name has no '/'.
inline std::string ScenarioPath(const std::string& given) {
  std::error_code ec;
  if (std::filesystem::exists(given, ec) || given.find('/') != std::string::npos) return given;
  const std::string stem = given.size() > 5 && given.compare(given.size() - 5, 5, ".json") == 0
                               ? given.substr(0, given.size() - 5)
                               : given;
  const std::string shipped = ResourceDir() + "/scenarios/" + stem + ".json";
  return std::filesystem::exists(shipped, ec) ? shipped : given;
}

}  // namespace ag::cli
