// Gaining attention and tracking a person through the whole engine on the simulator (issue 6):
// the walking person is kept at the image centre (the flow's velocity measurement in the Kalman
// filter), the Kalman depth beats the raw triangulation, and a wave gains attention within 1 s.
#include <cmath>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "core/pipeline/sim_session.h"

namespace ag {
namespace {

RunReport RunScenario(const std::string& name) {
  const std::string face = std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png";
  SimSession session(sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/" + name),
                     face, SimRunOptions());
  return session.Run();
}

void Print(const std::string& name, const AttentionReport& a) {
  std::cout << name << ": attention after " << a.t_attention_s << " s, tracking error L "
            << a.tracking_err_left_px.mean << " +- " << a.tracking_err_left_px.std << " px, R "
            << a.tracking_err_right_px.mean << " +- " << a.tracking_err_right_px.std
            << " px, depth RMSE " << a.depth_rmse_m << " m (raw " << a.depth_raw_rmse_m
            << "), tracking " << a.tracking_fraction << "\n";
}

TEST(AttentionScenariosTest, AWalkingPersonIsKeptAtTheImageCentre) {
  const RunReport report = RunScenario("walk_3kmh.json");
  const AttentionReport& a = report.attention;
  ASSERT_TRUE(a.evaluated);
  Print("walk_3kmh", a);
  // Measured 2026-12-13: 0.4 +- 4.9 / 0.5 +- 4.9 px (the issue asks |mean| <= 3 and std <= 8 px;
  // the paper -15.5 +- 52.4 / 22.5 +- 56.2); depth 0.067 m against 0.092 m raw; attention 1.3 s
  // after the walk starts; tracked on 89% of the frames with a person (from the attention on).
  for (const MeanStd* e : {&a.tracking_err_left_px, &a.tracking_err_right_px}) {
    EXPECT_GT(e->n, 250);
    EXPECT_LE(std::abs(e->mean), 3.0);
    EXPECT_LE(e->std, 8.0);
  }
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
  // Measured 0.9 s from the first wave (the issue asks 1.0 s); tracked on 79% of the frames.
  EXPECT_GE(a.t_attention_s, 0.0);
  EXPECT_LE(a.t_attention_s, 1.0);
  EXPECT_GT(a.tracking_fraction, 0.7);
  EXPECT_EQ(a.false_attention, 0);
}

}  // namespace
}  // namespace ag
