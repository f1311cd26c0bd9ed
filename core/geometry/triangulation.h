// Triangulation: least-squares intersection of rays (any number, any head geometry) and the paper's
// eq 12 for the symmetric-vergence head.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/camera_model.h"
#include "core/geometry/head_kinematics.h"

namespace ag {

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // unit
};

struct TriangulatedPoint {
  Eigen::Vector3d point;
  double max_ray_distance_m = 0.0;  // largest perpendicular distance from the point to a ray
};

// Point minimising the sum of squared perpendicular distances to the rays. nullopt for fewer than
// two rays, (near-)parallel rays, non-finite input, or a point behind any ray's origin.
std::optional<TriangulatedPoint> TriangulateRays(const std::vector<Ray>& rays);

// A stereo correspondence (distorted pixels) at joint state q, triangulated in the world frame.
std::optional<TriangulatedPoint> TriangulateStereo(
    const HeadKinematics& kinematics, const JointState& q, const CameraIntrinsics& left,
    const CameraIntrinsics& right, const Eigen::Vector2d& left_px, const Eigen::Vector2d& right_px);

// The paper's eq 12, for the ideal symmetric head with distortion-free cameras: the object's
// position in the tilt frame O_t (x left, y up, z forward; origin midway between the optical
// centres) from its centroids in both images, the vergence joints q (theta_r = right_vergence_rad,
// theta_l = left_vergence_rad, signs as in JointState), the baseline and the pinhole parameters. Eq
// 12 as printed (x_o = -c sin(gamma) with gamma = arccos(...)) covers one of four cases, an object
// right of centre in both images, and its y assumes an image y axis pointing up; this implements
// the same triangle for all cases: x_o = -b/2 + a cos(alpha), z_o = a sin(alpha), y_o = -z_o
// tan(theta). y uses the paper's mean-row approximation. nullopt when the rays do not meet in
// front.
std::optional<Eigen::Vector3d> PaperEq12Triangulate(const Eigen::Vector2d& left_px,
                                                    const Eigen::Vector2d& right_px,
                                                    double left_vergence_rad,
                                                    double right_vergence_rad, double baseline_m,
                                                    double fx, double fy, int width, int height);

}  // namespace ag
