// The simulator as a calibration capture (core/calibration/procedure.h): the head held at one
// joint state, the scenario's calibration board at each of its stations in turn, the zoom set
// directly, stereo frames rendered with the scenario's true camera. Its ground truth: the true
// camera model and the true stereo baseline. Not thread-safe (owns a renderer).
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

  const ZoomCameraModel& TrueCamera() const { return camera_; }
  // Distance between the two optical centres at the capture's joint state, m.
  double TrueBaselineM() const;

 private:
  const World& world_;
  ZoomCameraModel camera_;
  StereoRig rig_;
  JointState joints_;
  double t_s_ = 0.0, zoom_ = 1.0;
  std::uint64_t frame_ = 0;
};

}  // namespace ag::sim
