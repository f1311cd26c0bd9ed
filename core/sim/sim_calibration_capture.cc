#include "core/sim/sim_calibration_capture.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/head_ik.h"
#include "core/geometry/rotation.h"
#include "core/sim/calibration_board.h"
#include "core/util/check.h"

namespace ag::sim {

SimCalibrationCapture::SimCalibrationCapture(const World& world, const JointState& joints)
    : world_(world),
      cameras_(ScenarioCameras(world.GetScenario())),
      rig_(world, ScenarioKinematics(world.GetScenario()), cameras_),
      joints_(joints),
      first_joints_(joints) {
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
  zoom_ = std::clamp(zoom, cameras_.left.zoom_min, cameras_.left.zoom_max);
}

std::array<cv::Mat, 2> SimCalibrationCapture::Grab() {
  const StereoImages images = rig_.Render(t_s_, joints_, zoom_, frame_++);
  return {images.left, images.right};
}

double SimCalibrationCapture::TrueBaselineM() const {
  const HeadKinematics& k = rig_.Kinematics();
  return (k.WorldFromCamera(first_joints_, Eye::kLeft).translation() -
          k.WorldFromCamera(first_joints_, Eye::kRight).translation())
      .norm();
}

std::optional<JointState> SimCalibrationCapture::MoveJoints(const JointState& target) {
  joints_ = rig_.Kinematics().Clamp(target);
  const double count = 2.0 * kPi / 4096.0;
  JointState reading = joints_;
  for (int j = 0; j < kNumJoints; ++j) {
    double& v = reading[static_cast<Joint>(j)];
    v = std::round(v / count) * count;
  }
  return reading;
}

std::optional<JointState> SimCalibrationCapture::HomeJoints(int station) const {
  THROW_CHECK(station >= 0 && station < StationCount());
  const BoardStation& s = world_.Board()->Spec().stations[station];
  const IkResult ik = SolveFixationIk(rig_.Kinematics(), s.position_m);
  if (!ik.ok()) return std::nullopt;
  return ik.joints;
}

}  // namespace ag::sim
