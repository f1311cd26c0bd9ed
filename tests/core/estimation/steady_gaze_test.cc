#include "core/estimation/steady_gaze.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/geometry/rotation.h"
#include "tests/support/test_util.h"

namespace ag {
namespace {

GazeSample Sample(double t, double yaw_deg, double pitch_deg, double confidence = 1.0) {
  GazeSample s;
  s.t_s = t;
  s.origin_m = Eigen::Vector3d(0, 1.2, 1.1);
  s.direction = GazeDirectionFromYawPitch(DegToRad(yaw_deg), DegToRad(pitch_deg));
  s.confidence = confidence;
  return s;
}

TEST(SteadyGazeTest, SigmaOfTwoEquallyWeightedValuesIsHalfTheirSpread) {
  SteadyGazeDetector d;
  d.Add(Sample(0.0, 10.0, 0.0));
  const SteadyGazeStatus s = d.Add(Sample(0.1, 20.0, 4.0));
  EXPECT_NEAR(s.sigma_yaw_deg, 5.0, 0.05);  // yaw is not quite linear in the direction at pitch 4
  EXPECT_NEAR(s.sigma_pitch_deg, 2.0, 1e-9);
}

TEST(SteadyGazeTest, ConfidenceWeightsNormaliseToOne) {
  // Weights 3:1 on yaw 0 and 8: weighted mean 2, variance 0.75*4 + 0.25*36 = 12.
  SteadyGazeDetector d;
  d.Add(Sample(0.0, 0.0, 0.0, 0.75));
  const SteadyGazeStatus s = d.Add(Sample(0.1, 8.0, 0.0, 0.25));
  EXPECT_NEAR(s.sigma_yaw_deg, std::sqrt(12.0), 1e-9);
}

TEST(SteadyGazeTest, SteadyOnlyAfterAFullWindowBelowThreshold) {
  SteadyGazeDetector d;  // 3 s window, 5 deg
  auto rng = ag::testing::MakeRng(70);
  std::normal_distribution<double> noise(0.0, 1.0);
  bool steady_before_window = false;
  double first_steady = -1;
  // 0-2 s: saccades between targets 20 deg apart; 2-8 s: a fixation with 1 deg noise, 60 Hz.
  for (int n = 0; n < 480; ++n) {
    const double t = n / 60.0;
    const double yaw = t < 2.0 ? ((n / 30) % 2 ? 20.0 : 0.0) : 5.0 + noise(rng);
    const SteadyGazeStatus s = d.Add(Sample(t, yaw, -10.0 + noise(rng)));
    if (s.steady && first_steady < 0) first_steady = t;
    if (t < 2.0 + 2.0 && s.steady) steady_before_window = true;
  }
  EXPECT_FALSE(steady_before_window);  // the saccades stay in the window until ~5 s
  EXPECT_GT(first_steady, 4.5);
  EXPECT_LT(first_steady, 5.5);
  EXPECT_NEAR(d.Status().sigma_yaw_deg, 1.0, 0.2);  // 180 samples: the std estimate is within 20%
  const auto line = d.MeanLine();
  ASSERT_TRUE(line);
  double yaw, pitch;
  YawPitchFromGazeDirection(line->direction_in_world, &yaw, &pitch);
  EXPECT_NEAR(RadToDeg(yaw), 5.0, 0.3);  // mean of 180 samples of 1 deg noise: ~0.07 deg std
  EXPECT_NEAR(RadToDeg(pitch), -10.0, 0.3);
}

TEST(SteadyGazeTest, BadSamplesAreIgnored) {
  SteadyGazeDetector d;
  d.Add(Sample(0.0, 1.0, 1.0));
  GazeSample nan = Sample(0.1, 1.0, 1.0);
  nan.direction.x() = std::nan("");
  d.Add(nan);
  d.Add(Sample(0.2, 1.0, 1.0, 0.0));  // zero confidence
  d.Add(Sample(-1.0, 50.0, 1.0));     // from the past
  EXPECT_EQ(d.Status().samples, 1u);
  EXPECT_FALSE(SteadyGazeOptions{-1.0}.Check());
}

}  // namespace
}  // namespace ag
