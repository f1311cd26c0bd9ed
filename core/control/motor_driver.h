// The interface every pan/tilt/vergence motor driver implements (simulated or real). Commands are
// joint positions or velocities in JointState's conventions; readings are timestamped encoder
// values. Implementations are thread-safe: the control thread commands while the capture thread
// reads. A command with a non-finite value is rejected with CheckError and changes nothing.
#pragma once

#include <string>

#include "core/geometry/head_kinematics.h"

namespace ag {

struct EncoderReading {
  double t_s = 0.0;  // time of the reading on the driver's clock
  JointState position;
  JointRates velocity;
};

enum class DriverStatus { kOk, kDisconnected, kFault };

class MotorDriver {
 public:
  virtual ~MotorDriver() = default;
  // Move to the joint angles (clamped to the joint limits) along the driver's own profile.
  virtual void CommandPosition(const JointState& target) = 0;
  // Run at these joint rates (clamped to the velocity limits; stops at joint limits).
  virtual void CommandVelocity(const JointRates& rates) = 0;
  // Decelerate every joint to rest as fast as allowed and hold.
  virtual void Stop() = 0;
  virtual EncoderReading Read() = 0;
  virtual DriverStatus Status() const = 0;
  // Why the status is not kOk: the device, where and what ("servo 4 (right_vergence) on
  // /dev/ttyUSB0: no answer ..."); empty when kOk.
  virtual std::string StatusMessage() const { return ""; }
  // After a fault: connect again (no restart of the session); true when the motors are back.
  virtual bool Reconnect() { return Status() == DriverStatus::kOk; }
  // Torque on or off for every joint. Off: the joints are limp (they can be moved by hand) and
  // ignore commands until the torque is on again, which holds them where they then stand. False
  // when the driver has no torque to switch (a fixed head) or the switch failed (StatusMessage()).
  virtual bool SetTorque(bool on) {
    (void)on;
    return false;
  }
};

// The interface of a zoom lens driver.
struct ZoomReading {
  double t_s = 0.0;
  double zoom = 1.0;
};

class ZoomDriver {
 public:
  virtual ~ZoomDriver() = default;
  virtual void CommandZoom(double zoom) = 0;  // clamped to the lens range
  virtual ZoomReading Read() = 0;
  virtual DriverStatus Status() const = 0;
  virtual std::string StatusMessage() const { return ""; }
};

}  // namespace ag
