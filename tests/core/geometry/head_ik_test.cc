#include "core/geometry/head_ik.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/geometry/rotation.h"
#include "tests/support/test_util.h"

namespace ag {
namespace {

using ag::testing::NearVec;

// Random points a person-scale scene would hold: 0.5-3 m ahead, within +-35 deg pan / +-25 deg
// tilt.
Eigen::Vector3d RandomReachablePoint(std::mt19937& rng, const Eigen::Vector3d& centre) {
  std::uniform_real_distribution<double> range(0.5, 3.0), az(-0.6, 0.6), el(-0.4, 0.4);
  const double r = range(rng), a = az(rng), e = el(rng);
  return centre +
         r * Eigen::Vector3d(std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e));
}

void ExpectFkOfIkIsIdentity(const HeadKinematics& kin, const Eigen::Vector3d& centre,
                            unsigned salt) {
  auto rng = ag::testing::MakeRng(salt);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p = RandomReachablePoint(rng, centre);
    const IkResult ik = SolveFixationIk(kin, p);
    ASSERT_TRUE(ik.ok()) << IkStatusName(ik.status) << " " << ik.message << " for "
                         << p.transpose();
    EXPECT_TRUE(kin.WithinLimits(ik.joints));
    EXPECT_NEAR(ik.joints.left_vergence_rad, -ik.joints.right_vergence_rad, 1e-8);
    const auto f = kin.FixationPoint(ik.joints);
    ASSERT_TRUE(f);
    // accept_error_rad = 1e-5 at up to 3 m moves the fixation by at most ~3e-5 m sideways; along
    // the line of sight the depth error grows by range/baseline, so allow 1e-3 m.
    EXPECT_TRUE(NearVec(f->point_in_world, p, 1e-3));
    EXPECT_LT(f->gap_m, 1e-4);
    EXPECT_LE(ik.max_error_rad, 1e-5);
  }
}

TEST(HeadIkTest, FkOfIkIsIdentityForTheIdealHead) {
  ExpectFkOfIkIsIdentity(HeadKinematics(HeadGeometry::Ideal(0.3)), Eigen::Vector3d::Zero(), 20);
}

TEST(HeadIkTest, FkOfIkIsIdentityForTheOffsetHead) {
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();
  world_from_base.translation() = Eigen::Vector3d(0.2, 1.1, -0.1);
  world_from_base.linear() = RotY(0.2);
  const HeadKinematics kin(HeadGeometry::Default(), world_from_base);
  ExpectFkOfIkIsIdentity(kin, world_from_base * Eigen::Vector3d(0, 0.1, 0), 21);
}

TEST(HeadIkTest, NumericIkAgreesWithEq3OnTheIdealHead) {
  const HeadKinematics kin(HeadGeometry::Ideal(0.3));
  const Eigen::Vector3d p(0.1, -0.05, 1.0);
  const IkResult ik = SolveFixationIk(kin, p, JointState{});
  ASSERT_TRUE(ik.ok()) << ik.message;
  const SymmetricJoints closed = *SymmetricInverseKinematics(p, 0.3);
  EXPECT_NEAR(ik.joints.pan_rad, closed.pan_rad, 1e-6);
  EXPECT_NEAR(ik.joints.tilt_rad, closed.tilt_rad, 1e-6);
  EXPECT_NEAR(ik.joints.right_vergence_rad, closed.vergence_rad, 1e-6);
}

TEST(HeadIkTest, HoldPanSolvesWithAsymmetricVergence) {
  const HeadKinematics kin;
  JointState start;
  start.pan_rad = 0.05;
  IkOptions options;
  options.redundancy = IkRedundancy::kHoldPan;
  const Eigen::Vector3d p(0.3, 0.0, 1.2);
  const IkResult ik = SolveFixationIk(kin, p, start, options);
  ASSERT_TRUE(ik.ok()) << ik.message;
  EXPECT_NEAR(ik.joints.pan_rad, 0.05, 1e-9);
  EXPECT_GT(std::abs(ik.joints.left_vergence_rad + ik.joints.right_vergence_rad), 0.1);
  EXPECT_TRUE(NearVec(kin.FixationPoint(ik.joints)->point_in_world, p, 1e-4));
}

TEST(HeadIkTest, UnreachablePointsAreReported) {
  const HeadKinematics kin;
  EXPECT_EQ(SolveFixationIk(kin, {0.0, 0.0, -1.0}).status, IkStatus::kBehindHead);
  // 5 cm in front needs about 70 deg of vergence; the limit is 45 deg.
  const IkResult close = SolveFixationIk(kin, {0.0, 0.1, 0.08});
  EXPECT_EQ(close.status, IkStatus::kJointLimit) << close.message;
  EXPECT_TRUE(kin.WithinLimits(close.joints));
  EXPECT_NE(close.message.find("vergence"), std::string::npos) << close.message;
  // 60 deg below the head: tilt limit 45 deg.
  const IkResult low = SolveFixationIk(kin, {0.0, -1.7, 1.0});
  EXPECT_EQ(low.status, IkStatus::kJointLimit) << low.message;
  EXPECT_NE(low.message.find("tilt"), std::string::npos) << low.message;
  EXPECT_FALSE(SolveFixationIk(kin, {std::nan(""), 0.0, 1.0}).ok());
}

TEST(HeadIkTest, CamerasAtDifferentHeightsCannotFixateExactly) {
  HeadGeometry g = HeadGeometry::Ideal(0.3);
  g.left_camera_offset_m = Eigen::Vector3d(0.0, 0.01, 0.0);  // left camera 1 cm higher
  const HeadKinematics kin(g);
  const IkResult ik = SolveFixationIk(kin, {0.0, 0.0, 1.0});
  EXPECT_EQ(ik.status, IkStatus::kNotConverged) << ik.message;
  EXPECT_GT(ik.max_error_rad, 1e-3);  // about half of atan(0.01 / 1.0)
  EXPECT_LT(ik.max_error_rad, 1e-2);
}

// A calibrated head: the right camera pitched 0.1 deg against the left. Its axes meet nowhere
// near 1 m, so the best fixation splits the vertical error between the cameras and is accepted.
TEST(HeadIkTest, ASmallRelativePitchIsAcceptedAsTheHeadsSkew) {
  HeadGeometry g = HeadGeometry::Default();
  g.right_camera_rotation = Eigen::Vector3d(DegToRad(0.1), 0.0, 0.0);
  const HeadKinematics kin(g);
  const Eigen::Vector3d target(0.1, 1.1, 1.0);
  const IkResult ik = SolveFixationIk(kin, target);
  ASSERT_EQ(ik.status, IkStatus::kOk) << ik.message;
  EXPECT_FALSE(ik.message.empty());  // says the axes cannot meet
  // Each camera is off by about half the relative pitch (0.05 deg = 8.7e-4 rad), no more.
  EXPECT_GT(ik.max_error_rad, 5e-4);
  EXPECT_LT(ik.max_error_rad, 1.2e-3);
  // Horizontally both cameras are on the target: it projects onto each image's centre column.
  for (Eye eye : {Eye::kLeft, Eye::kRight}) {
    const Eigen::Vector3d p = kin.WorldFromCamera(ik.joints, eye).inverse() * target;
    EXPECT_LT(std::abs(p.x() / p.z()), 1e-5);
  }
  // With skew not accepted the same head reports what it is.
  IkOptions strict;
  strict.skew_accept_rad = 0.0;
  EXPECT_EQ(SolveFixationIk(kin, target, strict).status, IkStatus::kNotConverged);
}

}  // namespace
}  // namespace ag
