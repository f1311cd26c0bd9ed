#include "core/sim/sim_camera_source.h"

#include "core/util/check.h"

namespace ag::sim {

SimCameraSource::SimCameraSource(const World& world, const HeadKinematics& kinematics,
                                 const StereoZoomCamera& cameras, MotorDriver* motors,
                                 ZoomDriver* zoom, Clock* clock)
    : world_(world), rig_(world, kinematics, cameras), motors_(motors), zoom_(zoom), clock_(clock) {
  THROW_CHECK_MSG(motors_ && zoom_ && clock_,
                  "the simulated camera needs motors, zoom and a clock");
}

std::optional<StereoFrame> SimCameraSource::Grab() {
  const double t = clock_->NowSeconds();
  if (t > world_.GetScenario().duration_s + 1e-9) return std::nullopt;
  StereoFrame f;
  f.index = next_index_++;
  f.t_s = t;
  f.joints = motors_->Read().position;  // encoder values at exposure
  f.zoom = zoom_->Read().zoom;
  const StereoImages images = rig_.Render(t, f.joints, f.zoom, f.index);
  f.left = images.left;
  f.right = images.right;
  return f;
}

}  // namespace ag::sim
