#include "core/geometry/ego_motion.h"

#include <cmath>
#include <limits>

#include "core/geometry/rotation.h"

namespace ag {

Eigen::Vector3d CameraAngularVelocity(const JointState& q, const JointRates& rates, Eye eye) {
  // World (base) frame angular velocity: each joint's rate about its current axis.
  const Eigen::Matrix3d base_from_pan = RotY(q.pan_rad);
  const Eigen::Matrix3d base_from_tilt = base_from_pan * RotX(q.tilt_rad);
  const Eigen::Matrix3d base_from_vergence = base_from_tilt * RotY(q.Vergence(eye));
  const double vergence_rate =
      eye == Eye::kLeft ? rates.left_vergence_rad_s : rates.right_vergence_rad_s;
  const Eigen::Vector3d omega_base = rates.pan_rad_s * Eigen::Vector3d::UnitY() +
                                     rates.tilt_rad_s * base_from_pan.col(0) +
                                     vergence_rate * base_from_tilt.col(1);
  const Eigen::Vector3d omega_joint = base_from_vergence.transpose() * omega_base;
  return {-omega_joint.x(), -omega_joint.y(), omega_joint.z()};  // joint frame -> optical frame
}

Eigen::Vector3d PaperEq8AngularVelocity(const JointState& q, const JointRates& rates, Eye eye) {
  const double th = q.Vergence(eye);
  const double th_dot = eye == Eye::kLeft ? rates.left_vergence_rad_s : rates.right_vergence_rad_s;
  const double tt = q.tilt_rad;
  return {std::cos(th) * rates.tilt_rad_s + std::sin(th) * std::sin(tt) * rates.pan_rad_s,
          std::cos(tt) * rates.pan_rad_s + th_dot,
          std::sin(th) * rates.tilt_rad_s - std::cos(th) * std::sin(tt) * rates.pan_rad_s};
}

Eigen::Vector2d RotationalImageFlow(const CameraIntrinsics& k, const Eigen::Vector2d& pixel,
                                    const Eigen::Vector3d& w) {
  const auto ideal = k.Undistort(k.PixelToNormalised(pixel));
  if (!ideal) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  const double x = ideal->x(), y = ideal->y();
  // A static point seen from a rotating camera moves as dP/dt = -omega x P; in normalised
  // coordinates (Longuet-Higgins and Prazdny) this gives:
  const Eigen::Vector2d ideal_rate(x * y * w.x() - (1.0 + x * x) * w.y() + y * w.z(),
                                   (1.0 + y * y) * w.x() - x * y * w.y() - x * w.z());
  return k.PixelJacobian(*ideal) * ideal_rate;
}

}  // namespace ag
