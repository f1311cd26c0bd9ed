#include "core/control/simulated_motor_driver.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/geometry/rotation.h"
#include "core/util/check.h"

namespace ag {
namespace {

class MotorTest : public ::testing::Test {
 protected:
  VirtualClock clock;
  HeadKinematics kin;
  MotorLimits limits;
  // Steps the clock in 1 ms ticks, recording the worst speed and acceleration of joint j.
  void Run(SimulatedMotorDriver* d, double seconds, int j, double* max_v, double* max_a) {
    double last_v = d->Read().velocity.pan_rad_s;
    auto rate = [j](const EncoderReading& r) {
      const double v[4] = {r.velocity.pan_rad_s, r.velocity.tilt_rad_s,
                           r.velocity.left_vergence_rad_s, r.velocity.right_vergence_rad_s};
      return v[j];
    };
    last_v = rate(d->Read());
    for (int i = 0; i < static_cast<int>(seconds * 1000); ++i) {
      clock.Advance(0.001);
      const double v = rate(d->Read());
      *max_v = std::max(*max_v, std::abs(v));
      *max_a = std::max(*max_a, std::abs(v - last_v) / 0.001);
      last_v = v;
    }
  }
};

TEST_F(MotorTest, PositionMoveRespectsVelocityAndAccelerationLimitsAndSettlesOnTarget) {
  SimulatedMotorDriver d(kin, limits, &clock);
  JointState target;
  target.pan_rad = 1.0;
  d.CommandPosition(target);
  double max_v = 0, max_a = 0;
  Run(&d, 1.5, 0, &max_v, &max_a);
  EXPECT_LE(max_v, limits.max_velocity_rad_s[0] + 1e-9);
  EXPECT_LE(max_a, limits.max_acceleration_rad_s2[0] * 1.001);
  EXPECT_GT(max_v, 0.95 * limits.max_velocity_rad_s[0]);  // 1 rad is long enough to reach top speed
  EXPECT_NEAR(d.TruePosition().pan_rad, 1.0, 1e-9);
  EXPECT_EQ(d.Read().velocity.pan_rad_s, 0.0);
  // Minimum time for 1 rad at 4 rad/s, 20 rad/s^2: 1/4 + 4/20 = 0.45 s (+5 ms latency).
  SimulatedMotorDriver e(kin, limits, &clock);
  e.CommandPosition(target);
  const double start = clock.NowSeconds();
  while (e.TruePosition().pan_rad < 1.0 - 1e-9) clock.Advance(0.001);
  EXPECT_NEAR(clock.NowSeconds() - start, 0.455, 0.01);
}

TEST_F(MotorTest, CommandsActAfterTheLatency) {
  SimulatedMotorDriver d(kin, limits, &clock);
  d.CommandVelocity({1.0, 0, 0, 0});
  clock.Advance(0.004);
  EXPECT_EQ(d.TruePosition().pan_rad, 0.0);
  clock.Advance(0.006);
  EXPECT_GT(d.TruePosition().pan_rad, 0.0);
}

TEST_F(MotorTest, EncoderReadingsAreQuantisedAndTimestamped) {
  SimulatedMotorDriver d(kin, limits, &clock);
  JointState target;
  target.tilt_rad = 0.123456;
  d.CommandPosition(target);
  clock.Advance(1.0);
  const EncoderReading r = d.Read();
  EXPECT_DOUBLE_EQ(r.t_s, 1.0);
  const double counts = r.position.tilt_rad / limits.encoder_resolution_rad;
  EXPECT_NEAR(counts, std::round(counts), 1e-6);
  EXPECT_NEAR(r.position.tilt_rad, 0.123456, limits.encoder_resolution_rad / 2 + 1e-12);
}

TEST_F(MotorTest, VelocityModeStopsAtTheJointLimitWithoutOvershoot) {
  SimulatedMotorDriver d(kin, limits, &clock);
  d.CommandVelocity({0, 4.0, 0, 0});  // tilt toward +45 deg at full speed
  double max_v = 0, max_a = 0;
  Run(&d, 1.0, 1, &max_v, &max_a);
  EXPECT_NEAR(d.TruePosition().tilt_rad, kin.Geometry().limits[1].max_rad, 1e-6);
  EXPECT_LE(max_a, limits.max_acceleration_rad_s2[1] * 1.001);  // braked, not crashed into the stop
  EXPECT_LE(d.TruePosition().tilt_rad, kin.Geometry().limits[1].max_rad);
}

TEST_F(MotorTest, PositionTargetsBeyondLimitsAreClamped) {
  SimulatedMotorDriver d(kin, limits, &clock);
  JointState target;
  target.pan_rad = 3.0;
  d.CommandPosition(target);
  clock.Advance(2.0);
  EXPECT_NEAR(d.TruePosition().pan_rad, kPi / 2, 1e-9);
}

TEST_F(MotorTest, StopDeceleratesAtOnceAndHolds) {
  SimulatedMotorDriver d(kin, limits, &clock);
  d.CommandVelocity({0, 0, 0, 5.0});
  clock.Advance(0.2);
  const double v = d.Read().velocity.right_vergence_rad_s;
  ASSERT_GT(v, 3.0);
  d.Stop();
  clock.Advance(v / limits.max_acceleration_rad_s2[3] + 0.002);
  EXPECT_EQ(d.Read().velocity.right_vergence_rad_s, 0.0);
  const double held = d.TruePosition().right_vergence_rad;
  clock.Advance(1.0);
  EXPECT_EQ(d.TruePosition().right_vergence_rad, held);
}

TEST_F(MotorTest, NanCommandsAreRejectedAndTheHeadHolds) {
  SimulatedMotorDriver d(kin, limits, &clock);
  JointState bad;
  bad.pan_rad = std::nan("");
  EXPECT_THROW(d.CommandPosition(bad), CheckError);
  EXPECT_THROW(d.CommandVelocity({0, std::nan(""), 0, 0}), CheckError);
  clock.Advance(0.5);
  EXPECT_EQ(d.TruePosition().AsVector(), JointState().AsVector());
}

TEST(ZoomDriverTest, OneToNinePointFiveTakesAboutOnePointOneSeconds) {
  VirtualClock clock;
  SimulatedZoomDriver z(1.0, 9.5, &clock);
  z.CommandZoom(9.5);
  clock.Advance(0.55);
  EXPECT_NEAR(z.Read().zoom, 1.0 + 8.5 / 2, 1e-9);  // linear in time
  clock.Advance(0.55);
  EXPECT_NEAR(z.Read().zoom, 9.5, 1e-9);
  z.CommandZoom(40.0);  // clamped to the lens range
  clock.Advance(1.0);
  EXPECT_DOUBLE_EQ(z.Read().zoom, 9.5);
  EXPECT_THROW(z.CommandZoom(std::nan("")), CheckError);
  EXPECT_DOUBLE_EQ(z.Read().zoom, 9.5);
}

}  // namespace
}  // namespace ag
