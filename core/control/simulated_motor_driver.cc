#include "core/control/simulated_motor_driver.h"

#include "core/control/braking.h"

#include <algorithm>
#include <cmath>

#include "core/util/check.h"

namespace ag {
namespace {
constexpr double kStepS = 0.001;

Eigen::Vector4d RatesVector(const JointRates& r) {
  return {r.pan_rad_s, r.tilt_rad_s, r.left_vergence_rad_s, r.right_vergence_rad_s};
}
}  // namespace

bool MotorLimits::Check() const {
  for (int i = 0; i < kNumJoints; ++i)
    if (!(max_velocity_rad_s[i] > 0) || !(max_acceleration_rad_s2[i] > 0)) return false;
  return encoder_resolution_rad >= 0 && latency_s >= 0 && std::isfinite(latency_s);
}

SimulatedMotorDriver::SimulatedMotorDriver(const HeadKinematics& kinematics,
                                           const MotorLimits& limits, Clock* clock,
                                           const JointState& initial)
    : kinematics_(kinematics), limits_(limits), clock_(clock) {
  THROW_CHECK_MSG(limits_.Check(), "invalid motor limits");
  THROW_CHECK_MSG(clock_ != nullptr, "the motor driver needs a clock");
  THROW_CHECK_MSG(initial.AllFinite(), "initial joint state is not finite");
  t_s_ = clock_->NowSeconds();
  q_ = kinematics_.Clamp(initial).AsVector();
  v_.setZero();
  target_ = q_;
}

void SimulatedMotorDriver::CommandPosition(const JointState& target) {
  THROW_CHECK_MSG(target.AllFinite(),
                  "position command is not finite; the head holds its position");
  std::lock_guard<std::mutex> lock(mutex_);
  AdvanceLocked(clock_->NowSeconds());
  if (!torque_on_) return;
  pending_.push_back(
      {t_s_ + limits_.latency_s, Mode::kPosition, kinematics_.Clamp(target).AsVector()});
}

void SimulatedMotorDriver::CommandVelocity(const JointRates& rates) {
  const Eigen::Vector4d r = RatesVector(rates);
  THROW_CHECK_MSG(r.allFinite(), "velocity command is not finite; the head holds its position");
  std::lock_guard<std::mutex> lock(mutex_);
  AdvanceLocked(clock_->NowSeconds());
  if (!torque_on_) return;
  Eigen::Vector4d clamped;
  for (int i = 0; i < kNumJoints; ++i)
    clamped(i) = std::clamp(r(i), -limits_.max_velocity_rad_s[i], limits_.max_velocity_rad_s[i]);
  pending_.push_back({t_s_ + limits_.latency_s, Mode::kVelocity, clamped});
}

void SimulatedMotorDriver::Stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  AdvanceLocked(clock_->NowSeconds());
  pending_.clear();  // a stop overrides commands still in flight, and acts at once
  mode_ = Mode::kVelocity;
  target_.setZero();
}

bool SimulatedMotorDriver::SetTorque(bool on) {
  std::lock_guard<std::mutex> lock(mutex_);
  AdvanceLocked(clock_->NowSeconds());
  // Limp or holding, the joints stop where they are (the simulated head has no gravity and no
  // hand to move it) and forget the commands in flight.
  pending_.clear();
  v_.setZero();
  mode_ = Mode::kPosition;
  target_ = q_;
  torque_on_ = on;
  return true;
}

EncoderReading SimulatedMotorDriver::Read() {
  std::lock_guard<std::mutex> lock(mutex_);
  AdvanceLocked(clock_->NowSeconds());
  EncoderReading r;
  r.t_s = t_s_;
  Eigen::Vector4d q = q_;
  if (limits_.encoder_resolution_rad > 0)
    q = (q_ / limits_.encoder_resolution_rad).array().round() * limits_.encoder_resolution_rad;
  r.position = JointState::FromVector(q);
  r.velocity = {v_(0), v_(1), v_(2), v_(3)};
  return r;
}

JointState SimulatedMotorDriver::TruePosition() {
  std::lock_guard<std::mutex> lock(mutex_);
  AdvanceLocked(clock_->NowSeconds());
  return JointState::FromVector(q_);
}

void SimulatedMotorDriver::AdvanceLocked(double t) {
  while (t_s_ + 1e-12 < t) {
    // Apply commands that have become effective.
    while (!pending_.empty() && pending_.front().effective_s <= t_s_ + 1e-12) {
      mode_ = pending_.front().mode;
      target_ = pending_.front().value;
      pending_.pop_front();
    }
    const double dt = std::min(kStepS, t - t_s_);
    StepLocked(dt);
    t_s_ += dt;
  }
}

void SimulatedMotorDriver::StepLocked(double dt) {
  for (int i = 0; i < kNumJoints; ++i) {
    const double vmax = limits_.max_velocity_rad_s[i], amax = limits_.max_acceleration_rad_s2[i];
    const auto& lim = kinematics_.Geometry().limits[i];
    double v_des;
    if (mode_ == Mode::kPosition) {
      // Time-optimal approach: the fastest speed from which the joint can still stop at the target.
      const double e = target_(i) - q_(i);
      v_des = std::copysign(std::min(vmax, BrakingSpeed(std::abs(e), amax, dt)), e);
    } else {
      v_des = target_(i);
    }
    // Never run into a joint limit: cap the speed toward it by the braking distance.
    v_des = std::min(v_des, BrakingSpeed(lim.max_rad - q_(i), amax, dt));
    v_des = std::max(v_des, -BrakingSpeed(q_(i) - lim.min_rad, amax, dt));
    const double v_new = v_(i) + std::clamp(v_des - v_(i), -amax * dt, amax * dt);
    double q_new = q_(i) + v_new * dt;
    if (mode_ == Mode::kPosition && std::abs(target_(i) - q_new) < 1e-12 + amax * dt * dt &&
        std::abs(v_new) <= amax * dt) {
      q_new = target_(i);  // land on the target instead of dithering around it
      v_(i) = 0.0;
      q_(i) = q_new;
      continue;
    }
    q_(i) = std::clamp(q_new, lim.min_rad, lim.max_rad);
    v_(i) = v_new;
  }
}

}  // namespace ag
