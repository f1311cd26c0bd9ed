// The simulator as a calibration capture (core/calibration/procedure.h): the head held at one
// joint state, the scenario's calibration board at each of its stations in turn, the zoom set
// directly, stereo frames rendered with the scenario's true camera. Its ground truth: the true
// camera model, the true head geometry and the true stereo baseline. Not thread-safe (owns a renderer).
#pragma once

#include <array>
#include <cstdint>

#include "core/calibration/procedure.h"
#include "core/sim/stereo_rig.h"

namespace ag::sim {

class SimCalibrationCapture : public calib::CalibrationCapture {
 public:
  // `world` must have a calibration board and outlive this.
  SimCalibrationCapture(const World& world, const JointState& joints);

  int StationCount() const override;
  void GoToStation(int station) override;
  void SetZoom(double zoom) override;
  std::array<cv::Mat, 2> Grab() override;
  // Moves the head at once; the reading is quantised like a Dynamixel MX encoder's (4096 counts
  // per turn), as a real head's would be. Clamped to the joint limits.
  std::optional<JointState> MoveJoints(const JointState& target) override;
  // The joints fixating the station's board centre.
  std::optional<JointState> HomeJoints(int station) const override;

  const ZoomCameraModel& TrueCamera() const { return cameras_.left; }
  const StereoZoomCamera& TrueCameras() const { return cameras_; }
  // Distance between the two optical centres at the capture's first joint state, m.
  double TrueBaselineM() const;
  const HeadGeometry& TrueGeometry() const { return rig_.Kinematics().Geometry(); }

 private:
  const World& world_;
  StereoZoomCamera cameras_;
  StereoRig rig_;
  JointState joints_, first_joints_;
  double t_s_ = 0.0, zoom_ = 1.0;
  std::uint64_t frame_ = 0;
};

}  // namespace ag::sim
