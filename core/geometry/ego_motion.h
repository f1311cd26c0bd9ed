// The head's own motion in the images: camera angular velocity from joint velocities (the paper's
// eq 8) and the rotational image-motion field it induces (used to remove ego-motion from optical
// flow, section 3.1.1). The translational part of the field is neglected, as in the paper: it is
// small when the scene is far compared with the offsets of the optical centres from the axes.
#pragma once

#include <Eigen/Core>

#include "core/geometry/camera_model.h"
#include "core/geometry/head_kinematics.h"

namespace ag {

// Angular velocity of a camera (rad/s) expressed in its OpenCV optical frame (x right, y down,
// z forward). Independent of the head's offsets: only the joint axes matter.
Eigen::Vector3d CameraAngularVelocity(const JointState& q, const JointRates& rates, Eye eye);

// Eq 8 as printed: the angular velocity in the camera's joint frame (x left, y up, z forward) of
// the left camera; for the right camera theta_l is replaced by theta_r.
Eigen::Vector3d PaperEq8AngularVelocity(const JointState& q, const JointRates& rates, Eye eye);

// Image velocity (px/s) at a (distorted) pixel of a static scene point seen by a camera rotating
// with omega_camera (rad/s, optical frame). Returns NaN if the pixel cannot be undistorted.
Eigen::Vector2d RotationalImageFlow(const CameraIntrinsics& intrinsics,
                                    const Eigen::Vector2d& pixel,
                                    const Eigen::Vector3d& omega_camera);

}  // namespace ag
