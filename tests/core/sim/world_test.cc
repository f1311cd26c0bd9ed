#include "core/sim/world.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "core/geometry/rotation.h"
#include "core/sim/ground_truth.h"
#include "core/sim/stereo_rig.h"
#include "tests/support/test_util.h"

namespace ag::sim {
namespace {

const std::string kFace = std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png";
Scenario Load(const std::string& name) {
  return LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/" + name + ".json");
}

TEST(WorldTest, FaceFeaturesAreWhereAFaceHasThem) {
  const World world(Load("look_at_cup"), kFace);
  const PersonModel& m = world.Person();
  // Interpupillary distance about 64 mm; eyes level; mouth 50-80 mm below the eyes; corners in
  // front of the eyeball centres.
  EXPECT_NEAR((m.LeftEyeCentre() - m.RightEyeCentre()).norm(), 0.064, 0.004);
  EXPECT_NEAR(m.LeftEyeCentre().y(), m.RightEyeCentre().y(), 1e-9);
  EXPECT_NEAR(0.5 * (m.LeftEyeCentre() + m.RightEyeCentre()).norm(), 0.0, 1e-12);  // head origin
  EXPECT_GT(m.Features()[kLeftEyeOuter].x(), m.Features()[kLeftEyeInner].x());  // x = person's left
  EXPECT_LT(m.Features()[kRightEyeOuter].x(), m.Features()[kRightEyeInner].x());
  for (int f : {kMouthRight, kMouthLeft}) {
    EXPECT_LT(m.Features()[f].y(), -0.05);
    EXPECT_GT(m.Features()[f].y(), -0.08);
  }
  // All on the front of the head, well ahead of the head ellipsoid's centre.
  for (int f = 0; f < kNumFaceFeatures; ++f)
    EXPECT_GT(m.Features()[f].z(), m.HeadCentre().z() + 0.05);
}

TEST(WorldTest, PersonLooksAtTheHeadThenAtTheCup) {
  const World world(Load("look_at_cup"), kFace);
  const WorldState early = world.StateAt(1.0);
  ASSERT_TRUE(early.person.present);
  EXPECT_EQ(early.person.gaze_target_id, "head");
  const WorldState later = world.StateAt(5.0);
  EXPECT_EQ(later.person.gaze_target_id, "cup");
  // Both eyes point at the cup within the fixation jitter (0.3 deg std, bounded by ~1 deg).
  const Eigen::Vector3d cup = later.objects[0].centre_m;
  const Eigen::Vector3d right_eye = later.person.world_from_head * world.Person().RightEyeCentre();
  const double err = std::acos(
      std::clamp(later.person.right_eye_gaze.dot((cup - right_eye).normalized()), -1.0, 1.0));
  EXPECT_LT(RadToDeg(err), 1.0);
  // The combined gaze ray lands on the cup's surface.
  const auto hit = world.CastRay(later, later.person.HeadOrigin(), later.person.GazeDirection());
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->id, "cup");
  EXPECT_LT((hit->point_m - cup).norm(), 0.06);  // a surface point of a 4 cm radius, 10 cm tall cup
}

TEST(WorldTest, WavingRaisesTheHandAndWalkingMovesThePerson) {
  const World world(Load("wave_and_walk"), kFace);
  const Scenario& s = world.GetScenario();
  ASSERT_FALSE(s.person.waves.empty());
  const Wave& w = s.person.waves[0];
  const WorldState before = world.StateAt(std::max(0.0, w.start_s - 0.5));
  const WorldState during = world.StateAt(0.5 * (w.start_s + w.end_s));
  EXPECT_FALSE(before.person.waving);
  EXPECT_TRUE(during.person.waving);
  const Eigen::Vector3d& hand =
      w.hand == "left" ? during.person.left_hand_m : during.person.right_hand_m;
  EXPECT_GT(hand.y(), during.person.HeadOrigin().y() - 0.1);  // raised to about head height
  const WorldState end = world.StateAt(s.duration_s);
  EXPECT_GT((end.person.world_from_body.translation() - during.person.world_from_body.translation())
                .norm(),
            0.5);
}

TEST(WorldTest, DistractorsOnlyHasNoPersonButAMovingObject) {
  const World world(Load("distractors_only"), kFace);
  const WorldState a = world.StateAt(0.0), b = world.StateAt(0.5);  // a quarter swing
  EXPECT_FALSE(a.person.present);
  bool moved = false;
  for (std::size_t i = 0; i < a.objects.size(); ++i)
    moved |= (a.objects[i].centre_m - b.objects[i].centre_m).norm() > 0.01;
  EXPECT_TRUE(moved);
}

TEST(WorldTest, GroundTruthProjectsTheFixatedFaceToTheImageCentre) {
  const Scenario s = Load("look_at_cup");
  const World world(s, kFace);
  const HeadKinematics kin = ScenarioKinematics(s);
  const JointState q = InitialJoints(world, kin);
  const CameraIntrinsics k = ScenarioCamera(s).AtZoom(1.0);
  const FrameTruth t = ComputeTruth(world, world.StateAt(0.0), 0, kin, q, 1.0, k, k);
  ASSERT_TRUE(t.left.head_origin.in_image);
  EXPECT_TRUE(ag::testing::NearVec(t.left.head_origin.pixel, Eigen::Vector2d(k.cx, k.cy), 1e-3));
  EXPECT_TRUE(ag::testing::NearVec(t.right.head_origin.pixel, Eigen::Vector2d(k.cx, k.cy), 1e-3));
  const std::string json = TruthToJsonLine(t);
  for (const char* key : {"\"frame\"", "\"head\"", "\"gaze\"", "\"looked_at_object_id\"",
                          "\"hands_m\"", "\"objects\"", "\"features_px\"", "\"right_eye_outer\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
}

}  // namespace
}  // namespace ag::sim

namespace ag::sim {
namespace {

TEST(StereoRigTest, SameScenarioAndSeedGiveBitIdenticalImages) {
  const Scenario s = Load("three_objects");
  auto render = [&](const Scenario& scenario, int frame) {
    const World world(scenario, kFace);
    const HeadKinematics kin = ScenarioKinematics(scenario);
    StereoRig rig(world, kin, ScenarioCamera(scenario));
    return rig.Render(frame / scenario.frame_rate_hz, InitialJoints(world, kin), 1.0, frame);
  };
  const StereoImages a = render(s, 75), b = render(s, 75);
  EXPECT_EQ(cv::norm(a.left, b.left, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.right, b.right, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.left, a.right, cv::NORM_INF), 0.0);  // the two cameras differ
  Scenario other = s;
  other.seed = s.seed + 1;  // another seed: other sensor noise
  const StereoImages c = render(other, 75);
  EXPECT_GT(cv::norm(a.left, c.left, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace ag::sim

namespace ag::sim {
namespace {

TEST(StereoRigTest, MotionBlurSmearsMovingObjectsOnly) {
  Scenario s = Load("distractors_only");
  s.noise.image_sigma = 0.0;
  auto render = [&](bool blur) {
    Scenario v = s;
    v.noise.motion_blur = blur;
    v.noise.exposure_s = 0.05;
    const World world(v, kFace);
    const HeadKinematics kin = ScenarioKinematics(v);
    StereoRig rig(world, kin, ScenarioCamera(v));
    return rig.Render(0.5, InitialJoints(world, kin), 1.0, 0).left;  // the ball at full speed
  };
  const cv::Mat sharp = render(false), blurred = render(true);
  cv::Mat diff;
  cv::absdiff(sharp, blurred, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  // The ball (0.08 m, ~1.3 m/s across) moves ~6 cm during the exposure: a band of changed pixels;
  // the static wall and table render the same (up to rounding of the averaged samples).
  EXPECT_GT(cv::countNonZero(diff > 20), 50);
  EXPECT_LT(cv::countNonZero(diff > 20), 3000);
  EXPECT_EQ(diff.at<uchar>(10, 10), 0);  // a static wall pixel
}

}  // namespace
}  // namespace ag::sim
