// The control loop's head controller, run at a fixed rate (100-200 Hz): it takes the latest joint
// target from the behaviour, limits velocity and acceleration (a trapezoidal profile per joint),
// and sends setpoints through the safety layer. Watchdog: a target older than `watchdog_s` holds
// the head where it is. Not thread-safe: the control thread owns it; targets arrive through
// SetTarget from any thread (a mutex guards the target).
#pragma once

#include <array>
#include <atomic>
#include <mutex>
#include <optional>

#include "core/control/safety.h"

namespace ag {

struct JointTarget {
  JointState joints;
  double t_s = 0.0;  // when the behaviour issued it
  // Joints driven by velocity instead of position (the attention tracker's pan and tilt velocity
  // controllers, section 3.4): the controller ramps to `rates` within the acceleration limit and
  // ignores `joints` for them.
  std::array<bool, kNumJoints> velocity_mode = {false, false, false, false};
  JointRates rates;
  // The lens zoom to pursue (nullopt: leave the zoom where it is). The engine passes it to the
  // zoom driver; the controller itself drives the joints only.
  std::optional<double> zoom;
};

struct HeadControllerOptions {
  double watchdog_s = 0.2;  // hold the head when the newest target is older than this
  std::array<double, kNumJoints> max_velocity_rad_s = {3.5, 3.5, 5.0, 5.0};
  std::array<double, kNumJoints> max_acceleration_rad_s2 = {18.0, 18.0, 35.0, 35.0};
  // Velocity-driven joints stop at these (no wind-up past what the safety layer lets through);
  // unset: no limit here. The engine sets them to the safety layer's ranges.
  std::optional<std::array<JointLimit, kNumJoints>> velocity_limits;
  bool Check() const;
};

class HeadController {
 public:
  HeadController(MotorDriver* driver, const HeadControllerOptions& options = {});

  void SetTarget(const JointTarget& target);
  // One control step at time t (seconds, the engine's clock); dt is the time since the last step.
  void Tick(double t_s, double dt_s);
  bool Holding() const { return holding_; }
  // The next Tick starts again from where the head stands (its encoders), at rest: after the
  // motors were reconnected or their torque was off. Thread-safe.
  void Restart() { restart_ = true; }
  // Times the watchdog has engaged.
  int WatchdogEvents() const { return watchdog_events_; }
  JointState Setpoint() const { return setpoint_; }

 private:
  MotorDriver* driver_;
  HeadControllerOptions options_;
  std::mutex mutex_;
  std::optional<JointTarget> target_;
  bool initialised_ = false, holding_ = false;
  std::atomic<bool> restart_{false};
  int watchdog_events_ = 0;
  JointState setpoint_;
  Eigen::Vector4d velocity_ = Eigen::Vector4d::Zero();
};

}  // namespace ag
