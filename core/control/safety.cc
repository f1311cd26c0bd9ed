#include "core/control/safety.h"

#include <algorithm>
#include <cmath>

#include "core/util/check.h"
#include "core/util/logging.h"

namespace ag {

bool SafetyOptions::Check() const {
  if (!(limit_margin_rad >= 0)) return false;
  for (double v : max_velocity_rad_s)
    if (!(v > 0)) return false;
  return true;
}

SafeMotorDriver::SafeMotorDriver(MotorDriver* inner, const HeadKinematics& kinematics,
                                 const SafetyOptions& options)
    : inner_(inner), kinematics_(kinematics), options_(options) {
  THROW_CHECK_MSG(inner_ != nullptr, "the safety layer needs a driver");
  THROW_CHECK_MSG(options_.Check(), "invalid safety options");
  for (int i = 0; i < kNumJoints; ++i) {
    const auto& l = kinematics_.Geometry().limits[i];
    THROW_CHECK_MSG(
        l.max_rad - l.min_rad > 2 * options_.limit_margin_rad,
        "joint " << JointName(static_cast<Joint>(i)) << " range is narrower than twice the margin");
  }
}

JointLimit SafeMotorDriver::SafeRange(Joint joint) const {
  const auto& l = kinematics_.Geometry().limits[static_cast<int>(joint)];
  return {l.min_rad + options_.limit_margin_rad, l.max_rad - options_.limit_margin_rad};
}

void SafeMotorDriver::CommandPosition(const JointState& target) {
  if (!target.AllFinite()) {
    ++rejected_;
    AG_LOG(ERROR) << "safety: non-finite position command; stopping the motors";
    inner_->Stop();
    return;
  }
  JointState safe = target;
  bool clamped = false;
  for (int i = 0; i < kNumJoints; ++i) {
    const JointLimit r = SafeRange(static_cast<Joint>(i));
    double& v = safe[static_cast<Joint>(i)];
    const double c = std::clamp(v, r.min_rad, r.max_rad);
    clamped |= c != v;
    v = c;
  }
  if (clamped) ++clamped_;
  inner_->CommandPosition(safe);
}

void SafeMotorDriver::CommandVelocity(const JointRates& rates) {
  double v[kNumJoints] = {rates.pan_rad_s, rates.tilt_rad_s, rates.left_vergence_rad_s,
                          rates.right_vergence_rad_s};
  for (double x : v) {
    if (!std::isfinite(x)) {
      ++rejected_;
      AG_LOG(ERROR) << "safety: non-finite velocity command; stopping the motors";
      inner_->Stop();
      return;
    }
  }
  const JointState q = inner_->Read().position;
  bool clamped = false;
  for (int i = 0; i < kNumJoints; ++i) {
    const double c =
        std::clamp(v[i], -options_.max_velocity_rad_s[i], options_.max_velocity_rad_s[i]);
    const JointLimit r = SafeRange(static_cast<Joint>(i));
    const double qi = q[static_cast<Joint>(i)];
    double out = c;
    if ((qi >= r.max_rad && c > 0) || (qi <= r.min_rad && c < 0))
      out = 0.0;  // pushing into a limit
    clamped |= out != v[i];
    v[i] = out;
  }
  if (clamped) ++clamped_;
  inner_->CommandVelocity({v[0], v[1], v[2], v[3]});
}

}  // namespace ag
