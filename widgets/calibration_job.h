// The calibration wizard's computation, without Qt: each camera's zoom calibration over all its
// views (CalibrateCameraViews), then the stereo extrinsics at the widest zoom with their check on
// the same pairs, then with views taken while the head moved the kinematic (hand-eye)
// calibration with its check on the joint states left out, as `activegaze-cli calibrate` does it. Runs on a worker thread on copies of the
// views; `cancelled` is read between the stages (a stage itself is not interrupted). Thread-safe
// (no shared state).
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "core/calibration/procedure.h"

namespace ag {

struct CalibrationOutcome {
  std::optional<calib::CameraCalibrationResult> cameras[2];  // left, right
  std::string camera_error[2];  // why a camera's calibration failed ("" when it did not)
  std::optional<calib::StereoCalibration> stereo;
  std::optional<calib::StereoValidation> stereo_check;
  std::string stereo_error;
  std::optional<calib::KinematicFit> kinematics;  // with kinematic views
  double kinematics_zoom = 1.0;                   // the zoom the kinematics were fitted at
  std::string kinematics_error;
  bool cancelled = false;
};

enum class CalibrationStage { kLeft, kRight, kStereo, kKinematics };

CalibrationOutcome RunCalibration(const calib::Captured& views,
                                  const calib::KinematicSet& kinematic_views,
                                  const calib::BoardSpec& spec,
                                  const calib::MonoCalibrationOptions& options,
                                  const std::atomic<bool>& cancelled,
                                  const std::function<void(CalibrationStage)>& stage_started);

}  // namespace ag
