#include "core/geometry/head_kinematics.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/geometry/camera_model.h"
#include "core/geometry/rotation.h"
#include "core/util/check.h"
#include "tests/support/test_util.h"

namespace ag {
namespace {

using ag::testing::NearVec;

TEST(SymmetricKinematicsTest, Eq2MatchesHandComputedValues) {
  // b = 0.3 m, pan 10 deg, tilt -5 deg, theta_c 6 deg: D = b / (2 tan theta_c) = 1.42715 m,
  // x = D sin(10) cos(-5), y = -D sin(-5), z = D cos(10) cos(-5).
  const Eigen::Vector3d p =
      SymmetricForwardKinematics({DegToRad(10), DegToRad(-5), DegToRad(6)}, 0.3);
  EXPECT_TRUE(NearVec(p, Eigen::Vector3d(0.24687977, 0.12438473, 1.40012473), 1e-8));
  EXPECT_THROW(SymmetricForwardKinematics({0, 0, 0}, 0.3), CheckError);
}

TEST(SymmetricKinematicsTest, Eq3MatchesHandComputedValues) {
  // Point (0.1, -0.05, 1.0), b = 0.3: pan = atan(0.1), tilt = -atan(-0.05 cos(pan)),
  // theta_c = atan(0.3 cos(pan) cos(tilt) / 2).
  const auto j = SymmetricInverseKinematics({0.1, -0.05, 1.0}, 0.3);
  ASSERT_TRUE(j);
  EXPECT_NEAR(j->pan_rad, 0.0996686525, 1e-10);
  EXPECT_NEAR(j->tilt_rad, 0.0497108710, 1e-10);
  EXPECT_NEAR(j->vergence_rad, 0.1479814607, 1e-10);
  EXPECT_FALSE(SymmetricInverseKinematics({0.1, 0.0, -1.0}, 0.3));  // behind the head
}

TEST(SymmetricKinematicsTest, Eq2InvertsEq3) {
  auto rng = ag::testing::MakeRng(10);
  std::uniform_real_distribution<double> ux(-1.0, 1.0), uy(-0.5, 0.5), uz(0.3, 4.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
    const auto j = SymmetricInverseKinematics(p, 0.3);
    ASSERT_TRUE(j);
    EXPECT_TRUE(NearVec(SymmetricForwardKinematics(*j, 0.3), p, 1e-12));
  }
}

TEST(HeadKinematicsTest, IdealChainReproducesEq2) {
  const HeadKinematics kin(HeadGeometry::Ideal(0.3));
  const SymmetricJoints j{DegToRad(-20), DegToRad(12), DegToRad(8)};
  const auto f = kin.FixationPoint(j.ToJointState());
  ASSERT_TRUE(f);
  EXPECT_TRUE(NearVec(f->point_in_world, SymmetricForwardKinematics(j, 0.3), 1e-12));
  EXPECT_LT(f->gap_m, 1e-12);
}

TEST(HeadKinematicsTest, FrameConventions) {
  const HeadKinematics kin(HeadGeometry::Ideal(0.3));
  const JointState zero;
  // Left camera sits at +x (x points left), optical axis forward, image x right, image y down.
  EXPECT_TRUE(NearVec(kin.CameraCentre(zero, Eye::kLeft), Eigen::Vector3d(0.15, 0, 0), 1e-15));
  EXPECT_TRUE(NearVec(kin.CameraCentre(zero, Eye::kRight), Eigen::Vector3d(-0.15, 0, 0), 1e-15));
  EXPECT_TRUE(NearVec(kin.OpticalAxis(zero, Eye::kLeft), Eigen::Vector3d(0, 0, 1), 1e-15));
  const Eigen::Isometry3d world_from_left = kin.WorldFromCamera(zero, Eye::kLeft);
  const CameraIntrinsics k;
  // A point up and to the left of the left camera appears up (v < cy) and left (u < cx).
  const auto px = k.Project(world_from_left.inverse() * Eigen::Vector3d(0.5, 0.2, 2.0));
  ASSERT_TRUE(px);
  EXPECT_LT(px->x(), k.cx);
  EXPECT_LT(px->y(), k.cy);
  // Positive pan turns the cameras left (+x); positive tilt looks down (-y).
  JointState q;
  q.pan_rad = 0.3;
  EXPECT_GT(kin.OpticalAxis(q, Eye::kLeft).x(), 0.2);
  q = JointState();
  q.tilt_rad = 0.3;
  EXPECT_LT(kin.OpticalAxis(q, Eye::kRight).y(), -0.2);
  // Parallel axes have no fixation point; diverging axes neither.
  EXPECT_FALSE(kin.FixationPoint(zero));
  EXPECT_FALSE(kin.FixationPoint(SymmetricJoints{0, 0, -0.05}.ToJointState()));
}

TEST(HeadKinematicsTest, OffsetsMoveTheOpticalCentres) {
  const HeadGeometry g = HeadGeometry::Default();
  ASSERT_FALSE(g.IsIdeal());
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();
  world_from_base.translation() = Eigen::Vector3d(0, 1.2, 0);  // head on a 1.2 m stand
  const HeadKinematics kin(g, world_from_base);
  const JointState zero;
  EXPECT_TRUE(NearVec(kin.CameraCentre(zero, Eye::kLeft), Eigen::Vector3d(0.15, 1.3, 0.03), 1e-15));
  // Tilting down by 90 deg would swing the cameras' 3 cm forward offset to below the tilt axis.
  JointState q;
  q.tilt_rad = kPi / 2;
  EXPECT_TRUE(NearVec(kin.CameraCentre(q, Eye::kRight), Eigen::Vector3d(-0.15, 1.27, 0.0), 1e-12));
  // Rotating a vergence joint moves that camera's centre on a 3 cm circle about its axis.
  q = JointState();
  q.right_vergence_rad = kPi / 2;
  EXPECT_TRUE(NearVec(kin.CameraCentre(q, Eye::kRight), Eigen::Vector3d(-0.12, 1.3, 0.0), 1e-12));
}

// A mounting rotation turns the optical frame about the vergence frame's axes: a rotation about
// the vergence y axis is the same as a vergence angle; one about x pitches the camera; too large
// or not finite is refused.
TEST(HeadKinematicsTest, MountingRotationTurnsTheCamera) {
  HeadGeometry g = HeadGeometry::Default();
  g.left_camera_rotation = Eigen::Vector3d(0.0, DegToRad(2.0), 0.0);
  const HeadKinematics mounted(g);
  const HeadKinematics plain(HeadGeometry::Default());
  JointState q;
  q.left_vergence_rad = DegToRad(2.0);
  const Eigen::Vector3d axis = mounted.OpticalAxis(JointState{}, Eye::kLeft);
  EXPECT_TRUE(NearVec(axis, plain.OpticalAxis(q, Eye::kLeft), 1e-12));
  // The centre stays where its offset puts it (the rotation is about the optical centre).
  EXPECT_TRUE(NearVec(mounted.CameraCentre(JointState{}, Eye::kLeft),
                      plain.CameraCentre(JointState{}, Eye::kLeft), 1e-12));
  g.left_camera_rotation = Eigen::Vector3d(DegToRad(1.0), 0.0, 0.0);  // as tilt: looks down
  EXPECT_LT(HeadKinematics(g).OpticalAxis(JointState{}, Eye::kLeft).y(), -0.017);
  EXPECT_FALSE(g.IsIdeal());
  g.left_camera_rotation = Eigen::Vector3d(DegToRad(31.0), 0.0, 0.0);
  EXPECT_FALSE(g.Check());
  g.left_camera_rotation = Eigen::Vector3d(std::nan(""), 0.0, 0.0);
  EXPECT_FALSE(g.Check());
}

TEST(HeadKinematicsTest, LimitsAreCheckedAndClamped) {
  const HeadKinematics kin;
  JointState q;
  EXPECT_TRUE(kin.WithinLimits(q));
  q.pan_rad = 2.0;            // beyond +90 deg
  q.left_vergence_rad = 0.5;  // diverging beyond 10 deg
  EXPECT_FALSE(kin.WithinLimits(q));
  const JointState c = kin.Clamp(q);
  EXPECT_DOUBLE_EQ(c.pan_rad, kPi / 2);
  EXPECT_DOUBLE_EQ(c.left_vergence_rad, DegToRad(10));
  q = JointState();
  q.tilt_rad = std::nan("");
  EXPECT_FALSE(kin.WithinLimits(q));
  HeadGeometry bad;
  bad.baseline_m = -0.1;
  EXPECT_THROW(HeadKinematics{bad}, CheckError);
}

}  // namespace
}  // namespace ag
