// Gaining attention and tracking a person through the whole engine on the simulator (issue 6):
// the walking person is kept at the image centre (the flow's velocity measurement in the Kalman
// filter), the Kalman depth beats the raw triangulation, a wave gains attention within 1 s, and
// moving or skin-coloured things that are not people gain none.
#include <cmath>
#include <iostream>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "core/pipeline/sim_session.h"

namespace ag {
namespace {

RunReport RunScenario(const std::string& name, std::optional<unsigned> seed = std::nullopt,
                      const std::string& motors = "simulated") {
  const std::string face = std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png";
  sim::Scenario scenario = sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/" + name);
  if (seed) scenario.seed = *seed;
  SimRunOptions options;
  options.motors = ParseMotorSpec(motors);
  SimSession session(scenario, face, options);
  return session.Run();
}

void Print(const std::string& name, const AttentionReport& a) {
  std::cout << name << ": attention after " << a.t_attention_s << " s, tracking error L "
            << a.tracking_err_left_px.mean << " +- " << a.tracking_err_left_px.std << " px, R "
            << a.tracking_err_right_px.mean << " +- " << a.tracking_err_right_px.std
            << " px, depth RMSE " << a.depth_rmse_m << " m (raw " << a.depth_raw_rmse_m
            << "), tracking " << a.tracking_fraction << "\n";
}

double Rms(const MeanStd& e) { return std::hypot(e.mean, e.std); }

// No head beats the floor (docs/report.md): a floor above a measured RMS would be a wrong floor.
void ExpectAboveFloor(const AttentionReport& a) {
  EXPECT_GT(a.tracking_floor_left_px, 0.0);
  EXPECT_GT(a.tracking_floor_right_px, 0.0);
  EXPECT_GE(Rms(a.tracking_err_left_px), a.tracking_floor_left_px);
  EXPECT_GE(Rms(a.tracking_err_right_px), a.tracking_floor_right_px);
}

TEST(AttentionScenariosTest, AWalkingPersonIsKeptAtTheImageCentre) {
  const RunReport report = RunScenario("walk_3kmh.json");
  const AttentionReport& a = report.attention;
  ASSERT_TRUE(a.evaluated);
  Print("walk_3kmh", a);
  // Measured 2026-12-13: 0.2 +- 5.5 / 0.4 +- 5.5 px (the issue asks |mean| <= 3 and std <= 8 px;
  // the paper -15.5 +- 52.4 / 22.5 +- 56.2); depth 0.071 m against 0.092 m raw; attention 1.37 s
  // after the walk starts; tracked on 89% of the frames with a person (from the attention on).
  for (const MeanStd* e : {&a.tracking_err_left_px, &a.tracking_err_right_px}) {
    EXPECT_GT(e->n, 250);
    EXPECT_LE(std::abs(e->mean), 3.0);
    EXPECT_LE(e->std, 8.0);
  }
  ExpectAboveFloor(a);
  EXPECT_GT(a.depth_rmse_m, 0.0);
  EXPECT_LT(a.depth_rmse_m, a.depth_raw_rmse_m);
  EXPECT_LE(a.t_attention_s, 1.5);
  EXPECT_GT(a.tracking_fraction, 0.8);
  EXPECT_EQ(a.false_attention, 0);
}

TEST(AttentionScenariosTest, AWaveGainsAttentionWithinASecond) {
  const RunReport report = RunScenario("wave_and_walk.json");
  const AttentionReport& a = report.attention;
  ASSERT_TRUE(a.evaluated);
  Print("wave_and_walk", a);
  // Measured 0.67 s from the first wave (the issue asks 1.0 s); tracked on 82% of the frames
  // (tracking error -3.7 +- 27.1 / -3.0 +- 20.3 px: the turn to the hand; not asserted).
  EXPECT_GE(a.t_attention_s, 0.0);
  EXPECT_LE(a.t_attention_s, 1.0);
  EXPECT_GT(a.tracking_fraction, 0.78);
  EXPECT_EQ(a.false_attention, 0);
  // The issue's |mean| <= 3 and std <= 8 px need an RMS under sqrt(3^2 + 8^2) = 8.5 px. The hand
  // is waved 111 / 153 px (left / right) off centre when tracking starts, and the pan motor's
  // 20 rad/s^2 and 4 rad/s alone leave a floor of 14.1 / 20.4 px over the run's 220 tracked
  // frames (measured 2026-12-14): no steering could meet it.
  ExpectAboveFloor(a);
  EXPECT_GT(a.tracking_floor_left_px, std::hypot(3.0, 8.0));
  EXPECT_GT(a.tracking_floor_right_px, std::hypot(3.0, 8.0));
  // The person never leaves. Between the wave and the walk they stand still (p_o 0.04-0.05, below
  // the presence threshold) and the filter had one 3-D fix, too few to be confirmed: the head
  // went home at 3.5 s and gained attention again at 4.0 s until weak evidence near the filter
  // counted as the person still there.
  for (const EngineEvent& e : report.events) EXPECT_NE(e.name, "person_lost") << e.t_s;
  // The person's reported estimate (the confirmed Kalman filter) beats the raw triangulation.
  // 0.1 m: 1.4 disparity pixels at the walk's far end (2.45 m; 0.30 m baseline, fx 277 px);
  // measured 0.072 m (raw 0.081).
  EXPECT_GT(a.depth_rmse_m, 0.0);
  EXPECT_LT(a.depth_rmse_m, a.depth_raw_rmse_m);
  EXPECT_LE(a.depth_rmse_m, 0.1);
}

// Issue 20: through the Dynamixel driver, the Protocol 2.0 byte stream and the servo emulator
// (the X-series' 0.088 deg encoder and 0.229 rpm velocity unit) the wave gains attention as fast
// and the person is tracked as well as with the simulated motors, seed for seed. Seed 1 is the
// one whose first 3-D fix lay 4.5 m behind the person (two centroids on different things): it
// stays tentative until confirmed, and only the confirmed estimate is scored as depth.
TEST(AttentionScenariosTest, AWaveThroughTheDynamixelDriverMatchesTheSimulatedMotors) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const RunReport sim = RunScenario("wave_and_walk.json", seed);
    const RunReport dxl = RunScenario("wave_and_walk.json", seed, "dynamixel:emulated");
    EXPECT_EQ(dxl.motors, "dynamixel:emulated");
    EXPECT_EQ(dxl.motor_status, "ok");
    for (const RunReport* r : {&sim, &dxl}) {
      const AttentionReport& a = r->attention;
      ASSERT_TRUE(a.evaluated);
      Print("wave_and_walk seed " + std::to_string(seed) + " " + r->motors, a);
      // Measured on seeds 1-8 (2026-12-17): attention 0.67-0.80 s with both; depth RMSE
      // 0.063-0.085 m simulated, 0.056-0.078 m through the servos (raw 0.081-0.106); tracked on
      // 80-81 % of the frames. The bounds: the 1 s, the filter no worse than its input and
      // 1.4 disparity pixels at 2.45 m (above), and the single-seed test's tracking share.
      EXPECT_LE(a.t_attention_s, 1.0) << seed << " " << r->motors;
      EXPECT_GE(a.t_attention_s, 0.0) << seed << " " << r->motors;
      EXPECT_LT(a.depth_rmse_m, a.depth_raw_rmse_m) << seed << " " << r->motors;
      EXPECT_LE(a.depth_rmse_m, 0.1) << seed << " " << r->motors;
      EXPECT_GT(a.tracking_fraction, 0.78) << seed << " " << r->motors;
      EXPECT_EQ(a.false_attention, 0) << seed << " " << r->motors;
      for (const EngineEvent& e : r->events)
        EXPECT_NE(e.name, "person_lost") << seed << " " << r->motors << " " << e.t_s;
    }
    // Attention is gained on the same frames: the servos have not been commanded yet.
    EXPECT_NEAR(dxl.attention.t_attention_s, sim.attention.t_attention_s, 0.05) << seed;
  }
}

TEST(AttentionScenariosTest, ASwingingBallAndASkinPosterGainNoAttention) {
  const RunReport report = RunScenario("distractors_only.json");
  const AttentionReport& a = report.attention;
  ASSERT_TRUE(a.evaluated);
  // The ball's outline over the wooden table carried the table's skin (p_o 0.15-0.25, one false
  // attention) until the still skin became background while the head is still; measured max
  // p_o 0.091 in either camera since (seeds 1-3: 0.082-0.090; motion alone gives 0.1 per
  // particle, eq 10).
  EXPECT_EQ(a.false_attention, 0);
  for (const EngineEvent& e : report.events) EXPECT_NE(e.name, "attention") << e.t_s;
}

}  // namespace
}  // namespace ag
