// The three-axis constant-velocity Kalman filter matches a textbook 6-state Kalman filter written
// out with full matrices (position and velocity measurements), smooths a noisy straight walk, and
// follows the paper's Fig. 8 sigmas.
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "core/estimation/kalman.h"
#include "core/util/check.h"

namespace ag {
namespace {

TEST(KalmanTest, MatchesAFullMatrixReferenceFilter) {
  const double sigma_v = 3.0;
  ConstantVelocityKalman3 kf(KalmanOptions{sigma_v});
  // Reference: state [x vx y vy z vz], F block-diagonal, Q = sigma_v [dt^4/4 dt^3/2; dt^3/2 dt^2].
  Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 6> p = Eigen::Matrix<double, 6, 6>::Zero();
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 0.05);
  const Eigen::Vector3d start(0.3, -0.1, 2.0), sigma0(0.5, 0.4, 0.2);
  kf.Reset(start, sigma0, 1.0);
  for (int i = 0; i < 3; ++i) {
    x(2 * i) = start(i);
    p(2 * i, 2 * i) = sigma0(i) * sigma0(i);
    p(2 * i + 1, 2 * i + 1) = 1.0;
  }
  for (int step = 0; step < 50; ++step) {
    const double dt = 1.0 / 30 + 0.002 * (step % 3);
    Eigen::Matrix<double, 6, 6> f = Eigen::Matrix<double, 6, 6>::Identity(), q;
    q.setZero();
    for (int i = 0; i < 3; ++i) {
      f(2 * i, 2 * i + 1) = dt;
      q.block<2, 2>(2 * i, 2 * i) << std::pow(dt, 4) / 4, std::pow(dt, 3) / 2, std::pow(dt, 3) / 2,
          dt * dt;
    }
    q *= sigma_v;
    x = f * x;
    p = f * p * f.transpose() + q;
    kf.Predict(dt);
    const Eigen::Vector3d m = start + Eigen::Vector3d(0.8, 0.0, -0.2) * step / 30.0 +
                              Eigen::Vector3d(n(rng), n(rng), n(rng));
    const Eigen::Vector3d sigma(0.3, 0.2, 0.1 + 0.01 * step);
    Eigen::Matrix<double, 3, 6> h = Eigen::Matrix<double, 3, 6>::Zero();
    for (int i = 0; i < 3; ++i) h(i, 2 * i) = 1;
    const Eigen::Matrix3d r = sigma.cwiseAbs2().asDiagonal();
    const Eigen::Matrix3d s = h * p * h.transpose() + r;
    const Eigen::Matrix<double, 6, 3> k = p * h.transpose() * s.inverse();
    x += k * (m - h * x);
    p = (Eigen::Matrix<double, 6, 6>::Identity() - k * h) * p;
    ASSERT_TRUE(kf.Update(m, sigma));
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(kf.Position()(i), x(2 * i), 1e-12);
      EXPECT_NEAR(kf.Velocity()(i), x(2 * i + 1), 1e-12);
      EXPECT_NEAR(kf.PositionSigma()(i), std::sqrt(p(2 * i, 2 * i)), 1e-12);
    }
  }
}

TEST(KalmanTest, SmoothsANoisyWalk) {
  ConstantVelocityKalman3 kf(KalmanOptions{0.5});
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.10);
  double raw = 0, filtered = 0;
  int n = 0;
  for (int step = 0; step < 300; ++step) {
    const double t = step / 30.0;
    const Eigen::Vector3d truth(-1.2 + 0.83 * t, 0.4, 2.0);
    const Eigen::Vector3d m = truth + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    kf.Predict(1.0 / 30);
    kf.Update(m, Eigen::Vector3d::Constant(0.10));
    if (step >= 30) {
      raw += (m - truth).squaredNorm();
      filtered += (kf.Position() - truth).squaredNorm();
      ++n;
    }
  }
  const double raw_rmse = std::sqrt(raw / n), filtered_rmse = std::sqrt(filtered / n);
  std::printf("raw %.3f m, filtered %.3f m\n", raw_rmse, filtered_rmse);
  EXPECT_LT(filtered_rmse, 0.5 * raw_rmse);  // a straight walk is what the model assumes
  EXPECT_NEAR(kf.Velocity().x(), 0.83, 0.15);
}

TEST(KalmanTest, IgnoresNonFiniteMeasurements) {
  ConstantVelocityKalman3 kf;
  kf.Reset(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d::Constant(0.1));
  EXPECT_FALSE(kf.Update(Eigen::Vector3d(std::nan(""), 0, 2), Eigen::Vector3d::Constant(0.1)));
  EXPECT_FALSE(kf.Update(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0.1, 0, 0.1)));
  EXPECT_TRUE(kf.Position().allFinite());
  EXPECT_THROW(kf.Predict(-1.0), CheckError);
}

// A walker who stops: after StopMotion the filter holds the position instead of coasting on.
TEST(KalmanTest, StopMotionHoldsThePosition) {
  ConstantVelocityKalman3 kf;
  kf.Reset(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d::Constant(0.05));
  for (int i = 1; i <= 30; ++i) {  // 1 s at 0.8 m/s along x
    kf.Predict(1.0 / 30);
    kf.Update(Eigen::Vector3d(0.8 * i / 30, 0, 2), Eigen::Vector3d::Constant(0.05));
  }
  EXPECT_GT(kf.Velocity().x(), 0.5);
  const Eigen::Vector3d at = kf.Position();
  kf.StopMotion();
  EXPECT_EQ(kf.Velocity(), Eigen::Vector3d::Zero());
  EXPECT_EQ(kf.Position(), at);
  kf.Predict(1.0);
  EXPECT_LT((kf.Position() - at).norm(), 1e-12);
  EXPECT_THROW(kf.StopMotion(0.0), CheckError);
}

// A velocity measurement z = A v (the flow across a camera's line of sight) against the textbook
// update with full matrices, from a state with cross-axis covariance; and its use: with a wide
// position deviation (Fig. 8: half the field of view) the walk's velocity comes from the flow
// at once, where positions alone take many frames.
TEST(KalmanTest, VelocityMeasurementMatchesAFullMatrixReference) {
  ConstantVelocityKalman3 kf(KalmanOptions{2.0});
  kf.Reset(Eigen::Vector3d(0.2, 1.5, 2.0), Eigen::Vector3d(0.5, 0.4, 0.3), 1.0);
  // Reference state in the same order: [x y z vx vy vz].
  Eigen::Matrix<double, 6, 1> x;
  x << 0.2, 1.5, 2.0, 0, 0, 0;
  Eigen::Matrix<double, 6, 6> p = Eigen::Matrix<double, 6, 6>::Zero();
  p.diagonal() << 0.25, 0.16, 0.09, 1, 1, 1;
  const double pan = 0.5;  // a camera turned 0.5 rad: its x axis mixes world x and z
  Eigen::Matrix<double, 2, 3> a;
  a << 140 * std::cos(pan), 0, -140 * std::sin(pan), 0, 140, 0;  // px/s per m/s
  const Eigen::Vector3d truth(0.83, 0.0, 0.1);
  for (int step = 0; step < 20; ++step) {
    const double dt = 1.0 / 30;
    Eigen::Matrix<double, 6, 6> f = Eigen::Matrix<double, 6, 6>::Identity(), q;
    f.topRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * dt;
    const Eigen::Matrix3d i3 = Eigen::Matrix3d::Identity();
    q << i3 * std::pow(dt, 4) / 4, i3 * std::pow(dt, 3) / 2, i3 * std::pow(dt, 3) / 2, i3 * dt * dt;
    x = f * x;
    p = f * p * f.transpose() + 2.0 * q;
    kf.Predict(dt);
    // A position measurement first (cross terms appear), then the velocity.
    const Eigen::Vector3d m(0.2 + 0.83 * dt * step, 1.5, 2.0 + 0.1 * dt * step), sm(0.5, 0.4, 0.3);
    Eigen::Matrix<double, 3, 6> hp = Eigen::Matrix<double, 3, 6>::Zero();
    hp.leftCols<3>().setIdentity();
    Eigen::Matrix3d rp = sm.cwiseAbs2().asDiagonal();
    Eigen::Matrix<double, 6, 3> kp = p * hp.transpose() * (hp * p * hp.transpose() + rp).inverse();
    x += kp * (m - hp * x);
    p = (Eigen::Matrix<double, 6, 6>::Identity() - kp * hp) * p;
    ASSERT_TRUE(kf.Update(m, sm));
    const Eigen::Vector2d z = a * truth, sz(9.0, 9.0);
    Eigen::Matrix<double, 2, 6> hv = Eigen::Matrix<double, 2, 6>::Zero();
    hv.rightCols<3>() = a;
    Eigen::Matrix2d rv = sz.cwiseAbs2().asDiagonal();
    Eigen::Matrix<double, 6, 2> kv = p * hv.transpose() * (hv * p * hv.transpose() + rv).inverse();
    x += kv * (z - hv * x);
    p = (Eigen::Matrix<double, 6, 6>::Identity() - kv * hv) * p;
    ASSERT_TRUE(kf.UpdateVelocity(a, z, sz));
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(kf.Position()(i), x(i), 1e-9);
      EXPECT_NEAR(kf.Velocity()(i), x(3 + i), 1e-9);
      EXPECT_NEAR(kf.VelocitySigma()(i), std::sqrt(p(3 + i, 3 + i)), 1e-9);
    }
    if (step == 0) {
      // One frame: the velocity across this camera's line of sight is known to 9/140 m/s, along
      // it only from the (wide) positions.
      const Eigen::Vector3d across(std::cos(pan), 0, -std::sin(pan));
      EXPECT_NEAR(kf.Velocity().dot(across), truth.dot(across), 0.1);
    }
  }
  EXPECT_FALSE(kf.UpdateVelocity(a, Eigen::Vector2d(std::nan(""), 0), Eigen::Vector2d(1, 1)));
  EXPECT_FALSE(kf.UpdateVelocity(a, Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1)));
  ConstantVelocityKalman3 fresh;
  EXPECT_FALSE(fresh.UpdateVelocity(a, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)));
}

TEST(KalmanTest, FieldOfViewSigmasFollowFig8) {
  // 320x240, fx = fy = 277.128 (60 deg HFOV), baseline 0.2 m, person at 2 m.
  const Eigen::Vector3d s = FieldOfViewMeasurementSigmas(2.0, 320, 240, 277.128, 277.128, 0.2);
  EXPECT_NEAR(s.x(), 320 * 2.0 / (2 * 277.128), 1e-12);  // half the field of view's width
  EXPECT_NEAR(s.y(), 240 * 2.0 / (2 * 277.128), 1e-12);
  const double theta = std::atan(160 / 277.128), gamma = std::atan(2 * 2.0 / 0.2);
  EXPECT_NEAR(s.z(), 0.05 * std::abs(std::tan(gamma + theta) - std::tan(gamma - theta)), 1e-12);
  // Farther away, every deviation grows.
  const Eigen::Vector3d far = FieldOfViewMeasurementSigmas(3.0, 320, 240, 277.128, 277.128, 0.2);
  EXPECT_GT(far.x(), s.x());
  EXPECT_GT(far.y(), s.y());
}

}  // namespace
}  // namespace ag
