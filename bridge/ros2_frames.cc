#include "bridge/ros2_frames.h"

#include <cmath>
#include <limits>

#include "core/util/strict_number.h"

namespace ag::ros2 {

const char* OpticalFrame(Eye eye) {
  return eye == Eye::kLeft ? kLeftOpticalFrame : kRightOpticalFrame;
}

const Eigen::Matrix3d& RosFromProjectAxes() {
  // ROS x (forward) = project z, ROS y (left) = project x, ROS z (up) = project y.
  static const Eigen::Matrix3d r = (Eigen::Matrix3d() << 0, 0, 1, 1, 0, 0, 0, 1, 0).finished();
  return r;
}

Eigen::Vector3d ToRosWorld(const Eigen::Vector3d& p) { return RosFromProjectAxes() * p; }
Eigen::Vector3d FromRosWorld(const Eigen::Vector3d& p) {
  return RosFromProjectAxes().transpose() * p;
}

Stamp ToStamp(double t_s) {
  Stamp s;
  if (!std::isfinite(t_s) || t_s <= 0.0) return s;
  const double max_s = static_cast<double>(std::numeric_limits<std::int32_t>::max());
  if (t_s >= max_s) {
    s.sec = std::numeric_limits<std::int32_t>::max();
    s.nanosec = 999999999u;
    return s;
  }
  double whole = std::floor(t_s);
  long long ns = std::llround((t_s - whole) * 1e9);
  if (ns >= 1000000000LL) {
    whole += 1.0;
    ns -= 1000000000LL;
  }
  s.sec = static_cast<std::int32_t>(whole);
  s.nanosec = static_cast<std::uint32_t>(ns);
  return s;
}

double FromStamp(const Stamp& stamp) { return stamp.sec + stamp.nanosec * 1e-9; }

namespace {

// A project frame (world_from_frame, project axes on both sides) seen from the ROS world with
// REP 103 axes on the frame too.
Eigen::Isometry3d RosBody(const Eigen::Isometry3d& world_from_frame) {
  const Eigen::Matrix3d& r = RosFromProjectAxes();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = r * world_from_frame.linear() * r.transpose();
  out.translation() = r * world_from_frame.translation();
  return out;
}

// An optical frame (already the ROS optical convention) seen from the ROS world.
Eigen::Isometry3d RosOptical(const Eigen::Isometry3d& world_from_camera) {
  const Eigen::Matrix3d& r = RosFromProjectAxes();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = r * world_from_camera.linear();
  out.translation() = r * world_from_camera.translation();
  return out;
}

}  // namespace

FrameTransform StaticTransform(const HeadKinematics& kinematics) {
  return {kWorldFrame, kBaseFrame, RosBody(kinematics.WorldFromBase())};
}

std::vector<FrameTransform> JointTransforms(const HeadKinematics& kinematics, const JointState& q) {
  const Eigen::Isometry3d world_base = RosBody(kinematics.WorldFromBase());
  const Eigen::Isometry3d world_tilt = RosBody(kinematics.WorldFromTilt(q));
  std::vector<FrameTransform> out;
  out.push_back({kBaseFrame, kTiltFrame, world_base.inverse() * world_tilt});
  for (Eye eye : {Eye::kLeft, Eye::kRight})
    out.push_back({kTiltFrame, OpticalFrame(eye),
                   world_tilt.inverse() * RosOptical(kinematics.WorldFromCamera(q, eye))});
  return out;
}

std::optional<Eigen::Vector3d> LookAtPointInWorld(const std::string& frame_id,
                                                  const Eigen::Vector3d& point,
                                                  const HeadKinematics& kinematics,
                                                  const JointState& q, std::string* error) {
  if (!point.allFinite()) {
    *error = "the point is not finite";
    return std::nullopt;
  }
  // tf2 accepts frame ids with a leading slash from ROS 1 habits; so does this.
  const std::string frame = !frame_id.empty() && frame_id[0] == '/' ? frame_id.substr(1) : frame_id;
  const Eigen::Matrix3d& r = RosFromProjectAxes();
  if (frame.empty() || frame == kWorldFrame) return FromRosWorld(point);
  if (frame == kBaseFrame) return kinematics.WorldFromBase() * (r.transpose() * point);
  if (frame == kTiltFrame) return kinematics.WorldFromTilt(q) * (r.transpose() * point);
  for (Eye eye : {Eye::kLeft, Eye::kRight})
    if (frame == OpticalFrame(eye)) return kinematics.WorldFromCamera(q, eye) * point;
  *error = "unknown frame_id '" + QuoteForError(frame_id, 64) + "' (world, " + kBaseFrame + ", " +
           kTiltFrame + ", " + kLeftOpticalFrame + " or " + kRightOpticalFrame + ")";
  return std::nullopt;
}

Eigen::Quaterniond FacingAlong(const Eigen::Vector3d& direction) {
  if (!direction.allFinite() || direction.norm() < 1e-12) return Eigen::Quaterniond::Identity();
  const Eigen::Vector3d x = direction.normalized();
  Eigen::Vector3d y = Eigen::Vector3d::UnitZ().cross(x);
  if (y.norm() < 1e-9) y = Eigen::Vector3d::UnitY();  // straight up or down: any level y
  y.normalize();
  const Eigen::Vector3d z = x.cross(y);
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = y;
  m.col(2) = z;
  return Eigen::Quaterniond(m).normalized();
}

}  // namespace ag::ros2
