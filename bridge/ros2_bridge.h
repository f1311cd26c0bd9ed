// The ROS 2 bridge: ActiveGaze's run on ROS 2 topics, over Cyclone DDS directly (no rclcpp): the
// ROS 2 type names (sensor_msgs::msg::dds_::JointState_, ...), the rt/ topic prefix and ROS 2's
// default QoS, so a ROS 2 installation elsewhere lists and echoes the topics. docs/ros2.md has
// the topic table and the frame tree (bridge/ros2_frames.h).
//
// Publishes, under the namespace (default /activegaze):
//   joint_states (sensor_msgs/JointState) and /tf (tf2_msgs/TFMessage) every control tick,
//   /tf_static once (transient local), /clock every tick of a stepped run (its time is the
//   simulator's: use_sim_time), left|right/image_raw (sensor_msgs/Image, optional, rate-limited)
//   and left|right/camera_info, person and face_pose (geometry_msgs/PoseStamped), markers
//   (visualization_msgs/MarkerArray: the gaze line, the search line, the fixation, the found
//   objects, the person), state (std_msgs/String, JSON, transient local) and events
//   (std_msgs/String, JSON, one per event);
// subscribes to look_at (geometry_msgs/PointStamped), stop and resume (std_msgs/Empty): each goes
// through the engine's manual mode and safety layer, as the GUI's commands do, on the control
// thread at the next tick, and is logged as an event (ros2_look_at, ros2_stop, ros2_resume,
// ros2_rejected with the reason). A stop latches until a resume; a hold the operator made is
// never taken or released from ROS.
// No write ever blocks an engine thread: a sample that cannot be sent at once is dropped and
// counted.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "bridge/ros2_options.h"

namespace ag {
class Session;
}

namespace ag::ros2 {

struct BridgeCounters {
  std::uint64_t joint_states = 0, images = 0, markers = 0, events = 0;
  std::uint64_t commands_applied = 0, commands_rejected = 0, dropped = 0;
};

class Ros2Bridge {
 public:
  // Starts DDS (the domain, a participant, the topics) and attaches to the session's engine: call
  // before the run starts. Throws std::runtime_error naming the domain and Cyclone's reason when
  // DDS cannot start (an invalid CYCLONEDDS_URI, no usable interface). Destroying the bridge
  // closes DDS and ends its observers, even while the engine runs on.
  Ros2Bridge(const Ros2Options& options, Session* session);
  ~Ros2Bridge();
  Ros2Bridge(const Ros2Bridge&) = delete;
  Ros2Bridge& operator=(const Ros2Bridge&) = delete;

  BridgeCounters Counters() const;
  // "ROS 2 domain 0 (loopback only), topics under /activegaze".
  std::string Describe() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace ag::ros2
