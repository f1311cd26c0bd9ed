#include "core/geometry/stereo_zoom_camera.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ag {

CameraIntrinsics StereoZoomCamera::AtZoom(Eye eye, double zoom) const {
  const ZoomCameraModel& m = Of(eye);
  return m.AtZoom(std::clamp(zoom, m.zoom_min, m.zoom_max));
}

bool StereoZoomCamera::Alike() const {
  const ZoomCameraModel& a = left;
  const ZoomCameraModel& b = right;
  return a.width == b.width && a.height == b.height && a.zoom_centre_x == b.zoom_centre_x &&
         a.zoom_centre_y == b.zoom_centre_y && a.zoom_min == b.zoom_min &&
         a.zoom_max == b.zoom_max && a.fx_intercept_px == b.fx_intercept_px &&
         a.fx_slope_px == b.fx_slope_px && a.fy_intercept_px == b.fy_intercept_px &&
         a.fy_slope_px == b.fy_slope_px && a.k1_by_zoom == b.k1_by_zoom;
}

std::string StereoZoomCamera::Mismatch() const {
  std::ostringstream out;
  if (left.width != right.width || left.height != right.height)
    out << "the right camera model is " << right.width << "x" << right.height << " px, the left "
        << left.width << "x" << left.height << " px";
  else if (std::abs(left.zoom_min - right.zoom_min) > 1e-9 ||
           std::abs(left.zoom_max - right.zoom_max) > 1e-9)
    out << "the right camera model covers zoom " << right.zoom_min << "-" << right.zoom_max
        << "x, the left " << left.zoom_min << "-" << left.zoom_max
        << "x (both lenses take the same zoom command: calibrate them over the same zooms)";
  return out.str();
}

}  // namespace ag
