#include "core/geometry/head_kinematics.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/rotation.h"
#include "core/util/check.h"

namespace ag {

const char* JointName(Joint joint) {
  switch (joint) {
    case Joint::kPan:
      return "pan";
    case Joint::kTilt:
      return "tilt";
    case Joint::kLeftVergence:
      return "left_vergence";
    case Joint::kRightVergence:
      return "right_vergence";
  }
  return "?";
}

double& JointState::operator[](Joint j) {
  switch (j) {
    case Joint::kPan:
      return pan_rad;
    case Joint::kTilt:
      return tilt_rad;
    case Joint::kLeftVergence:
      return left_vergence_rad;
    case Joint::kRightVergence:
      break;
  }
  return right_vergence_rad;
}

double JointState::operator[](Joint j) const { return const_cast<JointState&>(*this)[j]; }

bool HeadGeometry::Check() const {
  if (!(baseline_m > 0.0) || !std::isfinite(baseline_m)) return false;
  if (!std::isfinite(tilt_above_pan_m) || !std::isfinite(vergence_forward_m)) return false;
  if (!left_camera_offset_m.allFinite() || !right_camera_offset_m.allFinite()) return false;
  for (const Eigen::Vector3d& r : {left_camera_rotation, right_camera_rotation})
    if (!r.allFinite() || r.norm() > kPi / 6.0) return false;
  for (const auto& l : limits) {
    if (!std::isfinite(l.min_rad) || !std::isfinite(l.max_rad) || l.min_rad > l.max_rad)
      return false;
    if (l.min_rad < -kPi || l.max_rad > kPi) return false;
  }
  return true;
}

bool HeadGeometry::IsIdeal() const {
  return tilt_above_pan_m == 0.0 && vergence_forward_m == 0.0 && left_camera_offset_m.isZero(0) &&
         right_camera_offset_m.isZero(0) && left_camera_rotation.isZero(0) &&
         right_camera_rotation.isZero(0);
}

HeadGeometry HeadGeometry::Ideal(double baseline_m) {
  HeadGeometry g;
  g.baseline_m = baseline_m;
  return g;
}

HeadGeometry HeadGeometry::Default() {
  HeadGeometry g;
  g.baseline_m = 0.30;
  g.tilt_above_pan_m = 0.10;
  g.left_camera_offset_m = Eigen::Vector3d(0.0, 0.0, 0.03);
  g.right_camera_offset_m = Eigen::Vector3d(0.0, 0.0, 0.03);
  return g;
}

Eigen::Isometry3d HeadGeometry::VergenceFromCamera(Eye eye) const {
  Eigen::Isometry3d vergence_from_camera = Eigen::Isometry3d::Identity();
  vergence_from_camera.translation() = CameraOffset(eye);
  const Eigen::Vector3d& r = CameraRotation(eye);
  const Eigen::Matrix3d mount =
      r.norm() > 0.0 ? Eigen::AngleAxisd(r.norm(), r.normalized()).matrix()
                     : Eigen::Matrix3d::Identity();
  // OpenCV optical frame (x right, y down) = joint frame (x left, y up) turned 180 deg about z.
  vergence_from_camera.linear() = mount * Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();
  return vergence_from_camera;
}

HeadKinematics::HeadKinematics(HeadGeometry geometry, Eigen::Isometry3d world_from_base)
    : geometry_(std::move(geometry)), world_from_base_(world_from_base) {
  THROW_CHECK_MSG(geometry_.Check(),
                  "invalid head geometry (baseline > 0, finite offsets, camera rotations up to 30 deg, "
                  "min <= max joint limits within +-180 deg)");
}

Eigen::Isometry3d HeadKinematics::WorldFromTilt(const JointState& q) const {
  Eigen::Isometry3d base_from_tilt = Eigen::Isometry3d::Identity();
  base_from_tilt.linear() = RotY(q.pan_rad) * RotX(q.tilt_rad);
  base_from_tilt.translation() =
      RotY(q.pan_rad) * Eigen::Vector3d(0, geometry_.tilt_above_pan_m, 0);
  return world_from_base_ * base_from_tilt;
}

Eigen::Isometry3d HeadKinematics::WorldFromVergence(const JointState& q, Eye eye) const {
  const double side = eye == Eye::kLeft ? 0.5 : -0.5;  // x points left
  Eigen::Isometry3d tilt_from_vergence = Eigen::Isometry3d::Identity();
  tilt_from_vergence.translation() =
      Eigen::Vector3d(side * geometry_.baseline_m, 0.0, geometry_.vergence_forward_m);
  tilt_from_vergence.linear() = RotY(q.Vergence(eye));
  return WorldFromTilt(q) * tilt_from_vergence;
}

Eigen::Isometry3d HeadKinematics::WorldFromCamera(const JointState& q, Eye eye) const {
  return WorldFromVergence(q, eye) * geometry_.VergenceFromCamera(eye);
}

Eigen::Vector3d HeadKinematics::CameraCentre(const JointState& q, Eye eye) const {
  return WorldFromCamera(q, eye).translation();
}

Eigen::Vector3d HeadKinematics::OpticalAxis(const JointState& q, Eye eye) const {
  return WorldFromCamera(q, eye).linear().col(2);
}

std::optional<Fixation> HeadKinematics::FixationPoint(const JointState& q) const {
  const Eigen::Vector3d c1 = CameraCentre(q, Eye::kLeft), d1 = OpticalAxis(q, Eye::kLeft);
  const Eigen::Vector3d c2 = CameraCentre(q, Eye::kRight), d2 = OpticalAxis(q, Eye::kRight);
  // Minimise |c1 + s d1 - (c2 + t d2)|^2 over s, t (unit directions).
  const Eigen::Vector3d w = c1 - c2;
  const double b = d1.dot(d2), d = d1.dot(w), e = d2.dot(w);
  const double denom = 1.0 - b * b;
  if (denom < 1e-12) return std::nullopt;  // parallel axes: fixation at infinity
  const double s = (b * e - d) / denom;
  const double t = (e - b * d) / denom;
  if (s <= 0.0 || t <= 0.0) return std::nullopt;  // the axes diverge
  const Eigen::Vector3d p1 = c1 + s * d1, p2 = c2 + t * d2;
  Fixation f;
  f.point_in_world = 0.5 * (p1 + p2);
  f.gap_m = (p1 - p2).norm();
  f.left_range_m = s;
  f.right_range_m = t;
  return f;
}

bool HeadKinematics::WithinLimits(const JointState& q) const {
  for (int i = 0; i < kNumJoints; ++i) {
    const double v = q[static_cast<Joint>(i)];
    if (!(v >= geometry_.limits[i].min_rad && v <= geometry_.limits[i].max_rad)) return false;
  }
  return true;
}

JointState HeadKinematics::Clamp(const JointState& q) const {
  JointState out = q;
  for (int i = 0; i < kNumJoints; ++i) {
    double& v = out[static_cast<Joint>(i)];
    v = std::clamp(v, geometry_.limits[i].min_rad, geometry_.limits[i].max_rad);
  }
  return out;
}

Eigen::Vector3d SymmetricForwardKinematics(const SymmetricJoints& j, double baseline_m) {
  THROW_CHECK_MSG(j.vergence_rad > 0.0,
                  "eq 2 needs a converging vergence angle > 0, got " << j.vergence_rad);
  const double range = baseline_m / (2.0 * std::tan(j.vergence_rad));
  return {range * std::sin(j.pan_rad) * std::cos(j.tilt_rad), -range * std::sin(j.tilt_rad),
          range * std::cos(j.pan_rad) * std::cos(j.tilt_rad)};
}

std::optional<SymmetricJoints> SymmetricInverseKinematics(const Eigen::Vector3d& p,
                                                          double baseline_m) {
  if (!(p.z() > 0.0) || !p.allFinite()) return std::nullopt;
  SymmetricJoints j;
  j.pan_rad = std::atan(p.x() / p.z());
  j.tilt_rad = -std::atan(p.y() * std::cos(j.pan_rad) / p.z());
  j.vergence_rad =
      std::atan(baseline_m * std::cos(j.pan_rad) * std::cos(j.tilt_rad) / (2.0 * p.z()));
  return j;
}

}  // namespace ag
