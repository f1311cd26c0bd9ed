#include "core/sim/gaze_sensor.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/geometry/rotation.h"

namespace ag::sim {
namespace {

World MakeWorld(const std::string& name) {
  return World(LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/" + name + ".json"),
               std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
}

TEST(GazeSensorTest, NoiseAndDropoutsMatchTheScenario) {
  const World world = MakeWorld("look_at_cup");
  const SimulatedGazeSensor sensor(world);
  const NoiseSpec& noise = world.GetScenario().noise;
  int samples = 0, dropped = 0;
  double sum_sq = 0;
  // 5 s to 20 s: a steady gaze at the cup, 900 samples at 60 Hz.
  for (long n = 300; n < 1200; ++n) {
    const auto m = sensor.Sample(n);
    if (!m) {
      ++dropped;
      continue;
    }
    ++samples;
    EXPECT_GE(m->confidence, 0.0);
    EXPECT_LE(m->confidence, 1.0);
    EXPECT_NEAR(m->t_s, n / 60.0, 1e-12);
    const WorldState s = world.StateAt(m->t_s);
    const double err =
        std::acos(std::clamp(m->gaze_direction.dot(s.person.GazeDirection()), -1.0, 1.0));
    sum_sq += err * err;
  }
  // Drop-out 2%: 18 of 900 expected; binomial std 4.2, allow 4 sigma.
  EXPECT_NEAR(dropped, 0.02 * 900, 17);
  // Angular error of 2-D Gaussian noise: rms = sigma * sqrt(2) (sigma scaled by ~1.0 at these
  // confidences); allow 20% for the sample size and the confidence scaling.
  const double rms_deg = RadToDeg(std::sqrt(sum_sq / samples));
  EXPECT_NEAR(rms_deg, noise.gaze_sensor_sigma_deg * std::sqrt(2.0),
              0.2 * noise.gaze_sensor_sigma_deg * std::sqrt(2.0));
}

TEST(GazeSensorTest, IsDeterministicAndSilentWithoutAPerson) {
  const World world = MakeWorld("look_at_cup");
  const SimulatedGazeSensor a(world), b(world);
  for (long n : {10L, 200L, 999L}) {
    const auto x = a.Sample(n), y = b.Sample(n);
    ASSERT_EQ(x.has_value(), y.has_value());
    if (x) {
      EXPECT_EQ(x->gaze_direction, y->gaze_direction);
    }
  }
  const World empty = MakeWorld("distractors_only");
  const SimulatedGazeSensor none(empty);
  for (long n = 0; n < 100; ++n) EXPECT_FALSE(none.Sample(n).has_value());
}

}  // namespace
}  // namespace ag::sim
