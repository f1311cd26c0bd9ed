// Gaze smoothing: the thesis's moving average of 5 applied twice equals a triangular 9-tap filter
// once full; the one-euro filter smooths a noisy fixation about as much while following a gaze
// shift with less lag.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/estimation/gaze_smoother.h"

namespace ag {
namespace {

GazeSample At(double t, double yaw_rad) {
  GazeSample s;
  s.t_s = t;
  s.origin_m = Eigen::Vector3d(0, 1.2, 1.0);
  s.direction = Eigen::Vector3d(std::sin(yaw_rad), 0, -std::cos(yaw_rad));
  return s;
}

double Yaw(const GazeSample& s) { return std::atan2(s.direction.x(), -s.direction.z()); }

TEST(GazeSmootherTest, MovingAverageTwiceIsTriangular) {
  GazeSmoother smoother(GazeSmootherOptions{GazeSmoothing::kMovingAverage5x2});
  std::vector<double> yaw;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  GazeSample out;
  for (int i = 0; i < 20; ++i) {
    yaw.push_back(u(rng));
    out = smoother.Add(At(i / 60.0, yaw.back()));
  }
  // The last output: weights 1,2,3,4,5,4,3,2,1 / 25 over the last 9 inputs (small angles: the
  // normalised mean direction is the mean yaw to second order).
  const int w[9] = {1, 2, 3, 4, 5, 4, 3, 2, 1};
  double expected = 0;
  for (int k = 0; k < 9; ++k) expected += w[k] * yaw[yaw.size() - 9 + k] / 25.0;
  EXPECT_NEAR(Yaw(out), expected, 1e-4);
}

TEST(GazeSmootherTest, OneEuroSmoothsFixationsAndFollowsShifts) {
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0.0, 0.02);  // ~1.1 deg of measurement noise
  auto run = [&](GazeSmoothing method, double* fixation_std, double* lag_s) {
    GazeSmoother smoother(GazeSmootherOptions{method});
    rng.seed(9);
    double sum2 = 0;
    int n = 0;
    *lag_s = -1;
    for (int i = 0; i < 240; ++i) {
      const double t = i / 60.0;
      const double truth = t < 2.0 ? 0.0 : 0.5;  // a 29 deg gaze shift at 2 s
      const GazeSample out = smoother.Add(At(t, truth + noise(rng)));
      if (t > 1.0 && t < 2.0) {
        sum2 += Yaw(out) * Yaw(out);
        ++n;
      }
      if (t >= 2.0 && *lag_s < 0 && Yaw(out) > 0.45) *lag_s = t - 2.0;
    }
    *fixation_std = std::sqrt(sum2 / n);
  };
  double raw_std, raw_lag, ma_std, ma_lag, euro_std, euro_lag;
  run(GazeSmoothing::kNone, &raw_std, &raw_lag);
  run(GazeSmoothing::kMovingAverage5x2, &ma_std, &ma_lag);
  run(GazeSmoothing::kOneEuro, &euro_std, &euro_lag);
  std::cout << "fixation std (rad): raw " << raw_std << ", moving average " << ma_std
            << ", one-euro " << euro_std << "; lag to 90% of a shift (s): moving average " << ma_lag
            << ", one-euro " << euro_lag << "\n";
  EXPECT_LT(ma_std, 0.6 * raw_std);
  EXPECT_LT(euro_std, 0.6 * raw_std);
  EXPECT_GT(ma_lag, 0.0);
  EXPECT_LE(euro_lag, ma_lag);
}

}  // namespace
}  // namespace ag
