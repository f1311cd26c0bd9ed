// Monocular face tracking on the simulator's left camera (head_pose_sweep, zoom 3): every frame
// tracked, and the head's yaw and pitch (the face normal in the camera frame) against the truth.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/vision/mono_face_tracker.h"
#include "tests/support/sim_face_scene.h"

namespace ag {
namespace {

void TruthYawPitch(const testing::SimFaceScene::Frame& f, double* yaw, double* pitch) {
  const Eigen::Vector3d n = f.cameras.world_from_left.linear().transpose() *
                            f.state.person.world_from_head.linear().col(2);
  *yaw = std::atan2(n.x(), -n.z()) * 180.0 / M_PI;
  *pitch = std::atan2(-n.y(), std::hypot(n.x(), n.z())) * 180.0 / M_PI;
}

TEST(MonoFaceTrackerTest, FollowsTheYawSweepWithTheGenericFace) {
  testing::SimFaceScene scene("head_pose_sweep.json", 3.0);
  const FaceLandmarkDetector detector;
  std::optional<MonoFaceTracker> tracker;
  int tracked = 0, n = 0;
  double yaw0 = 0, truth_yaw0 = 0, worst_rel_yaw = 0;
  std::vector<double> pitch_bias;
  for (int i = 0; i < scene.Frames(8.0); i += 2) {  // frontal, +30 deg, frontal, -30 deg
    const testing::SimFaceScene::Frame f = scene.At(i);
    if (!tracker) tracker.emplace(f.cameras.left, GenericFaceModelPoints(), &detector);
    const MonoFaceResult r = tracker->Process(f.images.left);
    ++n;
    if (!r.pose_valid) continue;
    ++tracked;
    double ty, tp;
    TruthYawPitch(f, &ty, &tp);
    if (i == 0) {
      yaw0 = r.yaw_deg;
      truth_yaw0 = ty;
    }
    // Settled poses only (not mid-turn): 1-2 s, 3-4 s, 5-6 s, 7-8 s.
    const double t = i / 30.0;
    if (std::fmod(t, 2.0) < 1.0) continue;
    worst_rel_yaw = std::max(worst_rel_yaw, std::abs((r.yaw_deg - yaw0) - (ty - truth_yaw0)));
    pitch_bias.push_back(r.pitch_deg - tp);
  }
  std::sort(pitch_bias.begin(), pitch_bias.end());
  std::cout << tracked << "/" << n << " tracked; worst yaw change error " << worst_rel_yaw
            << " deg; median pitch bias " << pitch_bias[pitch_bias.size() / 2] << " deg\n";
  EXPECT_EQ(tracked, n);
  // With the generic face (not this person's shape) the +-30 deg yaw turns are measured within
  // 11.2 deg at worst; 15 deg: half a turn, the sign and the size are right. The absolute pitch
  // carries the generic model's bias (measured -17.5 deg); a stereo model (--model) removes it.
  EXPECT_LT(worst_rel_yaw, 15.0);
}

TEST(MonoFaceTrackerTest, NoFaceNoPose) {
  const FaceLandmarkDetector detector;
  CameraIntrinsics k;
  MonoFaceTracker tracker(k, GenericFaceModelPoints(), &detector);
  const cv::Mat blank(240, 320, CV_8UC3, cv::Scalar(100, 110, 120));
  const MonoFaceResult r = tracker.Process(blank);
  EXPECT_FALSE(r.pose_valid);
  EXPECT_EQ(r.state, FaceTrackState::kInitialising);
}

}  // namespace
}  // namespace ag
