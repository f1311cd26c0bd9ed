// The safety layer between every controller and a motor driver: position commands are clamped
// inside the joint limits less a margin, velocity commands to the velocity limits and to zero at a
// limit the joint is pushing into, and a non-finite command stops the motors instead of reaching
// them. Counts what it had to correct so the engine can report it. Thread-safe if the inner driver
// is.
#pragma once

#include <array>
#include <atomic>

#include "core/control/motor_driver.h"

namespace ag {

struct SafetyOptions {
  double limit_margin_rad = 0.0087;  // stay 0.5 deg inside each joint limit
  std::array<double, kNumJoints> max_velocity_rad_s = {4.0, 4.0, 6.0, 6.0};
  bool Check() const;
};

class SafeMotorDriver : public MotorDriver {
 public:
  SafeMotorDriver(MotorDriver* inner, const HeadKinematics& kinematics,
                  const SafetyOptions& options = {});

  void CommandPosition(const JointState& target) override;
  void CommandVelocity(const JointRates& rates) override;
  void Stop() override { inner_->Stop(); }
  EncoderReading Read() override { return inner_->Read(); }
  DriverStatus Status() const override { return inner_->Status(); }
  std::string StatusMessage() const override { return inner_->StatusMessage(); }
  bool Reconnect() override { return inner_->Reconnect(); }
  bool SetTorque(bool on) override { return inner_->SetTorque(on); }

  long ClampedCommands() const { return clamped_.load(); }
  long RejectedCommands() const { return rejected_.load(); }
  // The range commands are kept in (limits less the margin).
  JointLimit SafeRange(Joint joint) const;

 private:
  MotorDriver* inner_;
  HeadKinematics kinematics_;
  SafetyOptions options_;
  std::atomic<long> clamped_{0}, rejected_{0};
};

}  // namespace ag
