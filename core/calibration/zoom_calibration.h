// A zoom camera's model from per-zoom calibrations (CV-head paper, section III-B): Zhang's method
// at the widest zoom; at every other zoom, when its views were taken with the board at stations
// already seen at a wider zoom (the board still while the zoom steps), the focal lengths and k1
// at those board poses, else Zhang's method again; the principal point held at the measured zoom
// centre; then fx(z) and fy(z) fitted as lines and k1(z) kept per zoom (ZoomCameraModel
// interpolates it). With one zoom level the result is a fixed-zoom camera. Plain functions;
// thread-safe.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/calibration/mono_calibration.h"
#include "core/calibration/zoom_bundle.h"
#include "core/calibration/zoom_centre.h"
#include "core/geometry/camera_model.h"

namespace ag::calib {

struct ZoomLevelViews {
  double zoom = 1.0;  // the zoom factor the views were taken at
  std::vector<CalibrationView> views;
};

struct ZoomLevelResult {
  double zoom = 1.0;
  MonoCalibration fit;
  double fx_fit_residual_px = 0.0;  // fit.fx - fx(z) of the linear fit
  double fy_fit_residual_px = 0.0;
  bool known_poses = false;  // fitted at board poses known from wider zooms (CalibrateAtKnownPoses)
};

struct ZoomCalibration {
  ZoomCameraModel model;
  std::optional<ZoomCentreFit> centre;     // when a zoom sweep was measured
  std::vector<ZoomLevelResult> levels;     // in zoom order
  double focal_fit_rms_px = 0.0;           // RMS of the fx and fy residuals of the linear fits
  std::optional<ZoomBundleResult> bundle;  // the joint refinement, when stations were shared
};

// `centre`: the zoom-centre fit (the principal point is then held there at every zoom); without
// it the principal point of the widest zoom's free calibration is used for every zoom, and the
// caller should say so. `zoom_max`: the lens's largest zoom (the model's range), at least the
// largest calibrated zoom. Throws std::runtime_error naming the zoom whose calibration failed.
ZoomCalibration CalibrateZoomCamera(const std::vector<ZoomLevelViews>& levels, cv::Size image_size,
                                    const std::optional<ZoomCentreFit>& centre, double zoom_max,
                                    MonoCalibrationOptions options = {});

// The focal lengths and k1 of one zoom from views whose board poses are known (`poses`, by
// station). The principal point is held. Throws std::runtime_error with fewer than `min_views`
// views of known stations.
MonoCalibration CalibrateAtKnownPoses(const std::vector<CalibrationView>& views,
                                      const StationPoses& poses, cv::Size image_size,
                                      cv::Point2d principal_point, double initial_focal_px,
                                      bool fix_aspect_ratio, int min_views = 3,
                                      double initial_k1 = 0.0);

// How far apart two cameras put the same rays: the largest pixel difference over a 9x7 grid of
// `want`'s image (each grid pixel's ray through `want`, projected by `got`); +inf when a ray
// does not project.
double WorstPixelDifference(const CameraIntrinsics& got, const CameraIntrinsics& want);

// The paper's zoom factors 10^(i/10), i = 0 .. count-1 (1x to 7.94x for ten).
std::vector<double> PaperZoomFactors(int count = 10);

}  // namespace ag::calib
