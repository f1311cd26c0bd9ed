// Simulated motors: per-joint velocity and acceleration limits, joint limits (from the head
// geometry), encoder resolution and command latency; position mode follows a time-optimal
// trapezoidal profile, velocity mode ramps at the acceleration limit. Time comes from a Clock:
// every call first integrates the motion up to the clock's present (1 ms steps), so with a
// VirtualClock the motion is deterministic. Thread-safe.
#pragma once

#include <array>
#include <deque>
#include <mutex>

#include "core/control/motor_driver.h"
#include "core/util/clock.h"

namespace ag {

struct MotorLimits {
  // Per joint (pan, tilt, left vergence, right vergence).
  std::array<double, kNumJoints> max_velocity_rad_s = {4.0, 4.0, 6.0, 6.0};  // ~230-340 deg/s
  std::array<double, kNumJoints> max_acceleration_rad_s2 = {20.0, 20.0, 40.0, 40.0};
  double encoder_resolution_rad = 2.18e-5;  // 0.00125 deg per count (the CV-head's pan encoders)
  double latency_s = 0.005;                 // from a command to the motors acting on it
  bool Check() const;
};

class SimulatedMotorDriver : public MotorDriver {
 public:
  SimulatedMotorDriver(const HeadKinematics& kinematics, const MotorLimits& limits, Clock* clock,
                       const JointState& initial = JointState());

  void CommandPosition(const JointState& target) override;
  void CommandVelocity(const JointRates& rates) override;
  void Stop() override;
  EncoderReading Read() override;
  DriverStatus Status() const override { return DriverStatus::kOk; }
  bool SetTorque(bool on) override;
  const MotorLimits& Limits() const { return limits_; }

  // The true (unquantised) joint state, for ground truth.
  JointState TruePosition();

 private:
  enum class Mode { kPosition, kVelocity };
  struct Command {
    double effective_s;
    Mode mode;
    Eigen::Vector4d value;
  };
  void AdvanceLocked(double t_s);
  void StepLocked(double dt);

  const HeadKinematics kinematics_;
  const MotorLimits limits_;
  Clock* clock_;
  std::mutex mutex_;
  double t_s_;
  Eigen::Vector4d q_, v_;
  Mode mode_ = Mode::kPosition;
  Eigen::Vector4d target_;  // position target or velocity command
  bool torque_on_ = true;
  std::deque<Command> pending_;
};

// A zoom lens with a finite zoom speed: the CV-head's SONY FCB-IX11A takes about 1.1 s from 1x to
// 9.5x, so the default rate is 7.7 zoom units per second. Thread-safe.
class SimulatedZoomDriver : public ZoomDriver {
 public:
  SimulatedZoomDriver(double zoom_min, double zoom_max, Clock* clock, double initial_zoom = 1.0,
                      double rate_per_s = 8.5 / 1.1);
  void CommandZoom(double zoom) override;
  ZoomReading Read() override;
  DriverStatus Status() const override { return DriverStatus::kOk; }

 private:
  void AdvanceLocked(double t_s);
  const double zoom_min_, zoom_max_, rate_;
  Clock* clock_;
  std::mutex mutex_;
  double t_s_, zoom_, target_;
};

}  // namespace ag
