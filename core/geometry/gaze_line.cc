#include "core/geometry/gaze_line.h"

#include <cmath>

#include "core/util/check.h"

namespace ag {

Eigen::Vector3d GazeDirectionFromYawPitch(double yaw_rad, double pitch_rad) {
  return {std::sin(yaw_rad) * std::cos(pitch_rad), std::sin(pitch_rad),
          -std::cos(yaw_rad) * std::cos(pitch_rad)};
}

void YawPitchFromGazeDirection(const Eigen::Vector3d& direction, double* yaw_rad,
                               double* pitch_rad) {
  const Eigen::Vector3d d = direction.normalized();
  *pitch_rad = std::asin(std::clamp(d.y(), -1.0, 1.0));
  *yaw_rad = std::atan2(d.x(), -d.z());
}

GazeLine GazeLine::FromPoints(const Eigen::Vector3d& origin, const Eigen::Vector3d& reference) {
  THROW_CHECK_MSG(origin.allFinite() && reference.allFinite(), "gaze line points must be finite");
  const Eigen::Vector3d g = reference - origin;
  THROW_CHECK_MSG(g.norm() > 1e-12, "gaze line needs two distinct points");
  return {origin, g.normalized()};
}

GazeLine GazeLine::FromYawPitch(const Eigen::Vector3d& origin, double yaw_rad, double pitch_rad) {
  THROW_CHECK_MSG(origin.allFinite() && std::isfinite(yaw_rad) && std::isfinite(pitch_rad),
                  "gaze origin and angles must be finite");
  return {origin, GazeDirectionFromYawPitch(yaw_rad, pitch_rad)};
}

double GazeLine::ParameterOfClosestPoint(const Eigen::Vector3d& p) const {
  return (p - origin_in_world).dot(direction_in_world);
}

double GazeLine::DistanceTo(const Eigen::Vector3d& p) const {
  return (p - PointAt(ParameterOfClosestPoint(p))).norm();
}

Eigen::Vector3d PaperEq5Point(const Eigen::Vector3d& h, const Eigen::Vector3d& r, double d_m) {
  const double dx = r.x() - h.x();
  const double ky = (r.y() - h.y()) / dx;  // infinite or NaN when dx == 0: the singularity
  const double kz = (r.z() - h.z()) / dx;
  const double xk = d_m * d_m / (1.0 + ky * ky + kz * kz);
  const double sign = dx >= 0.0 ? 1.0 : -1.0;  // move toward R
  const double s = sign * std::sqrt(xk);
  return {h.x() + s, h.y() + ky * s, h.z() + kz * s};
}

}  // namespace ag
