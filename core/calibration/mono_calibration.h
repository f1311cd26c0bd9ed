// One camera at one zoom setting: Zhang's method (cv::calibrateCamera) over the views of a board,
// with the project's distortion model (k1 only, the CV-head paper's eq 8) or OpenCV's five
// coefficients, per-view reprojection errors, and the coverage of the views (position, size and
// skew of the board in the image, as ROS camera_calibration measures it) that tells the operator
// which views are still missing. Plain functions on values; thread-safe.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/calibration/board.h"
#include "core/geometry/camera_model.h"

namespace ag::calib {

// One usable view: the board's corners in one image.
struct CalibrationView {
  std::string name;                        // e.g. the image file, for messages and the report
  std::vector<cv::Point2f> image_points;   // px
  std::vector<cv::Point3f> object_points;  // board frame, m
  std::vector<int> ids;                    // corner ids
  // Views with the same station (>= 0) were taken with the board and the head in the same place,
  // at different zooms: they share the board's pose. -1: a view on its own.
  int station = -1;
};

CalibrationView MakeView(const std::string& name, const BoardDetection& detection,
                         const BoardSpec& spec);

// Where a view puts the board, each in [0, 1]: x and y of the board's centre across the image,
// size (square root of the board's share of the image area) and skew (how far the board is turned
// out of the image plane, from the angle at one outer corner: 0 square-on, 1 at 45 degrees).
struct ViewPose {
  double x = 0, y = 0, size = 0, skew = 0;
};
// From the homography of the detected corners, so a partial ChArUco view counts as the whole
// board. nullopt when the corners do not determine a homography (fewer than 4, or on one line).
std::optional<ViewPose> MeasureViewPose(const CalibrationView& view, const BoardSpec& spec,
                                        cv::Size image_size);

// How much of each range the views cover, each in [0, 1] (ROS camera_calibration's progress bars):
// x, y and size as the spread max - min over the views (size against a usable range of 0.2-0.7
// of the image), skew against 0.5.
struct Coverage {
  double x = 0, y = 0, size = 0, skew = 0;
  int views = 0;
  bool Enough(double fraction = 0.6) const;
  // What to do next when not Enough ("tilt the board: skew coverage 10 %"), else "".
  std::string Advice(double fraction = 0.6) const;
};
Coverage MeasureCoverage(const std::vector<ViewPose>& poses);

enum class DistortionModel {
  kK1,       // k1 only: the engine's camera model (ZoomCameraModel)
  kOpenCv5,  // k1, k2, p1, p2, k3: OpenCV's default, for comparison with its own tools
};

struct MonoCalibrationOptions {
  DistortionModel distortion = DistortionModel::kK1;
  bool fix_aspect_ratio = false;  // fx / fy held at its initial value (1 unless guessed)
  // Principal point held here (e.g. the measured zoom centre) instead of being estimated.
  std::optional<cv::Point2d> fixed_principal_point_px;
  // Initial focal length, px (0: OpenCV's own initialisation from the views).
  double initial_focal_px = 0.0;
  int min_views = 3;            // fewer views is an error
  int min_points_per_view = 6;  // smaller views are not used
  bool Check() const;
};

struct MonoCalibration {
  cv::Size image_size;
  cv::Mat camera_matrix;              // 3x3 CV_64F
  cv::Mat distortion;                 // 1x5 CV_64F (k1, k2, p1, p2, k3)
  double rms_px = 0.0;                // over all points of all views
  std::vector<double> view_rms_px;    // per view, in the order of `views`
  std::vector<cv::Mat> rvecs, tvecs;  // board poses in the camera frame, per view
  std::vector<std::string> view_names;
  std::vector<int> view_stations;
  int points = 0;

  CameraIntrinsics Intrinsics() const;  // fx, fy, cx, cy, k1 (other terms are not in the model)
};

// Throws std::runtime_error saying what is missing (too few views, degenerate views) or when
// OpenCV fails; never returns a fit with non-finite parameters.
MonoCalibration CalibrateMono(const std::vector<CalibrationView>& views, cv::Size image_size,
                              const MonoCalibrationOptions& options = {});

// Reprojection RMS, px, of views at poses not used in `fit` (the board pose is solved for each
// view with the fitted intrinsics held; the error is what the intrinsics explain).
double HeldOutRmsPx(const MonoCalibration& fit, const std::vector<CalibrationView>& views);

}  // namespace ag::calib
