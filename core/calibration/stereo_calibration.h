// The two cameras' relative pose at one joint state and zoom (cv::stereoCalibrate with each
// camera's intrinsics held), with its validation: the epipolar error of board corners and the
// triangulation error of the board's known geometry at poses not used in the fit. Also the ROS
// camera_info YAML of a calibrated camera, for users of ROS tools. Plain functions; thread-safe.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/calibration/mono_calibration.h"

namespace ag::calib {

// Simultaneous views: left[i] and right[i] were taken at the same moment. Only the corners seen
// by both cameras (common ids) count.
struct StereoPair {
  CalibrationView left, right;
};
std::vector<StereoPair> PairViews(const std::vector<CalibrationView>& left,
                                  const std::vector<CalibrationView>& right,
                                  int min_common_points = 6);

struct StereoCalibration {
  cv::Mat rotation;     // 3x3: right_from_left rotation (OpenCV's R)
  cv::Mat translation;  // 3x1, m: right_from_left translation (OpenCV's T)
  double rms_px = 0.0;  // reprojection RMS (both cameras; the right one's with `method` pnp)
  std::string method = "cv::stereoCalibrate";
  double baseline_m = 0.0;
  int pairs = 0;           // pairs used
  int pairs_left_out = 0;  // pairs that disagreed with the others
  std::vector<std::string> pair_names;
};

// Pairs that disagree with the others on the cameras' relative pose (judged from the board poses
// in `left` and `right`, when they hold them) are left out. Throws std::runtime_error when fewer
// than `min_pairs` pairs remain or OpenCV fails.
StereoCalibration CalibrateStereo(const std::vector<StereoPair>& pairs, const MonoCalibration& left,
                                  const MonoCalibration& right, int min_pairs = 3);

struct StereoValidation {
  double epipolar_rms_px = 0.0;  // distance of right corners to the left corners' epipolar lines
  double triangulation_rms_m = 0.0;  // board corner distances to their true neighbours' distances
  int points = 0;
};
// On `pairs` (normally ones not used in the fit): undistorts, measures the epipolar distances, and
// triangulates every common corner and compares the distances between neighbouring corners (which
// the board fixes, independently of its pose) with the board's square side.
StereoValidation ValidateStereo(const std::vector<StereoPair>& pairs, const MonoCalibration& left,
                                const MonoCalibration& right, const StereoCalibration& stereo,
                                const BoardSpec& spec);

// camera_calibration_parsers' YAML (image_width, camera_name, camera_matrix, distortion_model
// plumb_bob, distortion_coefficients, rectification_matrix, projection_matrix). Without a
// rectification the rectification is the identity and the projection [K | 0].
std::string RosCameraInfoYaml(const std::string& camera_name, const MonoCalibration& fit,
                              const cv::Mat& rectification = cv::Mat(),
                              const cv::Mat& projection = cv::Mat());

}  // namespace ag::calib
