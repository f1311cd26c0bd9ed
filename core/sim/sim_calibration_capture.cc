#include "core/sim/sim_calibration_capture.h"

#include <algorithm>

#include "core/sim/calibration_board.h"
#include "core/util/check.h"

namespace ag::sim {

SimCalibrationCapture::SimCalibrationCapture(const World& world, const JointState& joints)
    : world_(world),
      camera_(ScenarioCamera(world.GetScenario())),
      rig_(world, ScenarioKinematics(world.GetScenario()), camera_),
      joints_(joints) {
  THROW_CHECK_MSG(world.Board() != nullptr,
                  world.GetScenario().name << ": no calibration_board in the scenario");
}

int SimCalibrationCapture::StationCount() const {
  return static_cast<int>(world_.Board()->Spec().stations.size());
}

void SimCalibrationCapture::GoToStation(int station) {
  THROW_CHECK(station >= 0 && station < StationCount());
  t_s_ = world_.Board()->Spec().stations[station].t_s;
}

void SimCalibrationCapture::SetZoom(double zoom) {
  zoom_ = std::clamp(zoom, camera_.zoom_min, camera_.zoom_max);
}

std::array<cv::Mat, 2> SimCalibrationCapture::Grab() {
  const StereoImages images = rig_.Render(t_s_, joints_, zoom_, frame_++);
  return {images.left, images.right};
}

double SimCalibrationCapture::TrueBaselineM() const {
  const HeadKinematics& k = rig_.Kinematics();
  return (k.WorldFromCamera(joints_, Eye::kLeft).translation() -
          k.WorldFromCamera(joints_, Eye::kRight).translation())
      .norm();
}

}  // namespace ag::sim
