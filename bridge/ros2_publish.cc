#include "bridge/ros2_publish.h"

#include <cstring>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/pipeline/engine.h"

extern "C" {
#include "geometry_msgs.h"
#include "sensor_msgs.h"
#include "std_msgs.h"
#include "tf2_msgs.h"
#include "visualization_msgs.h"
}

namespace ag::ros2 {

namespace {

// The generated C structs take char* and non-const buffers; dds_write only reads them.
char* Str(const std::string& s) { return const_cast<char*>(s.c_str()); }
char* Str(const char* s) { return const_cast<char*>(s); }

std_msgs_msg_dds__Header_ Header(const Stamp& stamp, const char* frame_id) {
  std_msgs_msg_dds__Header_ h;
  h.stamp.sec = stamp.sec;
  h.stamp.nanosec = stamp.nanosec;
  h.frame_id = Str(frame_id);
  return h;
}

bool Write(dds_entity_t writer, const void* sample) {
  return writer > 0 && dds_write(writer, sample) == DDS_RETCODE_OK;
}

geometry_msgs_msg_dds__Point_ Point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
geometry_msgs_msg_dds__Quaternion_ Quat(const Eigen::Quaterniond& q) {
  return {q.x(), q.y(), q.z(), q.w()};
}

// The transforms' storage while one TFMessage is written.
struct TfBatch {
  std::vector<std::string> names;  // parent, child per transform
  std::vector<geometry_msgs_msg_dds__TransformStamped_> items;
  explicit TfBatch(const std::vector<FrameTransform>& transforms, const Stamp& stamp) {
    names.reserve(2 * transforms.size());
    for (const FrameTransform& t : transforms) {
      names.push_back(t.parent);
      names.push_back(t.child);
    }
    for (std::size_t i = 0; i < transforms.size(); ++i) {
      geometry_msgs_msg_dds__TransformStamped_ m;
      m.header = Header(stamp, names[2 * i].c_str());
      m.child_frame_id = Str(names[2 * i + 1]);
      const Eigen::Vector3d p = transforms[i].parent_from_child.translation();
      m.transform.translation = {p.x(), p.y(), p.z()};
      m.transform.rotation = Quat(Eigen::Quaterniond(transforms[i].parent_from_child.rotation()));
      items.push_back(m);
    }
  }
  bool WriteTo(dds_entity_t writer) {
    tf2_msgs_msg_dds__TFMessage_ msg;
    msg.transforms._maximum = msg.transforms._length = static_cast<uint32_t>(items.size());
    msg.transforms._buffer = items.data();
    msg.transforms._release = false;
    return Write(writer, &msg);
  }
};

}  // namespace

std::string StateJson(const std::string& state, bool manual, double t_s) {
  return nlohmann::json{{"state", state}, {"manual", manual}, {"t_s", t_s}}.dump();
}

std::string EventJson(double t_s, const std::string& name, const std::string& detail) {
  // Invalid UTF-8 in a detail (a device's message) is replaced, never thrown on.
  return nlohmann::json{{"t_s", t_s}, {"name", name}, {"detail", detail}}.dump(
      -1, ' ', false, nlohmann::json::error_handler_t::replace);
}

bool PublishStatic(const Writers& w, const HeadKinematics& kinematics, const Stamp& stamp) {
  TfBatch batch({StaticTransform(kinematics)}, stamp);
  return batch.WriteTo(w.tf_static);
}

bool PublishTf(const Writers& w, const Stamp& stamp, const HeadKinematics& kinematics,
               const JointState& q) {
  if (!q.AllFinite()) return false;
  TfBatch batch(JointTransforms(kinematics, q), stamp);
  return batch.WriteTo(w.tf);
}

bool PublishJointState(const Writers& w, const Stamp& stamp, const EncoderReading& reading) {
  // Prefixed, as joint names must be unique in a ROS graph that has other robots in it.
  static const char* names[kNumJoints] = {"activegaze_pan", "activegaze_tilt",
                                          "activegaze_left_vergence", "activegaze_right_vergence"};
  const Eigen::Vector4d q = reading.position.AsVector();
  double position[kNumJoints], velocity[kNumJoints];
  const double rates[kNumJoints] = {reading.velocity.pan_rad_s, reading.velocity.tilt_rad_s,
                                    reading.velocity.left_vergence_rad_s,
                                    reading.velocity.right_vergence_rad_s};
  for (int i = 0; i < kNumJoints; ++i) {
    position[i] = q(i);
    velocity[i] = rates[i];
  }
  sensor_msgs_msg_dds__JointState_ m;
  m.header = Header(stamp, "");
  m.name = {kNumJoints, kNumJoints, const_cast<char**>(names), false};
  m.position = {kNumJoints, kNumJoints, position, false};
  m.velocity = {kNumJoints, kNumJoints, velocity, false};
  m.effort = {0, 0, nullptr, false};
  return Write(w.joint_states, &m);
}

bool PublishClock(const Writers& w, const Stamp& stamp) {
  rosgraph_msgs_msg_dds__Clock_ m;
  m.clock.sec = stamp.sec;
  m.clock.nanosec = stamp.nanosec;
  return Write(w.clock, &m);
}

namespace {

bool PublishImage(dds_entity_t writer, const Stamp& stamp, const char* frame, const cv::Mat& img) {
  if (img.empty() || img.depth() != CV_8U || (img.channels() != 3 && img.channels() != 1))
    return false;
  const cv::Mat data = img.isContinuous() ? img : img.clone();
  sensor_msgs_msg_dds__Image_ m;
  m.header = Header(stamp, frame);
  m.height = static_cast<uint32_t>(data.rows);
  m.width = static_cast<uint32_t>(data.cols);
  m.encoding = Str(data.channels() == 3 ? "bgr8" : "mono8");  // OpenCV's channel order
  m.is_bigendian = 0;
  m.step = static_cast<uint32_t>(data.cols * data.channels());
  const uint32_t bytes = m.step * m.height;
  m.data = {bytes, bytes, const_cast<uint8_t*>(data.ptr<uint8_t>()), false};
  return Write(writer, &m);
}

// The camera's pinhole model at the frame's zoom; "plumb_bob" with k1 alone. The cameras verge,
// so the images are not rectified: R is the identity and P is K with a zero fourth column.
bool PublishCameraInfo(dds_entity_t writer, const Stamp& stamp, const char* frame,
                       const CameraIntrinsics& c) {
  double d[5] = {c.k1, 0.0, 0.0, 0.0, 0.0};
  sensor_msgs_msg_dds__CameraInfo_ m;
  std::memset(&m, 0, sizeof m);
  m.header = Header(stamp, frame);
  m.height = static_cast<uint32_t>(c.height);
  m.width = static_cast<uint32_t>(c.width);
  m.distortion_model = Str("plumb_bob");
  m.d = {5, 5, d, false};
  const double k[9] = {c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1};
  for (int i = 0; i < 9; ++i) m.k[i] = k[i];
  for (int i = 0; i < 9; ++i) m.r[i] = (i % 4 == 0) ? 1.0 : 0.0;
  const double p[12] = {c.fx, 0, c.cx, 0, 0, c.fy, c.cy, 0, 0, 0, 1, 0};
  for (int i = 0; i < 12; ++i) m.p[i] = p[i];
  m.binning_x = m.binning_y = 0;
  m.roi.do_rectify = false;
  return Write(writer, &m);
}

bool PublishPose(dds_entity_t writer, const Stamp& stamp, const Eigen::Vector3d& p_ros,
                 const Eigen::Quaterniond& q) {
  if (!p_ros.allFinite() || !q.coeffs().allFinite()) return false;
  geometry_msgs_msg_dds__PoseStamped_ m;
  m.header = Header(stamp, kWorldFrame);
  m.pose.position = Point(p_ros);
  m.pose.orientation = Quat(q);
  return Write(writer, &m);
}

bool PublishString(dds_entity_t writer, const std::string& text) {
  std_msgs_msg_dds__String_ m;
  m.data = Str(text);
  return Write(writer, &m);
}

// visualization_msgs/Marker types and actions.
constexpr int32_t kArrow = 0, kSphere = 2, kLineStrip = 4, kText = 9;
constexpr int32_t kAdd = 0, kDeleteAll = 3;

struct MarkerBatch {
  std::string stamp_frame = kWorldFrame;
  std::vector<std::string> texts;  // stable storage: reserved before use
  std::vector<std::vector<geometry_msgs_msg_dds__Point_>> points;
  std::vector<visualization_msgs_msg_dds__Marker_> items;
  Stamp stamp;
  MarkerBatch(const Stamp& s, std::size_t capacity) : stamp(s) {
    texts.reserve(capacity);
    points.reserve(capacity);
  }
  visualization_msgs_msg_dds__Marker_& Add(const char* ns, int32_t id, int32_t type,
                                           int32_t action) {
    visualization_msgs_msg_dds__Marker_ m;
    std::memset(&m, 0, sizeof m);
    m.header = Header(stamp, stamp_frame.c_str());
    m.ns = Str(ns);
    m.id = id;
    m.type = type;
    m.action = action;
    m.pose.orientation.w = 1.0;
    m.scale = {1.0, 1.0, 1.0};
    m.color = {1.0f, 1.0f, 1.0f, 1.0f};
    m.texture_resource = m.text = m.mesh_resource = Str("");
    m.texture.header = Header(stamp, "");
    m.texture.format = Str("");
    m.mesh_file.filename = Str("");
    items.push_back(m);
    return items.back();
  }
  void Sphere(const char* ns, int32_t id, const Eigen::Vector3d& p_ros, double diameter_m,
              std_msgs_msg_dds__ColorRGBA_ color) {
    auto& m = Add(ns, id, kSphere, kAdd);
    m.pose.position = Point(p_ros);
    m.scale = {diameter_m, diameter_m, diameter_m};
    m.color = color;
  }
  void Line(const char* ns, int32_t id, int32_t type, const Eigen::Vector3d& a,
            const Eigen::Vector3d& b, geometry_msgs_msg_dds__Vector3_ scale,
            std_msgs_msg_dds__ColorRGBA_ color) {
    points.push_back({Point(a), Point(b)});
    auto& m = Add(ns, id, type, kAdd);
    m.points = {2, 2, points.back().data(), false};
    m.scale = scale;
    m.color = color;
  }
  void Text(const char* ns, int32_t id, const Eigen::Vector3d& p_ros, const std::string& text) {
    texts.push_back(text);
    auto& m = Add(ns, id, kText, kAdd);
    m.pose.position = Point(p_ros);
    m.scale.z = 0.04;  // the text's height, m
    m.text = Str(texts.back());
  }
  bool WriteTo(dds_entity_t writer) {
    visualization_msgs_msg_dds__MarkerArray_ msg;
    msg.markers = {static_cast<uint32_t>(items.size()), static_cast<uint32_t>(items.size()),
                   items.data(), false};
    return Write(writer, &msg);
  }
};

void BuildMarkers(const Snapshot& s, MarkerBatch* b) {
  b->Add("", 0, kArrow, kDeleteAll);  // what the last frame drew and this one does not, goes
  if (s.gaze && s.gaze->origin_m.allFinite() && s.gaze->direction.allFinite()) {
    const Eigen::Vector3d a = ToRosWorld(s.gaze->origin_m);
    const Eigen::Vector3d e = ToRosWorld(s.gaze->origin_m + 1.5 * s.gaze->direction);
    b->Line("gaze", 0, kArrow, a, e, {0.008, 0.02, 0.04}, {1.0f, 0.85f, 0.1f, 1.0f});
  }
  const std::optional<GazeLine>& line = s.search_line ? s.search_line : s.last_line;
  if (line && line->origin_in_world.allFinite() && line->direction_in_world.allFinite())
    b->Line("search_line", 0, kLineStrip, ToRosWorld(line->PointAt(0.0)),
            ToRosWorld(line->PointAt(1.5)), {0.004, 0.0, 0.0},
            s.search_line ? std_msgs_msg_dds__ColorRGBA_{0.1f, 0.9f, 0.9f, 1.0f}
                          : std_msgs_msg_dds__ColorRGBA_{0.1f, 0.9f, 0.9f, 0.4f});
  if (s.fixation_target_m && s.fixation_target_m->allFinite())
    b->Sphere("fixation", 0, ToRosWorld(*s.fixation_target_m), 0.03, {1.0f, 0.2f, 1.0f, 1.0f});
  int id = 0;
  for (const Eigen::Vector3d& p : s.found_points_m) {
    if (!p.allFinite()) continue;
    b->Sphere("found_objects", id, ToRosWorld(p), 0.06, {0.2f, 0.9f, 0.2f, 0.9f});
    b->Text("found_labels", id, ToRosWorld(p) + Eigen::Vector3d(0, 0, 0.06),
            "object " + std::to_string(id + 1));
    ++id;
  }
  if (s.person && s.person->filtered_m && s.person->filtered_m->allFinite())
    b->Sphere("person", 0, ToRosWorld(*s.person->filtered_m), 0.2, {1.0f, 0.5f, 0.1f, 0.5f});
}

}  // namespace

void PublishSnapshot(const Writers& w, const Ros2Options& options, const Stamp& stamp,
                     const Snapshot& s, const HeadKinematics& kinematics,
                     const StereoZoomCamera& cameras, const Engine* engine,
                     SnapshotPublisherState* shown, SnapshotCounts* counts) {
  auto count = [&](bool ok) {
    if (!ok) ++counts->dropped;
  };
  // Images at their rate; camera_info with each image, or at 1 Hz without images.
  const bool image_due = options.image_rate_hz > 0 &&
                         s.t_s - shown->last_image_s >= 1.0 / options.image_rate_hz - 1e-9;
  const bool info_due =
      image_due || (options.image_rate_hz <= 0 && s.t_s - shown->last_info_s >= 1.0 - 1e-9);
  for (Eye eye : {Eye::kLeft, Eye::kRight}) {
    const int i = static_cast<int>(eye);
    if (image_due) {
      const bool ok = PublishImage(w.image[i], stamp, OpticalFrame(eye), i == 0 ? s.left : s.right);
      count(ok);
      if (ok) ++counts->images;
    }
    if (info_due)
      count(PublishCameraInfo(w.camera_info[i], stamp, OpticalFrame(eye),
                              cameras.AtZoom(eye, s.zoom)));
  }
  if (image_due) shown->last_image_s = s.t_s;
  if (info_due) shown->last_info_s = s.t_s;

  if (s.person && s.person->filtered_m)
    count(PublishPose(w.person, stamp, ToRosWorld(*s.person->filtered_m),
                      Eigen::Quaterniond::Identity()));
  if (s.joints.AllFinite()) {
    const Eigen::Isometry3d world_tilt = kinematics.WorldFromTilt(s.joints);
    const Eigen::Matrix3d& r = RosFromProjectAxes();
    count(PublishPose(w.head_pose, stamp, r * world_tilt.translation(),
                      Eigen::Quaterniond(r * world_tilt.linear() * r.transpose())));
  }
  if (s.gaze)
    count(PublishPose(w.gaze_pose, stamp, ToRosWorld(s.gaze->origin_m),
                      FacingAlong(RosFromProjectAxes() * s.gaze->direction)));

  MarkerBatch markers(stamp, 4 + 2 * s.found_points_m.size());
  BuildMarkers(s, &markers);
  const bool markers_ok = markers.WriteTo(w.markers);
  count(markers_ok);
  if (markers_ok) ++counts->markers;

  const std::string state = BehaviourStateName(s.state);
  const bool manual = engine->Manual();
  if (state != shown->state || manual != shown->manual) {
    if (PublishString(w.state, StateJson(state, manual, s.t_s))) {
      shown->state = state;
      shown->manual = manual;
    } else {
      ++counts->dropped;  // tried again next frame
    }
  }
  for (const EngineEvent& e : engine->EventsSince(shown->events_seen)) {
    ++shown->events_seen;
    const bool ok = PublishString(w.events, EventJson(e.t_s, e.name, e.detail));
    count(ok);
    if (ok) ++counts->events;
  }
}

}  // namespace ag::ros2
