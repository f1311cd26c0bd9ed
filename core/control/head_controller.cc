#include "core/control/head_controller.h"

#include "core/control/braking.h"

#include <algorithm>
#include <cmath>

#include "core/util/check.h"
#include "core/util/logging.h"

namespace ag {

bool HeadControllerOptions::Check() const {
  if (!(watchdog_s > 0)) return false;
  for (int i = 0; i < kNumJoints; ++i)
    if (!(max_velocity_rad_s[i] > 0) || !(max_acceleration_rad_s2[i] > 0)) return false;
  return true;
}

HeadController::HeadController(MotorDriver* driver, const HeadControllerOptions& options)
    : driver_(driver), options_(options) {
  THROW_CHECK_MSG(driver_ != nullptr, "the head controller needs a driver");
  THROW_CHECK_MSG(options_.Check(), "invalid head controller options");
}

void HeadController::SetTarget(const JointTarget& target) {
  std::lock_guard<std::mutex> lock(mutex_);
  target_ = target;
}

void HeadController::Tick(double t, double dt) {
  std::optional<JointTarget> target;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    target = target_;
  }
  if (restart_.exchange(false) || !initialised_) {
    setpoint_ = driver_->Read().position;
    velocity_.setZero();
    initialised_ = true;
  }
  const bool fresh = target && t - target->t_s <= options_.watchdog_s && target->joints.AllFinite();
  if (!fresh) {
    if (!holding_) {
      holding_ = true;
      ++watchdog_events_;
      if (target) {
        AG_LOG(WARNING) << "watchdog: no fresh target for " << options_.watchdog_s
                        << " s; holding the head";
      }
      // Hold where the head is now, without a jolt.
      setpoint_ = driver_->Read().position;
      velocity_.setZero();
      driver_->CommandPosition(setpoint_);
    }
    return;
  }
  holding_ = false;
  if (!(dt > 0)) return;
  // Per joint: the fastest speed that still stops at the target, limited by the acceleration.
  Eigen::Vector4d q = setpoint_.AsVector();
  const Eigen::Vector4d goal = target->joints.AsVector();
  const Eigen::Vector4d rates(target->rates.pan_rad_s, target->rates.tilt_rad_s,
                              target->rates.left_vergence_rad_s, target->rates.right_vergence_rad_s);
  for (int i = 0; i < kNumJoints; ++i) {
    const double vmax = options_.max_velocity_rad_s[i], amax = options_.max_acceleration_rad_s2[i];
    if (target->velocity_mode[i]) {
      const double v_des = std::isfinite(rates(i)) ? std::clamp(rates(i), -vmax, vmax) : 0.0;
      velocity_(i) += std::clamp(v_des - velocity_(i), -amax * dt, amax * dt);
      q(i) += velocity_(i) * dt;
      if (options_.velocity_limits) {
        const JointLimit& l = (*options_.velocity_limits)[i];
        if (q(i) <= l.min_rad || q(i) >= l.max_rad) {
          q(i) = std::clamp(q(i), l.min_rad, l.max_rad);
          velocity_(i) = 0.0;
        }
      }
      continue;
    }
    const double e = goal(i) - q(i);
    const double v_des = std::copysign(std::min(vmax, BrakingSpeed(std::abs(e), amax, dt)), e);
    velocity_(i) += std::clamp(v_des - velocity_(i), -amax * dt, amax * dt);
    q(i) += velocity_(i) * dt;
    if ((goal(i) - q(i)) * e <= 0.0 && std::abs(velocity_(i)) <= amax * dt) {
      q(i) = goal(i);
      velocity_(i) = 0.0;
    }
  }
  setpoint_ = JointState::FromVector(q);
  driver_->CommandPosition(setpoint_);
}

}  // namespace ag
