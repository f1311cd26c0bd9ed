#include "core/geometry/head_ik.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/util/check.h"

namespace ag {
namespace {

using Residual = Eigen::Matrix<double, 5, 1>;

// Angular errors of the target in each camera (x: atan2(X, Z), y: atan2(Y, |XZ|)), plus the
// redundancy residual.
Residual Residuals(const HeadKinematics& kin, const Eigen::Vector4d& x,
                   const Eigen::Vector3d& target, IkRedundancy redundancy, double held_pan) {
  const JointState q = JointState::FromVector(x);
  Residual r;
  for (int e = 0; e < 2; ++e) {
    const Eye eye = e == 0 ? Eye::kLeft : Eye::kRight;
    const Eigen::Vector3d p = kin.WorldFromCamera(q, eye).inverse() * target;
    r(2 * e) = std::atan2(p.x(), p.z());
    r(2 * e + 1) = std::atan2(p.y(), std::hypot(p.x(), p.z()));
  }
  r(4) = redundancy == IkRedundancy::kSymmetricVergence ? x(2) + x(3) : x(0) - held_pan;
  return r;
}

Eigen::Vector4d ClampToLimits(const HeadKinematics& kin, const Eigen::Vector4d& x) {
  return kin.Clamp(JointState::FromVector(x)).AsVector();
}

bool AtLimit(const HeadKinematics& kin, const Eigen::Vector4d& x, std::string* which) {
  for (int i = 0; i < kNumJoints; ++i) {
    const auto& l = kin.Geometry().limits[i];
    if (x(i) <= l.min_rad + 1e-9 || x(i) >= l.max_rad - 1e-9) {
      *which = JointName(static_cast<Joint>(i));
      return true;
    }
  }
  return false;
}

// Eq 3 applied from the tilt axis: exact for heads whose only offsets are the tilt height and
// optical centres along their optical axes (the default head), a close start otherwise.
std::optional<JointState> ClosedFormGuess(const HeadKinematics& kin,
                                          const Eigen::Vector3d& target) {
  const Eigen::Vector3d p_base = kin.WorldFromBase().inverse() * target;
  const Eigen::Vector3d p_tilt_origin =
      p_base - Eigen::Vector3d(0, kin.Geometry().tilt_above_pan_m, 0);
  const auto guess = SymmetricInverseKinematics(p_tilt_origin, kin.Geometry().baseline_m);
  if (!guess) return std::nullopt;
  return kin.Clamp(guess->ToJointState());
}

}  // namespace

const char* IkStatusName(IkStatus status) {
  switch (status) {
    case IkStatus::kOk:
      return "ok";
    case IkStatus::kBehindHead:
      return "behind_head";
    case IkStatus::kJointLimit:
      return "joint_limit";
    case IkStatus::kNotConverged:
      return "not_converged";
  }
  return "?";
}

double FixationErrorRad(const HeadKinematics& kin, const JointState& q,
                        const Eigen::Vector3d& target) {
  double worst = 0.0;
  for (Eye eye : {Eye::kLeft, Eye::kRight}) {
    const Eigen::Vector3d to_target = target - kin.CameraCentre(q, eye);
    const Eigen::Vector3d axis = kin.OpticalAxis(q, eye);
    // atan2 of |cross| and dot keeps precision for tiny angles (acos would floor at ~1.5e-8 rad).
    worst = std::max(worst, std::atan2(to_target.cross(axis).norm(), to_target.dot(axis)));
  }
  return worst;
}

IkResult SolveFixationIk(const HeadKinematics& kin, const Eigen::Vector3d& target,
                         const IkOptions& options) {
  JointState initial = ClosedFormGuess(kin, target).value_or(JointState{});
  if (options.redundancy == IkRedundancy::kHoldPan) initial.pan_rad = 0.0;
  return SolveFixationIk(kin, target, initial, options);
}

IkResult SolveFixationIk(const HeadKinematics& kin, const Eigen::Vector3d& target,
                         const JointState& initial, const IkOptions& options) {
  THROW_CHECK_MSG(options.Check(), "invalid IK options");
  IkResult result;
  result.joints = kin.Clamp(initial);
  if (!target.allFinite() || !initial.AllFinite()) {
    result.status = IkStatus::kNotConverged;
    result.message = "target or initial joints are not finite";
    return result;
  }
  // In front of the head: positive depth along the base z axis, seen from the tilt axis.
  const Eigen::Vector3d p_base = kin.WorldFromBase().inverse() * target;
  if (p_base.z() <= kin.Geometry().vergence_forward_m) {
    result.status = IkStatus::kBehindHead;
    result.message = "target is not in front of the head";
    return result;
  }

  const double held_pan = initial.pan_rad;
  Eigen::Vector4d x = ClampToLimits(kin, initial.AsVector());
  Residual r = Residuals(kin, x, target, options.redundancy, held_pan);
  double cost = r.squaredNorm();
  // Start from the closed-form guess instead when it is better (one residual evaluation).
  if (options.redundancy == IkRedundancy::kSymmetricVergence) {
    if (const auto guess = ClosedFormGuess(kin, target)) {
      const Eigen::Vector4d xg = guess->AsVector();
      const Residual rg = Residuals(kin, xg, target, options.redundancy, held_pan);
      if (rg.squaredNorm() < cost) x = xg, r = rg, cost = rg.squaredNorm();
    }
  }
  double lambda = 1e-3;
  const double h = 1e-7;
  int it = 0;
  bool stalled = false;
  for (; it < options.max_iterations; ++it) {
    if (r.head<4>().cwiseAbs().maxCoeff() < 0.1 * options.accept_error_rad && std::abs(r(4)) < 1e-9)
      break;
    Eigen::Matrix<double, 5, 4> jac;
    for (int j = 0; j < 4; ++j) {
      Eigen::Vector4d xp = x, xm = x;
      xp(j) += h;
      xm(j) -= h;
      jac.col(j) = (Residuals(kin, xp, target, options.redundancy, held_pan) -
                    Residuals(kin, xm, target, options.redundancy, held_pan)) /
                   (2.0 * h);
    }
    const Eigen::Matrix4d jtj = jac.transpose() * jac;
    const Eigen::Vector4d jtr = jac.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 20 && !improved; ++tries) {
      Eigen::Matrix4d a = jtj;
      a.diagonal() += lambda * jtj.diagonal() + Eigen::Vector4d::Constant(1e-12);
      const Eigen::Vector4d step = -a.ldlt().solve(jtr);
      const Eigen::Vector4d x_new = ClampToLimits(kin, x + step);
      const Residual r_new = Residuals(kin, x_new, target, options.redundancy, held_pan);
      const double cost_new = r_new.squaredNorm();
      if (cost_new < cost) {
        improved = true;
        const double moved = (x_new - x).cwiseAbs().maxCoeff();
        x = x_new;
        r = r_new;
        cost = cost_new;
        lambda = std::max(lambda / 3.0, 1e-12);
        if (moved < 1e-14) tries = 20;
      } else {
        lambda *= 5.0;
      }
    }
    if (!improved) {
      stalled = true;
      break;  // a local minimum (at a limit or where the axes cannot meet)
    }
  }

  result.joints = JointState::FromVector(x);
  result.iterations = it;
  result.max_error_rad = FixationErrorRad(kin, result.joints, target);
  std::string limit_joint;
  if (result.max_error_rad <= options.accept_error_rad) {
    result.status = IkStatus::kOk;
  } else if (stalled && result.max_error_rad <= options.skew_accept_rad &&
             !AtLimit(kin, x, &limit_joint)) {
    result.status = IkStatus::kOk;  // the best fixation of a head whose axes cannot meet
    std::ostringstream msg;
    msg << "the optical axes cannot meet: vertical residual " << result.max_error_rad << " rad";
    result.message = msg.str();
  } else if (AtLimit(kin, x, &limit_joint)) {
    result.status = IkStatus::kJointLimit;
    std::ostringstream msg;
    msg << "target needs " << limit_joint << " beyond its limit (residual " << result.max_error_rad
        << " rad)";
    result.message = msg.str();
  } else {
    result.status = IkStatus::kNotConverged;
    std::ostringstream msg;
    msg << "no exact fixation found (residual " << result.max_error_rad << " rad after " << it
        << " iterations)";
    result.message = msg.str();
  }
  return result;
}

}  // namespace ag
