// The servo emulator behaves like an X-series servo: control table defaults, EEPROM locked with
// the torque on, limits refused with the servo's error codes, profile velocity and acceleration,
// status return level, overload alert until reboot.
#include "core/dynamixel/servo_emulator.h"

#include <gtest/gtest.h>

namespace ag::dxl {
namespace {

using namespace x_series;

class ServoEmulatorTest : public ::testing::Test {
 protected:
  // One instruction in, the status packets out.
  std::vector<Packet> Ask(const Packet& p) {
    const auto bytes = emulator_.Handle(Encode(p));
    Decoder d;
    d.Feed(bytes.data(), bytes.size());
    std::vector<Packet> out;
    while (auto q = d.Next()) out.push_back(*q);
    return out;
  }
  std::uint8_t WriteError(std::uint8_t id, const Item& item, std::int64_t value) {
    const auto r = Ask(WritePacket(id, item.address, LittleEndian(value, item.bytes)));
    EXPECT_EQ(r.size(), 1u);
    return r.empty() ? 0xFF : r[0].Error();
  }
  std::int64_t ReadValue(std::uint8_t id, const Item& item) {
    const auto r = Ask(ReadPacket(id, item.address, static_cast<std::uint16_t>(item.bytes)));
    EXPECT_EQ(r.size(), 1u);
    if (r.empty() || r[0].Data().size() != static_cast<std::size_t>(item.bytes)) return -1;
    return FromLittleEndian(r[0].Data().data(), item.bytes, item.is_signed);
  }

  VirtualClock clock_;
  ServoEmulator emulator_{{1, 2}, &clock_};
};

TEST_F(ServoEmulatorTest, PingReadsTheModelAndBroadcastPingAnswersInOrder) {
  auto r = Ask(PingPacket(2));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].id, 2);
  EXPECT_EQ(r[0].Data(), (std::vector<std::uint8_t>{1020 & 0xFF, 1020 >> 8, 45}));
  r = Ask(PingPacket(kBroadcastId));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].id, 1);
  EXPECT_EQ(r[1].id, 2);
  EXPECT_TRUE(Ask(PingPacket(9)).empty());  // nobody there
}

TEST_F(ServoEmulatorTest, EepromIsLockedWhileTheTorqueIsOn) {
  EXPECT_EQ(WriteError(1, kOperatingMode, kVelocityMode), 0);
  EXPECT_EQ(WriteError(1, kTorqueEnable, 1), 0);
  EXPECT_EQ(WriteError(1, kOperatingMode, kPositionMode), 7);  // access error
  EXPECT_EQ(WriteError(1, kMaxPositionLimit, 3000), 7);
  EXPECT_EQ(WriteError(1, kTorqueEnable, 0), 0);
  EXPECT_EQ(WriteError(1, kOperatingMode, kPositionMode), 0);
  EXPECT_EQ(WriteError(1, kOperatingMode, 2), 4);    // no mode 2: data range error
  EXPECT_EQ(WriteError(1, kPresentPosition, 0), 7);  // read-only
  const auto r = Ask(WritePacket(1, kGoalPosition.address, {0x00, 0x08}));  // half an item
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].Error(), 5);  // data length error
}

TEST_F(ServoEmulatorTest, GoalsOutsideTheServosOwnLimitsAreRefused) {
  EXPECT_EQ(WriteError(1, kMinPositionLimit, 1000), 0);
  EXPECT_EQ(WriteError(1, kMaxPositionLimit, 3000), 0);
  EXPECT_EQ(WriteError(1, kTorqueEnable, 1), 0);
  EXPECT_EQ(WriteError(1, kGoalPosition, 3001), 6);  // data limit error
  EXPECT_EQ(WriteError(1, kGoalPosition, 999), 6);
  EXPECT_EQ(WriteError(1, kGoalPosition, 2900), 0);
  EXPECT_EQ(ReadValue(1, kGoalPosition), 2900);
}

TEST_F(ServoEmulatorTest, MovesAlongItsProfile) {
  // Profile velocity 50 units (1.2 rad/s) and acceleration 20 units (7.5 rad/s^2).
  EXPECT_EQ(WriteError(1, kProfileVelocity, 50), 0);
  EXPECT_EQ(WriteError(1, kProfileAcceleration, 20), 0);
  EXPECT_EQ(WriteError(1, kTorqueEnable, 1), 0);
  EXPECT_EQ(ReadValue(1, kGoalPosition), kCentreTick);  // torque on keeps the goal (here: centre)
  const double goal_rad = 1.0;
  EXPECT_EQ(WriteError(1, kGoalPosition, kCentreTick + std::lround(goal_rad / kRadPerTick)), 0);
  const double v = 50 * kRadPerSPerUnit, a = 20 * kRadPerS2PerUnit;
  const double t_total = goal_rad / v + v / a;  // trapezoid: cruise plus one ramp
  clock_.Advance(0.5 * t_total);
  EXPECT_EQ(ReadValue(1, kMoving), 1);
  EXPECT_NEAR(ReadValue(1, kPresentVelocity) * kRadPerSPerUnit, v, 0.03);  // cruising
  clock_.Advance(0.5 * t_total + 0.05);
  EXPECT_EQ(ReadValue(1, kMoving), 0);
  // Arrived within one tick (0.088 deg).
  EXPECT_NEAR(ReadValue(1, kPresentPosition), kCentreTick + std::lround(goal_rad / kRadPerTick), 1);
  EXPECT_NEAR(emulator_.Truth(1).position_rad, goal_rad, kRadPerTick);
  EXPECT_NEAR(emulator_.Truth(2).position_rad, 0.0, 1e-12);  // the other servo stayed
}

TEST_F(ServoEmulatorTest, VelocityModeRunsAtTheGoalVelocityWithinTheLimit) {
  EXPECT_EQ(WriteError(2, kOperatingMode, kVelocityMode), 0);
  EXPECT_EQ(WriteError(2, kTorqueEnable, 1), 0);
  EXPECT_EQ(WriteError(2, kGoalVelocity, 201), 6);  // above the velocity limit (200)
  EXPECT_EQ(WriteError(2, kGoalVelocity, -100), 0);
  clock_.Advance(1.0);
  const double w = -100 * kRadPerSPerUnit;
  EXPECT_NEAR(emulator_.Truth(2).velocity_rad_s, w, 1e-9);
  // Ramped at 80 rad/s^2 for w/80 s: the position lags the ideal w * t by w^2 / (2 a).
  EXPECT_NEAR(emulator_.Truth(2).position_rad, w * 1.0 + w * w / (2 * 80.0), 0.01);
}

TEST_F(ServoEmulatorTest, StatusReturnLevelAndSilentServos) {
  EXPECT_EQ(WriteError(1, kStatusReturnLevel, 1), 0);  // reads only
  EXPECT_TRUE(Ask(WritePacket(1, 65, {1})).empty());
  EXPECT_EQ(Ask(ReadPacket(1, kId.address, 1)).size(), 1u);
  EmulatorFaults f;
  f.silent_ids = {2};
  emulator_.SetFaults(f);
  EXPECT_TRUE(Ask(PingPacket(2)).empty());
  EXPECT_EQ(Ask(PingPacket(1)).size(), 1u);
}

TEST_F(ServoEmulatorTest, AnOverloadTurnsTheTorqueOffAndAlertsUntilReboot) {
  EXPECT_EQ(WriteError(1, kTorqueEnable, 1), 0);
  EmulatorFaults f;
  f.overload_ids = {1};
  emulator_.SetFaults(f);
  EXPECT_EQ(ReadValue(1, kTorqueEnable), 0);
  EXPECT_EQ(ReadValue(1, kHardwareErrorStatus), kOverloadBit);
  auto r = Ask(ReadPacket(1, kPresentPosition.address, 4));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].Error(), kAlertBit);                    // data is good, the alert bit is set
  EXPECT_EQ(WriteError(1, kTorqueEnable, 1) & 0x7F, 1);  // result fail: not until a reboot
  r = Ask(Packet{1, static_cast<std::uint8_t>(Instruction::kReboot), {}});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(ReadValue(1, kHardwareErrorStatus), 0);
  EXPECT_EQ(WriteError(1, kTorqueEnable, 1), 0);
}

TEST_F(ServoEmulatorTest, SyncWriteAndSyncRead) {
  for (std::uint8_t id : {1, 2}) EXPECT_EQ(WriteError(id, kTorqueEnable, 1), 0);
  Ask(SyncWritePacket(kGoalPosition.address, {1, 2},
                      {LittleEndian(2100, 4), LittleEndian(1900, 4)}));
  clock_.Advance(1.0);
  const auto r = Ask(SyncReadPacket(kPresentPosition.address, 4, {2, 1}));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].id, 2);  // in the order asked
  EXPECT_EQ(FromLittleEndian(r[0].Data().data(), 4, true), 1900);
  EXPECT_EQ(FromLittleEndian(r[1].Data().data(), 4, true), 2100);
}

}  // namespace
}  // namespace ag::dxl
