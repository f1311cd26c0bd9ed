// What the bridge writes, message by message: the ROS 2 messages filled from the engine's joint
// readings and snapshots (bridge/ros2_bridge.h lists the topics). Each Publish* returns false
// when the sample could not be queued at once (it is dropped, never waited for).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include <dds/dds.h>

#include "bridge/ros2_frames.h"
#include "bridge/ros2_options.h"
#include "core/control/motor_driver.h"
#include "core/geometry/stereo_zoom_camera.h"
#include "core/pipeline/snapshot.h"

namespace ag {
class Engine;
}

namespace ag::ros2 {

struct Writers {
  dds_entity_t joint_states = 0, tf = 0, tf_static = 0, clock = 0;
  dds_entity_t image[2] = {0, 0}, camera_info[2] = {0, 0};
  dds_entity_t person = 0, head_pose = 0, gaze_pose = 0, markers = 0, state = 0, events = 0;
};

bool PublishStatic(const Writers& w, const HeadKinematics& kinematics, const Stamp& stamp);
bool PublishJointState(const Writers& w, const Stamp& stamp, const EncoderReading& reading);
bool PublishTf(const Writers& w, const Stamp& stamp, const HeadKinematics& kinematics,
               const JointState& q);
bool PublishClock(const Writers& w, const Stamp& stamp);

// What the vision thread has already published (the image rate, the state, the events).
struct SnapshotPublisherState {
  double last_image_s = -std::numeric_limits<double>::infinity();
  double last_info_s = -std::numeric_limits<double>::infinity();
  std::string state;
  bool manual = false;
  std::size_t events_seen = 0;
};
struct SnapshotCounts {
  std::uint64_t images = 0, markers = 0, events = 0, dropped = 0;
};

// A frame's images and camera_info (at the image rate), the person, the two poses, the markers,
// the state when it changed and the events since the last frame.
void PublishSnapshot(const Writers& w, const Ros2Options& options, const Stamp& stamp,
                     const Snapshot& s, const HeadKinematics& kinematics,
                     const StereoZoomCamera& cameras, const Engine* engine,
                     SnapshotPublisherState* shown, SnapshotCounts* counts);

// The JSON of std_msgs/String on the state and events topics.
std::string StateJson(const std::string& state, bool manual, double t_s);
std::string EventJson(double t_s, const std::string& name, const std::string& detail);

}  // namespace ag::ros2
