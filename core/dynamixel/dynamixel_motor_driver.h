// The head's pan, tilt and vergence joints on X-series Dynamixel servos (Protocol 2.0), as a
// MotorDriver. Connect() pings every servo, reads its hardware error status, and with the torque
// off writes position mode, no return delay, the joint limits (as the servos' own position limits,
// so a command beyond them is refused by the servo too) and the velocity limit; then torques on
// where the servo stands. Position commands are one sync write of the goal positions (the head
// controller profiles them at its tick rate); velocity commands switch the servos to velocity mode
// (torque off for the switch, as the servos require) and sync write the goal velocities. Read() is
// one sync read of present velocity and position for all joints, timestamped at the middle of the
// transaction. A servo that stops answering, a corrupt reply or an alert makes Status()
// kDisconnected or kFault with the servo, joint, port and cause in LastError(); Reconnect() tries
// again without a restart. Thread-safe (one mutex around the bus).
#pragma once

#include <array>
#include <atomic>
#include <mutex>
#include <optional>
#include <string>

#include "core/control/motor_driver.h"
#include "core/dynamixel/dynamixel_bus.h"
#include "core/util/clock.h"

namespace ag {

struct DynamixelJoint {
  std::uint8_t id = 1;
  int direction = 1;        // +1: the joint angle grows with the servo's ticks; -1: opposite
  double offset_rad = 0.0;  // the joint angle when the servo is at its centre tick (2048)
};

struct DynamixelHeadOptions {
  // Per joint (pan, tilt, left vergence, right vergence).
  std::array<DynamixelJoint, kNumJoints> joints = {
      DynamixelJoint{1, 1, 0.0}, DynamixelJoint{2, 1, 0.0}, DynamixelJoint{3, 1, 0.0},
      DynamixelJoint{4, 1, 0.0}};
  std::array<double, kNumJoints> max_velocity_rad_s = {4.0, 4.0, 4.5, 4.5};  // written as limit
  // Narrower joint limits than the head kinematics' (e.g. cables, a bracket); unset: those.
  std::array<std::optional<JointLimit>, kNumJoints> limits;
  dxl::BusOptions bus;
  int failures_to_disconnect = 3;  // consecutive failed reads before Status() is kDisconnected
  bool Check() const;
};

class DynamixelMotorDriver : public MotorDriver {
 public:
  // The link and clock must outlive the driver. Throws std::runtime_error (naming the servo, its
  // joint and the port) when a servo does not answer or refuses its configuration.
  DynamixelMotorDriver(ByteLink* link, const HeadKinematics& kinematics, Clock* clock,
                       const DynamixelHeadOptions& options = {});
  ~DynamixelMotorDriver() override;  // torque stays on: the head holds where it is

  void CommandPosition(const JointState& target) override;
  void CommandVelocity(const JointRates& rates) override;
  void Stop() override;
  EncoderReading Read() override;
  DriverStatus Status() const override;

  std::string LastError() const;
  std::string StatusMessage() const override { return LastError(); }
  // Tries Connect() again (after a fault); false with LastError() set if it fails.
  bool Reconnect() override;
  // Torque on or off for every joint (off: the head can be moved by hand; on: each servo holds
  // where it stands). False, with LastError() set, when a servo refuses or does not answer.
  bool SetTorque(bool on) override;
  dxl::BusCounters Counters() const;
  long ModeSwitches() const { return mode_switches_.load(); }

  // Joint angle <-> servo ticks with this configuration.
  std::int32_t TicksOf(Joint joint, double angle_rad) const;
  double AngleOf(Joint joint, std::int64_t ticks) const;

 private:
  void Connect();  // throws
  void SetModeLocked(std::uint8_t mode);
  // Writes joint i's goal where its servo stands (before the torque goes on); "" or why not.
  std::string HoldHereLocked(int i);
  void SetTorqueErrorLocked(const std::string& message);
  std::vector<std::uint8_t> Ids() const;
  void FailLocked(DriverStatus status, const std::string& message);
  std::string JointOf(std::uint8_t id) const;
  // The kinematics' limit of a joint, narrowed by the options' (throws if they do not overlap).
  JointLimit LimitOf(int joint) const;

  HeadKinematics kinematics_;
  Clock* clock_;
  DynamixelHeadOptions options_;
  mutable std::mutex mutex_;
  dxl::DynamixelBus bus_;
  std::uint8_t mode_ = 0;  // the servos' operating mode as last written
  bool torque_on_ = true;  // false after SetTorque(false): commands are not sent
  // Written with mutex_ and state_mutex_ held; read with either, so the status can be read while a
  // bus transaction is in progress (a front end's status bar never waits for a timeout).
  mutable std::mutex state_mutex_;
  DriverStatus status_ = DriverStatus::kDisconnected;
  std::string last_error_;
  std::string last_torque_error_;  // why the last torque switch was refused (the head still ok)
  int failures_ = 0;
  std::atomic<long> mode_switches_{0};
  EncoderReading last_;
};

}  // namespace ag
