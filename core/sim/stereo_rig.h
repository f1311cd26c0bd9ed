// Renders what the simulated head's two cameras see: the world at time t from the camera poses that
// the head kinematics gives for a joint state, with the camera model's intrinsics at a zoom, sensor
// noise seeded per frame and camera, and optional motion blur (the world sampled over the
// exposure). Not thread-safe (owns a Renderer); one per thread.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

#include "core/geometry/head_kinematics.h"
#include "core/geometry/stereo_zoom_camera.h"
#include "core/sim/renderer.h"
#include "core/sim/world.h"

namespace ag::sim {

struct StereoImages {
  cv::Mat left, right;  // BGR 8-bit
};

class StereoRig {
 public:
  StereoRig(const World& world, const HeadKinematics& kinematics, const StereoZoomCamera& cameras);

  StereoImages Render(double t_s, const JointState& joints, double zoom, std::uint64_t frame_index);
  // The left camera's intrinsics at `zoom` (both cameras' when they are alike), and each one's.
  CameraIntrinsics Intrinsics(double zoom) const { return cameras_.left.AtZoom(zoom); }
  CameraIntrinsics Intrinsics(Eye eye, double zoom) const { return cameras_.AtZoom(eye, zoom); }
  const HeadKinematics& Kinematics() const { return kinematics_; }

 private:
  const World& world_;
  HeadKinematics kinematics_;
  StereoZoomCamera cameras_;
  Renderer renderer_;
  std::vector<Instance> scene_;
};

// The head's true kinematics for a scenario: its head geometry at the scenario's head position.
HeadKinematics ScenarioKinematics(const Scenario& scenario);
// The scenario's camera: its `camera` section, or the default camera at its resolution.
ZoomCameraModel ScenarioCamera(const Scenario& scenario);
// Both cameras: the left is ScenarioCamera, the right the `right_camera` section (the left's
// without one).
StereoZoomCamera ScenarioCameras(const Scenario& scenario);
// The head's joints at t = 0: fixating the person's face or an object, or the given joint angles.
JointState InitialJoints(const World& world, const HeadKinematics& kinematics);

}  // namespace ag::sim
