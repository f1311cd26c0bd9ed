// Test helper: a scenario rendered with the head fixating the person's face (an ideal head
// controller) at a fixed zoom, with the cameras and the world state of every frame.
#pragma once

#include <string>

#include "core/geometry/head_ik.h"
#include "core/geometry/stereo_cameras.h"
#include "core/sim/stereo_rig.h"

namespace ag::testing {

class SimFaceScene {
 public:
  SimFaceScene(const std::string& scenario, double zoom)
      : scenario_(sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/" + scenario)),
        world_(scenario_, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png"),
        kin_(sim::ScenarioKinematics(scenario_)),
        rig_(world_, kin_, sim::ScenarioCamera(scenario_)),
        k_(rig_.Intrinsics(zoom)),
        zoom_(zoom) {}

  struct Frame {
    sim::StereoImages images;
    StereoCameras cameras;
    sim::WorldState state;
  };
  Frame At(int i) {
    Frame f;
    const double t = i / scenario_.frame_rate_hz;
    f.state = world_.StateAt(t);
    const IkResult ik = SolveFixationIk(kin_, f.state.person.HeadOrigin());
    f.images = rig_.Render(t, ik.joints, zoom_, i);
    f.cameras = StereoCameras::FromHead(kin_, ik.joints, k_, k_);
    return f;
  }
  int Frames(double seconds) const { return static_cast<int>(seconds * scenario_.frame_rate_hz); }
  const sim::World& World() const { return world_; }

 private:
  sim::Scenario scenario_;
  sim::World world_;
  HeadKinematics kin_;
  sim::StereoRig rig_;
  CameraIntrinsics k_;
  double zoom_;
};

}  // namespace ag::testing
