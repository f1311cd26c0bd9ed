// The simulator as a CameraSource: renders the world at the clock's present from the joint
// angles the motor driver's encoders report at that moment and the zoom driver's zoom, so every
// frame carries its exposure-time head state. Frames are numbered from 0; the source ends at the
// scenario's duration.
#pragma once

#include <memory>

#include "core/control/motor_driver.h"
#include "core/sensors/camera_source.h"
#include "core/sim/stereo_rig.h"
#include "core/util/clock.h"

namespace ag::sim {

class SimCameraSource : public CameraSource {
 public:
  SimCameraSource(const World& world, const HeadKinematics& kinematics,
                  const StereoZoomCamera& cameras, MotorDriver* motors, ZoomDriver* zoom,
                  Clock* clock);

  std::optional<StereoFrame> Grab() override;
  double FrameRateHz() const override { return world_.GetScenario().frame_rate_hz; }
  std::string Describe() const override { return "simulator: " + world_.GetScenario().name; }

 private:
  const World& world_;
  StereoRig rig_;
  MotorDriver* motors_;
  ZoomDriver* zoom_;
  Clock* clock_;
  std::uint64_t next_index_ = 0;
};

}  // namespace ag::sim
