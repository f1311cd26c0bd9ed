#include "core/control/safety.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/control/simulated_motor_driver.h"
#include "core/util/logging.h"
#include "tests/support/test_util.h"

namespace ag {
namespace {

// Records every command that reaches it, on top of a simulated driver.
class RecordingDriver : public MotorDriver {
 public:
  RecordingDriver(const HeadKinematics& kin, Clock* clock) : sim_(kin, MotorLimits(), clock) {}
  void CommandPosition(const JointState& t) override {
    positions.push_back(t);
    sim_.CommandPosition(t);
  }
  void CommandVelocity(const JointRates& r) override {
    velocities.push_back(r);
    sim_.CommandVelocity(r);
  }
  void Stop() override {
    ++stops;
    sim_.Stop();
  }
  EncoderReading Read() override { return sim_.Read(); }
  DriverStatus Status() const override { return DriverStatus::kOk; }
  std::vector<JointState> positions;
  std::vector<JointRates> velocities;
  int stops = 0;

 private:
  SimulatedMotorDriver sim_;
};

TEST(SafetyTest, NoCommandBeyondAJointLimitReachesTheDriver) {
  Logger::Instance().SetStderrEnabled(false);
  VirtualClock clock;
  const HeadKinematics kin;
  RecordingDriver driver(kin, &clock);
  SafeMotorDriver safe(&driver, kin);
  auto rng = ag::testing::MakeRng(90);
  std::uniform_real_distribution<double> wild(-4.0, 4.0);
  for (int i = 0; i < 2000; ++i) {
    if (i % 2) {
      safe.CommandPosition({wild(rng), wild(rng), wild(rng), wild(rng)});
    } else {
      safe.CommandVelocity({10 * wild(rng), 10 * wild(rng), 10 * wild(rng), 10 * wild(rng)});
    }
    clock.Advance(0.01);
  }
  safe.CommandPosition({std::nan(""), 0, 0, 0});
  Logger::Instance().SetStderrEnabled(true);
  ASSERT_EQ(driver.positions.size(), 1000u);  // the NaN command never arrived
  EXPECT_EQ(driver.stops, 1);                 // it stopped the motors instead
  for (const JointState& q : driver.positions) {
    for (int j = 0; j < kNumJoints; ++j) {
      const auto& l = kin.Geometry().limits[j];
      EXPECT_GE(q[static_cast<Joint>(j)], l.min_rad);
      EXPECT_LE(q[static_cast<Joint>(j)], l.max_rad);
    }
  }
  const SafetyOptions options;
  for (const JointRates& r : driver.velocities) {
    EXPECT_LE(std::abs(r.pan_rad_s), options.max_velocity_rad_s[0]);
    EXPECT_LE(std::abs(r.right_vergence_rad_s), options.max_velocity_rad_s[3]);
  }
  EXPECT_GT(safe.ClampedCommands(), 1000);
  EXPECT_EQ(safe.RejectedCommands(), 1);
  // And the head itself never left its limits.
  EXPECT_TRUE(kin.WithinLimits(driver.Read().position));
}

}  // namespace
}  // namespace ag
