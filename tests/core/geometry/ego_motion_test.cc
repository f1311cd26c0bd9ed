#include "core/geometry/ego_motion.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/geometry/rotation.h"
#include "tests/support/test_util.h"

namespace ag {
namespace {

using ag::testing::NearVec;

JointState RandomJoints(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  return {u(rng), u(rng), u(rng), u(rng)};
}
JointRates RandomRates(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  return {u(rng), u(rng), u(rng), u(rng)};
}
JointState Step(const JointState& q, const JointRates& r, double dt) {
  return {q.pan_rad + r.pan_rad_s * dt, q.tilt_rad + r.tilt_rad_s * dt,
          q.left_vergence_rad + r.left_vergence_rad_s * dt,
          q.right_vergence_rad + r.right_vergence_rad_s * dt};
}

TEST(EgoMotionTest, AngularVelocityMatchesEq8InTheJointFrame) {
  auto rng = ag::testing::MakeRng(30);
  for (int i = 0; i < 100; ++i) {
    const JointState q = RandomJoints(rng);
    const JointRates r = RandomRates(rng);
    for (Eye eye : {Eye::kLeft, Eye::kRight}) {
      const Eigen::Vector3d optical = CameraAngularVelocity(q, r, eye);
      const Eigen::Vector3d joint_frame = PaperEq8AngularVelocity(q, r, eye);
      // Optical frame = joint frame turned 180 deg about z.
      EXPECT_TRUE(NearVec(
          optical, Eigen::Vector3d(-joint_frame.x(), -joint_frame.y(), joint_frame.z()), 1e-12));
    }
  }
}

TEST(EgoMotionTest, AngularVelocityMatchesFiniteDifferencesOfCameraOrientation) {
  const HeadKinematics kin;
  auto rng = ag::testing::MakeRng(31);
  const double dt = 1e-6;
  for (int i = 0; i < 100; ++i) {
    const JointState q = RandomJoints(rng);
    const JointRates r = RandomRates(rng);
    for (Eye eye : {Eye::kLeft, Eye::kRight}) {
      const Eigen::Matrix3d r0 = kin.WorldFromCamera(Step(q, r, -dt), eye).linear();
      const Eigen::Matrix3d r1 = kin.WorldFromCamera(Step(q, r, dt), eye).linear();
      // R1 = R0 exp([w_cam] 2dt) for a body-frame angular velocity w_cam.
      const Eigen::AngleAxisd delta(r0.transpose() * r1);
      const Eigen::Vector3d omega = delta.axis() * delta.angle() / (2 * dt);
      EXPECT_TRUE(NearVec(omega, CameraAngularVelocity(q, r, eye), 1e-5));
    }
  }
}

// Finite-difference image velocity of a static world point under the joint motion.
Eigen::Vector2d NumericFlow(const HeadKinematics& kin, const CameraIntrinsics& k,
                            const JointState& q, const JointRates& r, Eye eye,
                            const Eigen::Vector3d& p_world) {
  const double dt = 1e-6;
  const auto a = k.Project(kin.WorldFromCamera(Step(q, r, -dt), eye).inverse() * p_world);
  const auto b = k.Project(kin.WorldFromCamera(Step(q, r, dt), eye).inverse() * p_world);
  return (*b - *a) / (2 * dt);
}

TEST(EgoMotionTest, RotationalFlowIsExactForPureRotation) {
  // Ideal head, vergence only: the camera rotates about its own optical centre, so the image
  // motion is purely rotational at any depth, with and without lens distortion.
  const HeadKinematics kin(HeadGeometry::Ideal(0.3));
  auto rng = ag::testing::MakeRng(32);
  std::uniform_real_distribution<double> ux(-0.3, 0.3), uz(0.5, 3.0);
  for (double k1 : {0.0, -0.2}) {
    CameraIntrinsics k;
    k.k1 = k1;
    for (int i = 0; i < 100; ++i) {
      JointState q;
      q.left_vergence_rad = -0.1;
      const JointRates r{0, 0, 1.5, 0};
      const Eigen::Isometry3d wc = kin.WorldFromCamera(q, Eye::kLeft);
      const double z = uz(rng);
      const Eigen::Vector3d p = wc * Eigen::Vector3d(ux(rng) * z, ux(rng) * z, z);
      const auto px = k.Project(wc.inverse() * p);
      ASSERT_TRUE(px);
      const Eigen::Vector2d predicted =
          RotationalImageFlow(k, *px, CameraAngularVelocity(q, r, Eye::kLeft));
      const Eigen::Vector2d numeric = NumericFlow(kin, k, q, r, Eye::kLeft, p);
      // Finite differences with dt = 1e-6 s are good to ~1e-3 px/s on flows of ~400 px/s.
      EXPECT_TRUE(NearVec(predicted, numeric, 1e-2)) << "k1 " << k1;
    }
  }
}

TEST(EgoMotionTest, TranslationalPartIsNegligibleOnlyForADistantScene) {
  // Default head: pan and tilt also translate the optical centres (0.15 m, 0.10 m, 0.03 m
  // offsets). For a background 20 m away the rotational field explains the image motion to about
  // 1%; at 0.5 m the neglected translation is tens of percent -- why section 3.1.1 needs v_min.
  const HeadKinematics kin;
  const CameraIntrinsics k;
  const JointState q{0.1, -0.05, -0.08, 0.08};
  const JointRates r{1.0, 0.5, 0, 0};
  const Eigen::Isometry3d wc = kin.WorldFromCamera(q, Eye::kRight);
  const Eigen::Vector3d ray(0.2, -0.1, 1.0);
  const Eigen::Vector2d px = *k.Project(ray);
  const Eigen::Vector2d predicted =
      RotationalImageFlow(k, px, CameraAngularVelocity(q, r, Eye::kRight));
  const double far_err =
      (NumericFlow(kin, k, q, r, Eye::kRight, wc * (ray * 20.0)) - predicted).norm() /
      predicted.norm();
  const double near_err =
      (NumericFlow(kin, k, q, r, Eye::kRight, wc * (ray * 0.5)) - predicted).norm() /
      predicted.norm();
  EXPECT_LT(far_err, 0.02);
  EXPECT_GT(near_err, 0.1);
}

TEST(EgoMotionTest, NoMotionNoFlow) {
  const CameraIntrinsics k;
  EXPECT_TRUE(NearVec(RotationalImageFlow(k, {10, 200}, Eigen::Vector3d::Zero()),
                      Eigen::Vector2d::Zero(), 0));
  // A pure pan of 1 rad/s at zero joints moves the image centre by f px/s horizontally.
  const Eigen::Vector3d w = CameraAngularVelocity({}, {1.0, 0, 0, 0}, Eye::kLeft);
  const Eigen::Vector2d v = RotationalImageFlow(k, {k.cx, k.cy}, w);
  EXPECT_NEAR(std::abs(v.x()), k.fx, 1e-9);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
  EXPECT_GT(v.x(), 0.0);  // panning left makes the scene slide right in the image
}

}  // namespace
}  // namespace ag
