// The three-axis constant-velocity Kalman filter matches a textbook 6-state Kalman filter written
// out with full matrices, smooths a noisy straight walk, and follows the paper's Fig. 8 sigmas.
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
