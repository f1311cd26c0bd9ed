#include "widgets/calibration_job.h"

#include <algorithm>
#include <exception>

namespace ag {

CalibrationOutcome RunCalibration(const calib::Captured& views,
                                  const calib::KinematicSet& kinematic_views,
                                  const calib::BoardSpec& spec,
                                  const calib::MonoCalibrationOptions& options,
                                  const std::atomic<bool>& cancelled,
                                  const std::function<void(CalibrationStage)>& stage_started) {
  CalibrationOutcome out;
  const calib::CameraViews* cameras[2] = {&views.left, &views.right};
  for (int side = 0; side < 2; ++side) {
    if (cancelled) {
      out.cancelled = true;
      return out;
    }
    if (stage_started)
      stage_started(side == 0 ? CalibrationStage::kLeft : CalibrationStage::kRight);
    try {
      out.cameras[side] = calib::CalibrateCameraViews(*cameras[side], spec, options, 0.0,
                                                      side == 0 ? "left" : "right");
    } catch (const std::exception& e) {
      out.camera_error[side] = e.what();
    }
  }
  if (!out.cameras[0] || !out.cameras[1]) return out;
  if (cancelled) {
    out.cancelled = true;
    return out;
  }
  if (stage_started) stage_started(CalibrationStage::kStereo);
  try {
    const std::vector<calib::StereoPair> pairs =
        calib::WidestZoomPairs(out.cameras[0]->views, out.cameras[1]->views);
    const auto& left = out.cameras[0]->zoom.levels.front().fit;
    const auto& right = out.cameras[1]->zoom.levels.front().fit;
    out.stereo = calib::CalibrateStereo(pairs, left, right);
    out.stereo_check = calib::ValidateStereo(pairs, left, right, *out.stereo, spec);
  } catch (const std::exception& e) {
    out.stereo_error = e.what();
  }
  if (kinematic_views.fit.empty() && kinematic_views.check_left.empty()) return out;
  if (cancelled) {
    out.cancelled = true;
    return out;
  }
  if (stage_started) stage_started(CalibrationStage::kKinematics);
  try {
    // At the widest zoom both models cover, with each camera's calibrated intrinsics there.
    const ZoomCameraModel& l = out.cameras[0]->zoom.model;
    const ZoomCameraModel& r = out.cameras[1]->zoom.model;
    out.kinematics_zoom = std::max(l.zoom_min, r.zoom_min);
    out.kinematics = calib::FitKinematicSet(
        kinematic_views, {l.AtZoom(out.kinematics_zoom), r.AtZoom(out.kinematics_zoom)}, {&l, &r});
  } catch (const std::exception& e) {
    out.kinematics_error = e.what();
  }
  return out;
}

}  // namespace ag
