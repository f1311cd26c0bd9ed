// The floor under the tracking error (docs/report.md, tracking_err_floor_px): what is left of the
// first tracked frame's angle while the pan accelerates flat out, checked against sums by hand.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/pipeline/attention_report.h"

namespace ag {
namespace {

TEST(TrackingErrorFloorTest, AccelerationLimitedTurn) {
  // fx = 100 px, 0.3 rad to turn at 20 rad/s^2, frames 0.1 s apart: 0.3 rad left at t = 0,
  // 0.2 rad at 0.1 s (0.1 rad turned), there at 0.2 s (0.4 rad). Ten frames.
  const PanLimits pan{100.0, 20.0};
  const double first = 100.0 * std::tan(0.3);
  const double expected =
      std::sqrt((std::pow(100.0 * std::tan(0.3), 2) + std::pow(100.0 * std::tan(0.2), 2)) / 10.0);
  EXPECT_NEAR(TrackingErrorFloorPx(first, 100.0, pan, 0.1, 10), expected, 1e-9);  // 11.695
  // Either side of the centre.
  EXPECT_NEAR(TrackingErrorFloorPx(-first, 100.0, pan, 0.1, 10), expected, 1e-9);
}

TEST(TrackingErrorFloorTest, VelocityLimitedTurn) {
  // 1 rad/s reached after 0.05 s: turned 0.075, 0.175, 0.275 rad at 0.1, 0.2, 0.3 s.
  const PanLimits pan{1.0, 20.0};
  double sum = 0;
  for (double left : {0.3, 0.225, 0.125, 0.025}) sum += std::pow(100.0 * std::tan(left), 2);
  EXPECT_NEAR(TrackingErrorFloorPx(100.0 * std::tan(0.3), 100.0, pan, 0.1, 10),
              std::sqrt(sum / 10.0), 1e-9);  // 12.825
}

TEST(TrackingErrorFloorTest, MoreFramesDiluteTheTurn) {
  const PanLimits pan{4.0, 20.0};
  const double a = TrackingErrorFloorPx(110.0, 277.0, pan, 1.0 / 30, 100);
  const double b = TrackingErrorFloorPx(110.0, 277.0, pan, 1.0 / 30, 400);
  EXPECT_GT(a, 0.0);
  EXPECT_NEAR(b, a / 2.0, 1e-9);  // the same turn's squares over four times the frames
  EXPECT_EQ(TrackingErrorFloorPx(0.0, 277.0, pan, 1.0 / 30, 100), 0.0);
}

TEST(TrackingErrorFloorTest, NoFramesOrBadInputIsNoFloor) {
  const PanLimits pan{4.0, 20.0};
  EXPECT_EQ(TrackingErrorFloorPx(50.0, 277.0, pan, 1.0 / 30, 0), -1.0);
  EXPECT_EQ(TrackingErrorFloorPx(std::numeric_limits<double>::quiet_NaN(), 277.0, pan, 0.03, 9),
            -1.0);
  EXPECT_EQ(TrackingErrorFloorPx(50.0, 0.0, pan, 1.0 / 30, 10), -1.0);
  EXPECT_EQ(TrackingErrorFloorPx(50.0, 277.0, PanLimits{0.0, 20.0}, 1.0 / 30, 10), -1.0);
}

}  // namespace
}  // namespace ag
