// The bus and the motor driver against the servo emulator over a real pseudo-terminal and a
// termios serial port: transactions, retries on dropped and corrupted bytes, and the faults of a
// real head (a servo that stops answering, an overload, the port disappearing).
#include "core/dynamixel/dynamixel_bus.h"

#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "core/dynamixel/dynamixel_motor_driver.h"
#include "core/dynamixel/servo_emulator.h"
#include "core/serial/pty_device.h"
#include "core/serial/serial_port.h"

namespace ag {
namespace {

using namespace dxl::x_series;

// The reply timeout is generous: a loaded machine must not turn a slow reply into a failure.
// Tests of silence pay it once per attempt, so they set fewer retries.
dxl::BusOptions Generous() {
  dxl::BusOptions o;
  o.reply_timeout_s = 0.5;
  return o;
}

class BusTest : public ::testing::Test {
 protected:
  void SetUp() override { emulator_.Start(&device_); }
  void TearDown() override { emulator_.Stop(); }
  VirtualClock clock_;
  PtyDevice device_;
  dxl::ServoEmulator emulator_{{1, 2, 3, 4}, &clock_};
  SerialPort port_{device_.SlavePath(), {1000000}};
};

TEST_F(BusTest, PingReadWriteSyncReadOverThePty) {
  dxl::DynamixelBus bus(&port_, Generous());
  std::uint16_t model = 0;
  ASSERT_TRUE(bus.Ping(3, &model).ok());
  EXPECT_EQ(model, 1020);
  EXPECT_TRUE(bus.WriteValue(3, kTorqueEnable.address, 1, 1).ok());
  std::vector<std::uint8_t> data;
  ASSERT_TRUE(bus.Read(3, kTorqueEnable.address, 1, &data).ok());
  EXPECT_EQ(data, (std::vector<std::uint8_t>{1}));
  const dxl::BusResult refused = bus.WriteValue(3, kOperatingMode.address, 1, 1);
  EXPECT_EQ(refused.status, dxl::BusStatus::kServoError);
  EXPECT_NE(refused.message.find("servo 3 on " + device_.SlavePath() + ": access error"),
            std::string::npos);
  std::map<std::uint8_t, std::vector<std::uint8_t>> all;
  ASSERT_TRUE(bus.SyncRead(kPresentPosition.address, 4, {1, 2, 3, 4}, &all).ok());
  EXPECT_EQ(all.size(), 4u);
  EXPECT_EQ(bus.Counters().timeouts, 0);
}

TEST_F(BusTest, RetriesRecoverFromDroppedAndCorruptedBytes) {
  dxl::EmulatorFaults f;
  f.drop_byte_probability = 0.005;
  f.corrupt_byte_probability = 0.005;
  f.seed = 3;
  emulator_.SetFaults(f);
  dxl::BusOptions o = Generous();
  o.reply_timeout_s = 0.05;  // a loss costs a timeout: short, and retries cover a slow machine
  o.retries = 8;
  dxl::DynamixelBus bus(&port_, o);
  int ok = 0;
  for (int i = 0; i < 40; ++i) {
    std::map<std::uint8_t, std::vector<std::uint8_t>> all;
    ok += bus.SyncRead(kPresentPosition.address, 4, {1, 2, 3, 4}, &all).ok();
  }
  // About 1 % of the bytes of a 15-byte reply are hit: ~14 % of the replies need a retry, and
  // eight retries make a lost read (4 servos x 0.14^9, one in 10^7) practically impossible.
  EXPECT_EQ(ok, 40);
  EXPECT_GT(bus.Counters().retries, 0);
  EXPECT_GT(bus.Counters().corrupt + bus.Counters().timeouts, 0);
}

TEST_F(BusTest, ASilentServoIsNamed) {
  dxl::EmulatorFaults f;
  f.silent_ids = {2};
  emulator_.SetFaults(f);
  dxl::BusOptions o;
  o.reply_timeout_s = 0.05;
  o.retries = 1;
  dxl::DynamixelBus bus(&port_, o);
  std::map<std::uint8_t, std::vector<std::uint8_t>> all;
  const dxl::BusResult r = bus.SyncRead(kPresentPosition.address, 4, {1, 2, 3, 4}, &all);
  EXPECT_EQ(r.status, dxl::BusStatus::kTimeout);
  EXPECT_EQ(r.id, 2);
  EXPECT_NE(r.message.find("servo 2 on"), std::string::npos);
  EXPECT_TRUE(all.count(1));  // the servo before it answered
  EXPECT_FALSE(all.count(2));
}

// A link whose replies arrive only after the next instruction went out, as a late reply does.
class LateReplyLink : public ByteLink {
 public:
  std::vector<std::vector<std::uint8_t>> replies;  // the bytes answering each write, in order
  void Write(const std::uint8_t*, std::size_t) override {
    if (writes_ < replies.size()) pending_ = replies[writes_];
    ++writes_;
  }
  std::size_t Read(std::uint8_t* out, std::size_t max, double) override {
    const std::size_t n = std::min(max, pending_.size());
    std::copy(pending_.begin(), pending_.begin() + n, out);
    pending_.erase(pending_.begin(), pending_.begin() + n);
    return n;
  }
  void DiscardInput() override {}  // the late bytes are not there yet when the discard runs
  std::string Name() const override { return "late link"; }

 private:
  std::vector<std::uint8_t> pending_;
  std::size_t writes_ = 0;
};

TEST(BusLateReplies, ALateAnswerToARetriedPingIsNotTakenForTheNextRead) {
  // The ping's first attempt got its answer too late: the retry is answered by it, and the
  // retry's own answer arrives while the next instruction (a read of one byte) waits.
  LateReplyLink link;
  const auto ping_reply = dxl::Encode(dxl::StatusPacket(1, 0, {0xFC, 0x03, 45}));
  auto read_replies = ping_reply;
  const auto read_reply = dxl::Encode(dxl::StatusPacket(1, 0, {7}));
  read_replies.insert(read_replies.end(), read_reply.begin(), read_reply.end());
  link.replies = {ping_reply, read_replies};
  dxl::BusOptions o;
  o.retries = 0;
  dxl::DynamixelBus bus(&link, o);
  ASSERT_TRUE(bus.Ping(1).ok());
  std::vector<std::uint8_t> d;
  const dxl::BusResult r = bus.Read(1, kHardwareErrorStatus.address, 1, &d);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(d, std::vector<std::uint8_t>{7});
  EXPECT_EQ(bus.Counters().stale, 1);
}

class DriverTest : public BusTest {
 protected:
  // A sync write has no reply: wait until the emulator has taken it before moving time on.
  void Settle() {
    const long n = emulator_.PacketsHandled();
    dxl::DynamixelBus bus(&port_, Generous());
    ASSERT_TRUE(bus.Ping(1).ok());  // answered after everything sent before it
    ASSERT_GT(emulator_.PacketsHandled(), n);
  }
  DynamixelHeadOptions Options() {
    DynamixelHeadOptions o;
    o.bus = Generous();
    o.joints[1].direction = -1;  // the tilt servo mounted the other way round
    o.joints[2].offset_rad = -0.3;
    return o;
  }
  HeadKinematics kinematics_;
};

TEST_F(DriverTest, ConnectWritesTheJointLimitsIntoTheServos) {
  DynamixelMotorDriver driver(&port_, kinematics_, &clock_, Options());
  EXPECT_EQ(driver.Status(), DriverStatus::kOk);
  dxl::DynamixelBus bus(&port_, Generous());
  std::vector<std::uint8_t> d;
  // Tilt, reversed: +-45 deg is 2048 -+ 512 ticks.
  ASSERT_TRUE(bus.Read(2, kMaxPositionLimit.address, 4, &d).ok());
  EXPECT_EQ(dxl::FromLittleEndian(d.data(), 4, true), 2048 + 512);
  ASSERT_TRUE(bus.Read(2, kMinPositionLimit.address, 4, &d).ok());
  EXPECT_EQ(dxl::FromLittleEndian(d.data(), 4, true), 2048 - 512);
  ASSERT_TRUE(bus.Read(2, kTorqueEnable.address, 1, &d).ok());
  EXPECT_EQ(d[0], 1);
}

TEST_F(DriverTest, PositionCommandsMoveTheServosAndReadingsComeBackInJointAngles) {
  DynamixelMotorDriver driver(&port_, kinematics_, &clock_, Options());
  const JointState target{0.4, -0.2, -0.1, 0.15};
  driver.CommandPosition(target);
  Settle();
  clock_.Advance(1.0);
  const EncoderReading r = driver.Read();
  for (Joint j : {Joint::kPan, Joint::kTilt, Joint::kLeftVergence, Joint::kRightVergence})
    EXPECT_NEAR(r.position[j], target[j], kRadPerTick) << JointName(j);
  EXPECT_NEAR(r.t_s, 1.0, 1e-9);  // the virtual clock did not move during the transaction
  // The tilt servo turned the other way: its ticks went up for a negative tilt.
  EXPECT_GT(emulator_.Truth(2).position_rad, 0.19);
}

TEST_F(DriverTest, CommandsBeyondTheJointLimitsNeverReachTheServos) {
  DynamixelMotorDriver driver(&port_, kinematics_, &clock_, Options());
  driver.CommandPosition({3.0, 2.0, -2.0, 2.0});
  Settle();
  clock_.Advance(2.0);
  const EncoderReading r = driver.Read();
  const auto& lim = kinematics_.Geometry().limits;
  EXPECT_NEAR(r.position.pan_rad, lim[0].max_rad, kRadPerTick);
  EXPECT_NEAR(r.position.tilt_rad, lim[1].max_rad, kRadPerTick);
  EXPECT_EQ(driver.Status(), DriverStatus::kOk);  // clamped, so no servo refused a goal
}

TEST_F(DriverTest, NarrowerConfiguredLimitsGoIntoTheServosAndClampCommands) {
  DynamixelHeadOptions o = Options();
  o.limits[0] = JointLimit{-0.5, 0.25};  // a cable: the pan may not use its whole range
  DynamixelMotorDriver driver(&port_, kinematics_, &clock_, o);
  dxl::DynamixelBus bus(&port_, Generous());
  std::vector<std::uint8_t> d;
  ASSERT_TRUE(bus.Read(1, kMaxPositionLimit.address, 4, &d).ok());
  EXPECT_EQ(dxl::FromLittleEndian(d.data(), 4, true), 2048 + std::lround(0.25 / kRadPerTick));
  driver.CommandPosition({1.0, 0, 0, 0});
  Settle();
  clock_.Advance(1.0);
  EXPECT_NEAR(driver.Read().position.pan_rad, 0.25, kRadPerTick);
}

TEST_F(DriverTest, VelocityModeAndBackToPosition) {
  DynamixelMotorDriver driver(&port_, kinematics_, &clock_, Options());
  driver.CommandVelocity({0.5, 0.0, 0.0, 0.0});
  Settle();
  clock_.Advance(0.5);
  EncoderReading r = driver.Read();
  EXPECT_NEAR(r.velocity.pan_rad_s, 0.5, kRadPerSPerUnit);
  EXPECT_GT(r.position.pan_rad, 0.2);
  driver.CommandPosition(r.position);
  Settle();
  clock_.Advance(0.5);
  r = driver.Read();
  EXPECT_NEAR(r.velocity.pan_rad_s, 0.0, kRadPerSPerUnit);
  EXPECT_EQ(driver.ModeSwitches(), 2);
}

TEST_F(DriverTest, AServoThatStopsAnsweringDisconnectsAndReconnectsWithoutARestart) {
  DynamixelHeadOptions o = Options();
  o.bus.reply_timeout_s = 0.05;
  o.bus.retries = 0;
  DynamixelMotorDriver driver(&port_, kinematics_, &clock_, o);
  driver.CommandPosition({0.2, 0, 0, 0});
  Settle();
  clock_.Advance(1.0);
  const EncoderReading before = driver.Read();
  dxl::EmulatorFaults f;
  f.silent_ids = {4};
  emulator_.SetFaults(f);
  for (int i = 0; i < o.failures_to_disconnect; ++i) driver.Read();
  EXPECT_EQ(driver.Status(), DriverStatus::kDisconnected);
  EXPECT_NE(driver.LastError().find("servo 4 on"), std::string::npos) << driver.LastError();
  EXPECT_NE(driver.LastError().find("right_vergence"), std::string::npos) << driver.LastError();
  // The last good reading stands; no command is sent while disconnected.
  EXPECT_NEAR(driver.Read().position.pan_rad, before.position.pan_rad, 1e-12);
  emulator_.SetFaults({});
  EXPECT_TRUE(driver.Reconnect());
  EXPECT_EQ(driver.Status(), DriverStatus::kOk);
  EXPECT_NEAR(driver.Read().position.pan_rad, 0.2, kRadPerTick);  // held where it was
}

TEST_F(DriverTest, AnOverloadIsAFaultNamingTheJoint) {
  DynamixelMotorDriver driver(&port_, kinematics_, &clock_, Options());
  dxl::EmulatorFaults f;
  f.overload_ids = {2};
  emulator_.SetFaults(f);
  driver.Read();
  EXPECT_EQ(driver.Status(), DriverStatus::kFault);
  EXPECT_NE(driver.LastError().find("servo 2 (tilt)"), std::string::npos) << driver.LastError();
  EXPECT_NE(driver.LastError().find("overload"), std::string::npos);
  EXPECT_FALSE(driver.Reconnect());  // the servo keeps its error until it is rebooted
  EXPECT_NE(driver.LastError().find("hardware error: overload"), std::string::npos);
}

TEST_F(DriverTest, APortThatDisappearsDisconnectsWithoutHanging) {
  DynamixelMotorDriver driver(&port_, kinematics_, &clock_, Options());
  device_.Disappear();
  driver.Read();
  EXPECT_EQ(driver.Status(), DriverStatus::kDisconnected);
  EXPECT_NE(driver.LastError().find("device gone"), std::string::npos) << driver.LastError();
  driver.CommandPosition({0.1, 0, 0, 0});  // dropped, no throw
}

TEST(DynamixelDriverConnect, AnAdapterUnpluggedAndPluggedInAgainReconnectsWithoutARestart) {
  // The port's name is a link (as /dev/serial/by-id/... is): the adapter goes, its link with it;
  // a new adapter comes up under the same name; Reconnect() opens the port again.
  VirtualClock clock;
  const std::string link = ::testing::TempDir() + "/ag_replugged_adapter";
  std::filesystem::remove(link);
  auto device = std::make_unique<PtyDevice>(link);
  auto emulator = std::make_unique<dxl::ServoEmulator>(std::vector<std::uint8_t>{1, 2, 3, 4}, &clock);
  emulator->Start(device.get());
  SerialPort port(link);
  DynamixelHeadOptions o;
  o.bus.reply_timeout_s = 0.2;
  DynamixelMotorDriver driver(&port, HeadKinematics(), &clock, o);
  ASSERT_EQ(driver.Status(), DriverStatus::kOk);
  device->Disappear();
  driver.Read();
  ASSERT_EQ(driver.Status(), DriverStatus::kDisconnected);
  emulator->Stop();
  emulator.reset();
  device.reset();
  EXPECT_FALSE(driver.Reconnect());  // nothing there yet: named, no throw
  EXPECT_NE(driver.LastError().find(link), std::string::npos) << driver.LastError();
  device = std::make_unique<PtyDevice>(link);  // plugged in again
  emulator = std::make_unique<dxl::ServoEmulator>(std::vector<std::uint8_t>{1, 2, 3, 4}, &clock);
  emulator->Start(device.get());
  EXPECT_TRUE(driver.Reconnect()) << driver.LastError();
  EXPECT_EQ(driver.Status(), DriverStatus::kOk);
  driver.CommandPosition({0.1, 0, 0, 0});
  // A sync write has no reply: a ping answered means the emulator has taken it (as Settle()).
  dxl::DynamixelBus probe(&port, o.bus);
  ASSERT_TRUE(probe.Ping(1).ok());
  clock.AdvanceTo(clock.NowSeconds() + 1.0);
  EXPECT_NEAR(driver.Read().position.pan_rad, 0.1, 0.002);
  emulator->Stop();
}

TEST(DynamixelDriverConnect, AMissingServoIsNamedWithItsJointAndPort) {
  VirtualClock clock;
  PtyDevice device;
  dxl::ServoEmulator emulator({1, 2, 3}, &clock);  // servo 4 is not on the bus
  emulator.Start(&device);
  SerialPort port(device.SlavePath());
  DynamixelHeadOptions o;
  o.bus.reply_timeout_s = 0.05;
  o.bus.retries = 0;
  try {
    DynamixelMotorDriver driver(&port, HeadKinematics(), &clock, o);
    FAIL() << "connected without servo 4";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("right_vergence (servo 4 on " + device.SlavePath() +
                                         "): does not answer a ping"),
              std::string::npos)
        << e.what();
  }
  emulator.Stop();
}

}  // namespace
}  // namespace ag
