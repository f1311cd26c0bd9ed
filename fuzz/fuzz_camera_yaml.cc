// Camera YAML (core/geometry/camera_io.h): CheckStructure, the YAML-subset guard, OpenCV
// FileStorage and both camera formats (ActiveGaze's and a plain OpenCV calibration). A model that
// parses is written back and must read back equal.
#include <cmath>

#include "core/geometry/camera_io.h"
#include "core/util/check.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (ag::fuzz::Quiet(), true);
  (void)quiet;
  if (size > (64 << 10)) return 0;  // camera files are ~300 bytes
  ag::ZoomCameraModel m;
  try {
    m = ag::ZoomCameraFromYamlString(ag::fuzz::AsString(data, size), "fuzz.yml");
  } catch (const ag::CheckError& e) {
    ag::fuzz::Rejected(e);
    return 0;
  }
  // Accepted: Check() holds, so every zoom in range must give usable intrinsics, and what the
  // writer makes of it must read back (a saved calibration that cannot be reloaded is a bug).
  AG_FUZZ_ASSERT(m.Check(), "accepted model fails Check()");
  try {
    const ag::CameraIntrinsics lo = m.AtZoom(m.zoom_min), hi = m.AtZoom(m.zoom_max);
    AG_FUZZ_ASSERT(std::isfinite(lo.fx) && std::isfinite(hi.fy) && std::isfinite(m.K1AtZoom(m.zoom_max)),
                   "non-finite intrinsics");
  } catch (const ag::CheckError& e) {
    ag::fuzz::PropertyFailed("AtZoom throws on an accepted model", e.what());
  }
  std::string yaml;
  try {
    yaml = ag::ZoomCameraToYamlString(m);
  } catch (const ag::CheckError& e) {
    ag::fuzz::PropertyFailed("cannot write an accepted model", e.what());
  }
  try {
    const ag::ZoomCameraModel back = ag::ZoomCameraFromYamlString(yaml, "roundtrip.yml");
    AG_FUZZ_ASSERT(back.width == m.width && back.height == m.height &&
                       back.zoom_min == m.zoom_min && back.zoom_max == m.zoom_max &&
                       back.fx_slope_px == m.fx_slope_px && back.zoom_centre_x == m.zoom_centre_x &&
                       back.k1_by_zoom == m.k1_by_zoom,
                   "written model reads back different:\n" + yaml);
  } catch (const ag::CheckError& e) {
    ag::fuzz::PropertyFailed("written model does not read back", std::string(e.what()) + "\n" + yaml);
  }
  return 0;
}
