// The pixel refinement of the head pose: exact on exact pixels from a rough start, more accurate
// than the spring fit on triangulated points under pixel noise (the reason it exists), robust to
// one mismatched feature, and it refuses degenerate input.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/estimation/pose_fit.h"
#include "core/estimation/stereo_pose_refine.h"

namespace ag {
namespace {

// The face tracker's geometry: two cameras 14 cm apart verged on a face 1.1 m away, zoom 2.7.
StereoCameras Cameras() {
  StereoCameras c;
  c.left.fx = c.left.fy = 2.7 * 277.128;
  c.right = c.left;
  const double verge = std::atan(0.07 / 1.1);
  c.world_from_left.translation() = Eigen::Vector3d(-0.07, 0, 0);
  c.world_from_left.linear() =
      Eigen::AngleAxisd(verge, Eigen::Vector3d::UnitY()).toRotationMatrix();
  c.world_from_right.translation() = Eigen::Vector3d(0.07, 0, 0);
  c.world_from_right.linear() =
      Eigen::AngleAxisd(-verge, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return c;
}

// Four eye corners and two mouth corners (m, model frame; y down, z away from the cameras).
std::vector<Eigen::Vector3d> FacePoints() {
  return {{-0.045, 0.0, 0.008}, {-0.015, 0.0, 0.003}, {0.015, 0.0, 0.003},
          {0.045, 0.0, 0.008},  {-0.025, 0.07, 0.0},  {0.025, 0.07, 0.0}};
}

Eigen::Isometry3d FacePose(double yaw, double pitch, double roll) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
                   Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()))
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.01, -0.02, 1.1);
  return pose;
}

double RotationErrorDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180.0 / M_PI;
}

// The tracker's error model: the left match is off by e_l (sigma lateral_px), and the right
// match, a match of the found left patch, by the same e_l plus its own stereo error.
std::vector<StereoPoseObservation> Observe(const StereoCameras& cameras,
                                           const Eigen::Isometry3d& pose, double lateral_px,
                                           double stereo_px, std::mt19937* rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<StereoPoseObservation> obs;
  for (const Eigen::Vector3d& m : FacePoints()) {
    StereoPoseObservation o;
    o.model_m = m;
    const Eigen::Vector2d e_l = lateral_px * Eigen::Vector2d(unit(*rng), unit(*rng));
    const Eigen::Vector2d e_s = stereo_px * Eigen::Vector2d(unit(*rng), unit(*rng));
    o.left_px = *cameras.Project(Eye::kLeft, pose * m) + e_l;
    o.right_px = *cameras.Project(Eye::kRight, pose * m) + e_l + e_s;
    o.weight = 1.0;
    obs.push_back(o);
  }
  return obs;
}

TEST(StereoPoseRefineTest, ExactPixelsGiveTheExactPoseFromARoughStart) {
  const StereoCameras cameras = Cameras();
  std::mt19937 rng(1);
  for (double yaw : {-0.5, 0.0, 0.5})
    for (double pitch : {-0.35, 0.0, 0.35}) {
      const Eigen::Isometry3d truth = FacePose(yaw, pitch, 0.1);
      const auto obs = Observe(cameras, truth, 0.0, 0.0, &rng);
      // 5 deg and 2 cm off.
      Eigen::Isometry3d start = FacePose(yaw + 0.06, pitch - 0.05, 0.13);
      start.translation() += Eigen::Vector3d(0.01, 0.01, -0.015);
      const auto r = RefinePoseStereo(cameras, obs, start);
      ASSERT_TRUE(r.has_value());
      EXPECT_LT(RotationErrorDeg(r->world_from_model, truth), 1e-5);
      EXPECT_LT((r->world_from_model.translation() - truth.translation()).norm(), 1e-8);
      EXPECT_LT(r->rms_px, 1e-6);
    }
}

TEST(StereoPoseRefineTest, BeatsTheSpringFitOnTriangulatedPointsUnderPixelNoise) {
  // The refinement's own sigmas (0.3 px lateral, 0.1 px stereo): what it assumes of the tracker.
  const StereoCameras cameras = Cameras();
  std::mt19937 rng(2);
  double spring2 = 0, pixels2 = 0;
  const int trials = 1000;
  for (int t = 0; t < trials; ++t) {
    const Eigen::Isometry3d truth = FacePose(0.5 * std::sin(t), 0.3 * std::cos(t * 0.7), 0.05);
    const auto obs = Observe(cameras, truth, 0.3, 0.1, &rng);
    std::vector<Eigen::Vector3d> points;
    for (const auto& o : obs) points.push_back(cameras.Triangulate(o.left_px, o.right_px)->point);
    const auto spring = FitRigidPose(FacePoints(), points, std::vector<double>(6, 1.0));
    ASSERT_TRUE(spring.has_value());
    const auto refined = RefinePoseStereo(cameras, obs, spring->target_from_model);
    ASSERT_TRUE(refined.has_value());
    spring2 += std::pow(RotationErrorDeg(spring->target_from_model, truth), 2);
    pixels2 += std::pow(RotationErrorDeg(refined->world_from_model, truth), 2);
  }
  const double spring_rmse = std::sqrt(spring2 / trials), pixels_rmse = std::sqrt(pixels2 / trials);
  // The spring fit weighs a point's depth (here ~1.1 mm of noise) like its position across the
  // view (~0.45 mm). Measured 1.16 vs 0.98 deg; the paired difference over 1000
  // trials is far beyond its sampling error, so a 10% margin fails only if the weighting is lost.
  EXPECT_LT(pixels_rmse * 1.1, spring_rmse)
      << "spring " << spring_rmse << " pixels " << pixels_rmse;
  RecordProperty("spring_rmse_deg", std::to_string(spring_rmse));
  RecordProperty("pixel_rmse_deg", std::to_string(pixels_rmse));
  std::printf("rotation RMSE: spring fit %.3f deg, pixel refinement %.3f deg\n", spring_rmse,
              pixels_rmse);
}

TEST(StereoPoseRefineTest, OneMismatchedFeatureDoesNotDragThePose) {
  const StereoCameras cameras = Cameras();
  std::mt19937 rng(3);
  const Eigen::Isometry3d truth = FacePose(0.2, -0.1, 0.0);
  auto obs = Observe(cameras, truth, 0.0, 0.0, &rng);
  obs[4].left_px += Eigen::Vector2d(4.0, 0.0);  // a mouth corner 4 px off in both images
  obs[4].right_px += Eigen::Vector2d(4.0, 0.0);
  Eigen::Isometry3d plain_start = truth;
  StereoPoseRefineOptions no_huber;
  no_huber.huber = 1e9;
  const auto plain = RefinePoseStereo(cameras, obs, plain_start, no_huber);
  const auto huber = RefinePoseStereo(cameras, obs, plain_start);
  ASSERT_TRUE(plain && huber);
  EXPECT_LT(RotationErrorDeg(huber->world_from_model, truth),
            0.5 * RotationErrorDeg(plain->world_from_model, truth));
}

TEST(StereoPoseRefineTest, RefusesDegenerateInput) {
  const StereoCameras cameras = Cameras();
  std::mt19937 rng(4);
  const Eigen::Isometry3d truth = FacePose(0, 0, 0);
  auto obs = Observe(cameras, truth, 0.0, 0.0, &rng);
  auto two = obs;
  for (std::size_t i = 2; i < two.size(); ++i) two[i].weight = 0;
  EXPECT_FALSE(RefinePoseStereo(cameras, two, truth).has_value());
  auto nan = obs;
  nan[1].left_px.x() = NAN;
  EXPECT_FALSE(RefinePoseStereo(cameras, nan, truth).has_value());
  auto negative = obs;
  negative[0].weight = -1;
  EXPECT_FALSE(RefinePoseStereo(cameras, negative, truth).has_value());
  Eigen::Isometry3d behind = truth;
  behind.translation().z() = -1.0;
  EXPECT_FALSE(RefinePoseStereo(cameras, obs, behind).has_value());
}

}  // namespace
}  // namespace ag
