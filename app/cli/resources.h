// Where activegaze-cli finds shipped resources: $AG_RESOURCE_DIR if set, else the source tree's
// resources/ (the build records it), so the binary works from build/ without installing.
#pragma once

#include <cstdlib>
#include <string>

namespace ag::cli {

inline std::string ResourceDir() {
  const char* env = std::getenv("AG_RESOURCE_DIR");
  return env && *env ? env : AG_RESOURCE_DIR;
}
inline std::string FaceTexturePath() { return ResourceDir() + "/faces/astronaut.png"; }

}  // namespace ag::cli
