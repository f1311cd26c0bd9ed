#include "core/geometry/stereo_cameras.h"

namespace ag {

StereoCameras StereoCameras::FromHead(const HeadKinematics& kinematics, const JointState& q,
                                      const CameraIntrinsics& left, const CameraIntrinsics& right) {
  StereoCameras c;
  c.left = left;
  c.right = right;
  c.world_from_left = kinematics.WorldFromCamera(q, Eye::kLeft);
  c.world_from_right = kinematics.WorldFromCamera(q, Eye::kRight);
  return c;
}

std::optional<Eigen::Vector2d> StereoCameras::Project(Eye eye,
                                                      const Eigen::Vector3d& p_in_world) const {
  return Intrinsics(eye).Project(WorldFromCamera(eye).inverse() * p_in_world);
}

std::optional<Eigen::Matrix<double, 2, 3>> StereoCameras::ProjectionJacobian(
    Eye eye, const Eigen::Vector3d& p) const {
  constexpr double h = 1e-5;
  Eigen::Matrix<double, 2, 3> j;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(i);
    const auto a = Project(eye, p + d), b = Project(eye, p - d);
    if (!a || !b) return std::nullopt;
    j.col(i) = (*a - *b) / (2 * h);
  }
  return j;
}

std::optional<Ray> StereoCameras::RayThrough(Eye eye, const Eigen::Vector2d& pixel) const {
  const auto d = Intrinsics(eye).Unproject(pixel);
  if (!d) return std::nullopt;
  const Eigen::Isometry3d& pose = WorldFromCamera(eye);
  return Ray{pose.translation(), (pose.linear() * *d).normalized()};
}

std::optional<TriangulatedPoint> StereoCameras::Triangulate(const Eigen::Vector2d& left_px,
                                                            const Eigen::Vector2d& right_px) const {
  const auto l = RayThrough(Eye::kLeft, left_px), r = RayThrough(Eye::kRight, right_px);
  if (!l || !r) return std::nullopt;
  return TriangulateRays({*l, *r});
}

}  // namespace ag
