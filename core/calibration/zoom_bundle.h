// Joint refinement of a zoom calibration over all zooms at once: the board poses of every station
// (shared by the views of all zooms taken there) and each zoom's focal lengths and k1, with the
// principal point held at the zoom centre, by Levenberg-Marquardt on the reprojection error of
// every corner of every view (a small bundle adjustment; cv::projectPoints gives the Jacobians).
// The narrow views pin the poses' rotations, the wide ones the distances. Thread-safe (no state).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/calibration/mono_calibration.h"

namespace ag::calib {

// A board pose in the camera frame (OpenCV's rvec, tvec: 3x1 CV_64F each).
struct BoardPose {
  cv::Mat rvec, tvec;
};
// Station -> the board's pose there.
using StationPoses = std::map<int, BoardPose>;

struct ZoomBundleLevel {
  double zoom = 1.0;
  const std::vector<CalibrationView>* views = nullptr;  // views with stations
  MonoCalibration* fit = nullptr;  // in: initial intrinsics; out: refined (poses per view too)
};

struct ZoomBundleResult {
  double rms_before_px = 0.0, rms_after_px = 0.0;
  int iterations = 0, stations = 0, points = 0;
};

// `stations`: the initial pose of every station; `widest`: the widest zoom's fit (levels[0] must
// be that zoom), whose views without a station keep poses of their own (from its rvecs, tvecs).
// Views of stations without an initial pose are left out. Fails (std::runtime_error) only on
// non-finite results; a refinement that does not lower the error keeps the initial values.
ZoomBundleResult RefineZoomBundle(std::vector<ZoomBundleLevel>& levels,
                                  const StationPoses& stations, const MonoCalibration& widest,
                                  bool fix_aspect_ratio);

}  // namespace ag::calib
