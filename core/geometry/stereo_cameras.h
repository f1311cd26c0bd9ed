// The two cameras of one stereo frame as plain poses and intrinsics: what the face tracker needs to
// project model points and triangulate matches, whether the poses come from the head's kinematics
// at the frame's joint state or from a fixed stereo calibration. Values only; thread-safe.
#pragma once

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/camera_model.h"
#include "core/geometry/head_kinematics.h"
#include "core/geometry/triangulation.h"

namespace ag {

struct StereoCameras {
  CameraIntrinsics left, right;
  Eigen::Isometry3d world_from_left = Eigen::Isometry3d::Identity();  // OpenCV camera frames
  Eigen::Isometry3d world_from_right = Eigen::Isometry3d::Identity();

  static StereoCameras FromHead(const HeadKinematics& kinematics, const JointState& q,
                                const CameraIntrinsics& left, const CameraIntrinsics& right);

  const CameraIntrinsics& Intrinsics(Eye eye) const { return eye == Eye::kLeft ? left : right; }
  const Eigen::Isometry3d& WorldFromCamera(Eye eye) const {
    return eye == Eye::kLeft ? world_from_left : world_from_right;
  }
  // Midway between the two optical centres (where a person looking "at the head" looks).
  Eigen::Vector3d Midpoint() const {
    return 0.5 * (world_from_left.translation() + world_from_right.translation());
  }
  // Pixel of a world point; nullopt behind the camera.
  std::optional<Eigen::Vector2d> Project(Eye eye, const Eigen::Vector3d& p_in_world) const;
  // d(pixel)/d(world point) at p, by central differences of Project (1e-5 m).
  std::optional<Eigen::Matrix<double, 2, 3>> ProjectionJacobian(
      Eye eye, const Eigen::Vector3d& p_in_world) const;
  // The world ray through a pixel.
  std::optional<Ray> RayThrough(Eye eye, const Eigen::Vector2d& pixel) const;
  // Least-squares intersection of the rays through a left and a right pixel.
  std::optional<TriangulatedPoint> Triangulate(const Eigen::Vector2d& left_px,
                                               const Eigen::Vector2d& right_px) const;
};

}  // namespace ag
