// ROS conventions for what ActiveGaze publishes, without any DDS: the frame tree, REP 103 axes,
// stamps and the look-at target's frames. The project's frames (docs/geometry.md: x left, y up,
// z forward) are re-axed to REP 103's (x forward, y left, z up); the cameras' optical frames are
// OpenCV's, which is already REP 103's "_optical" convention (x right, y down, z forward).
//
//   world                              the scene (REP 103 axes)
//   +- activegaze_base                 the head's mount, origin on the pan axis (static)
//      +- activegaze_tilt              after pan and tilt (dynamic)
//         +- activegaze_left_camera_optical_frame    the left camera, after its vergence (dynamic)
//         +- activegaze_right_camera_optical_frame
// Pure functions; thread-safe.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/head_kinematics.h"

namespace ag::ros2 {

inline constexpr const char* kWorldFrame = "world";
inline constexpr const char* kBaseFrame = "activegaze_base";
inline constexpr const char* kTiltFrame = "activegaze_tilt";
inline constexpr const char* kLeftOpticalFrame = "activegaze_left_camera_optical_frame";
inline constexpr const char* kRightOpticalFrame = "activegaze_right_camera_optical_frame";
const char* OpticalFrame(Eye eye);

// p_rep103 = RosFromProjectAxes() * p_project, for a frame's axes (a proper rotation).
const Eigen::Matrix3d& RosFromProjectAxes();
// A point of the project's world in the ROS world frame, and back.
Eigen::Vector3d ToRosWorld(const Eigen::Vector3d& p_in_world);
Eigen::Vector3d FromRosWorld(const Eigen::Vector3d& p_in_ros_world);

struct Stamp {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
};
// builtin_interfaces/Time of a time in seconds (rounded to the nanosecond; a non-finite or
// negative time gives 0, a time beyond int32 seconds the largest stamp).
Stamp ToStamp(double t_s);
double FromStamp(const Stamp& stamp);

struct FrameTransform {
  std::string parent, child;
  Eigen::Isometry3d parent_from_child = Eigen::Isometry3d::Identity();
};
// world -> activegaze_base: the mount (fixed for a run; /tf_static).
FrameTransform StaticTransform(const HeadKinematics& kinematics);
// activegaze_base -> activegaze_tilt -> each optical frame at these joints (/tf).
std::vector<FrameTransform> JointTransforms(const HeadKinematics& kinematics, const JointState& q);

// The project's world point that a look-at target names: `frame_id` world (or empty),
// activegaze_base, activegaze_tilt or a camera's optical frame (those at the joints `q`). nullopt
// with `error` set when the frame is unknown or the point is not finite.
std::optional<Eigen::Vector3d> LookAtPointInWorld(const std::string& frame_id,
                                                  const Eigen::Vector3d& point,
                                                  const HeadKinematics& kinematics,
                                                  const JointState& q, std::string* error);

// The orientation whose x axis (REP 103's forward) points along `direction` (ROS world), with
// the y axis level (in the world's x-y plane) where the direction allows.
Eigen::Quaterniond FacingAlong(const Eigen::Vector3d& direction);

}  // namespace ag::ros2
