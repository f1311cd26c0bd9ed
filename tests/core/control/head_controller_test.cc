// The head controller's velocity mode: pan and tilt ramp to the commanded rates within the
// acceleration limit while vergence follows its position target, and velocity-driven joints stop at
// their limits without winding up.
#include <gtest/gtest.h>

#include "core/control/head_controller.h"

namespace ag {
namespace {

// Records the position commands.
class RecordingDriver : public MotorDriver {
 public:
  void CommandPosition(const JointState& q) override { last = q; }
  void CommandVelocity(const JointRates&) override {}
  void Stop() override {}
  EncoderReading Read() override { return {0.0, last, JointRates()}; }
  DriverStatus Status() const override { return DriverStatus::kOk; }
  JointState last;
};

TEST(HeadControllerTest, VelocityModeRampsToTheRateAndPositionJointsStillSettle) {
  RecordingDriver driver;
  HeadControllerOptions options;
  HeadController controller(&driver, options);
  JointTarget target;
  target.velocity_mode = {true, true, false, false};
  target.rates.pan_rad_s = 1.0;
  target.rates.tilt_rad_s = -0.5;
  target.joints.left_vergence_rad = -0.1;
  target.joints.right_vergence_rad = 0.1;
  const double dt = 0.01;
  double t = 0;
  for (int i = 0; i <= 100; ++i, t += dt) {
    target.t_s = t;
    controller.SetTarget(target);
    controller.Tick(t, dt);
  }
  // Pan reaches 1 rad/s after 1/18 s of ramp (18 rad/s^2): over 1 s it covers 1 - 1/36 rad.
  EXPECT_NEAR(driver.last.pan_rad, 1.0 - 1.0 / 36.0, 0.02);
  EXPECT_NEAR(driver.last.tilt_rad, -0.5 + 0.5 / 72.0, 0.02);
  EXPECT_NEAR(driver.last.left_vergence_rad, -0.1, 1e-9);
  EXPECT_NEAR(driver.last.right_vergence_rad, 0.1, 1e-9);
}

TEST(HeadControllerTest, VelocityDrivenJointsStopAtTheirLimits) {
  RecordingDriver driver;
  HeadControllerOptions options;
  std::array<JointLimit, kNumJoints> limits;
  limits.fill(JointLimit{-0.2, 0.2});
  options.velocity_limits = limits;
  HeadController controller(&driver, options);
  JointTarget target;
  target.velocity_mode = {true, false, false, false};
  target.rates.pan_rad_s = 2.0;
  double t = 0;
  for (int i = 0; i < 100; ++i, t += 0.01) {
    target.t_s = t;
    controller.SetTarget(target);
    controller.Tick(t, 0.01);
  }
  EXPECT_DOUBLE_EQ(driver.last.pan_rad, 0.2);
  // Reversing leaves the limit at once: nothing wound up beyond it.
  target.rates.pan_rad_s = -2.0;
  target.t_s = t;
  controller.SetTarget(target);
  controller.Tick(t, 0.01);
  EXPECT_LT(driver.last.pan_rad, 0.2);
}

TEST(HeadControllerTest, NonFiniteRatesStopTheJoint) {
  RecordingDriver driver;
  HeadController controller(&driver);
  JointTarget target;
  target.velocity_mode = {true, false, false, false};
  target.rates.pan_rad_s = std::nan("");
  double t = 0;
  for (int i = 0; i < 20; ++i, t += 0.01) {
    target.t_s = t;
    controller.SetTarget(target);
    controller.Tick(t, 0.01);
  }
  EXPECT_DOUBLE_EQ(driver.last.pan_rad, 0.0);
}

}  // namespace
}  // namespace ag
