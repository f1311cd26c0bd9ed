#include "core/geometry/triangulation.h"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/geometry/rotation.h"

namespace ag {

std::optional<TriangulatedPoint> TriangulateRays(const std::vector<Ray>& rays) {
  if (rays.size() < 2) return std::nullopt;
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Ray& ray : rays) {
    if (!ray.origin.allFinite() || !ray.direction.allFinite()) return std::nullopt;
    const double n = ray.direction.norm();
    if (n < 1e-12) return std::nullopt;
    const Eigen::Vector3d d = ray.direction / n;
    const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - d * d.transpose();
    a += proj;
    b += proj * ray.origin;
  }
  // Parallel rays make A singular along their common direction.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(a);
  if (eig.eigenvalues()(0) < 1e-10 * static_cast<double>(rays.size())) return std::nullopt;
  TriangulatedPoint out;
  out.point = a.ldlt().solve(b);
  for (const Ray& ray : rays) {
    const Eigen::Vector3d d = ray.direction.normalized();
    const Eigen::Vector3d v = out.point - ray.origin;
    if (v.dot(d) <= 0.0) return std::nullopt;
    out.max_ray_distance_m = std::max(out.max_ray_distance_m, (v - v.dot(d) * d).norm());
  }
  return out;
}

std::optional<TriangulatedPoint> TriangulateStereo(const HeadKinematics& kin, const JointState& q,
                                                   const CameraIntrinsics& left,
                                                   const CameraIntrinsics& right,
                                                   const Eigen::Vector2d& left_px,
                                                   const Eigen::Vector2d& right_px) {
  const auto dl = left.Unproject(left_px);
  const auto dr = right.Unproject(right_px);
  if (!dl || !dr) return std::nullopt;
  const Eigen::Isometry3d wl = kin.WorldFromCamera(q, Eye::kLeft);
  const Eigen::Isometry3d wr = kin.WorldFromCamera(q, Eye::kRight);
  return TriangulateRays(
      {{wl.translation(), wl.linear() * *dl}, {wr.translation(), wr.linear() * *dr}});
}

std::optional<Eigen::Vector3d> PaperEq12Triangulate(const Eigen::Vector2d& left_px,
                                                    const Eigen::Vector2d& right_px,
                                                    double left_vergence_rad,
                                                    double right_vergence_rad, double b, double fx,
                                                    double fy, int width, int height) {
  // Angles of the image rays, positive for a pixel right of centre.
  const double gamma_r = std::atan((right_px.x() - width / 2.0) / fx);
  const double gamma_l = std::atan((left_px.x() - width / 2.0) / fx);
  // Interior angle at the right camera between the baseline (toward the left camera, +x) and the
  // ray; exterior angle at the left camera measured from +x. The paper's theta_l is the magnitude
  // of the left camera's inward rotation, -left_vergence_rad in JointState's signs.
  const double alpha = kPi / 2.0 - right_vergence_rad + gamma_r;
  const double beta = kPi / 2.0 - left_vergence_rad + gamma_l;
  const double apex = beta - alpha;  // angle at the object
  if (!(apex > 1e-12) || !(alpha > 0.0) || !(beta < kPi)) return std::nullopt;
  const double a = b * std::sin(kPi - beta) / std::sin(apex);  // right camera to object
  const double theta = std::atan((right_px.y() + left_px.y() - height) / (2.0 * fy));
  Eigen::Vector3d p;
  p.x() = -b / 2.0 + a * std::cos(alpha);
  p.z() = a * std::sin(alpha);
  p.y() = -p.z() * std::tan(theta);
  return p;
}

}  // namespace ag
