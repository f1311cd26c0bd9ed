#include "bridge/ros2_bridge.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <mutex>
#include <shared_mutex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bridge/dds_util.h"
#include "bridge/ros2_frames.h"
#include "bridge/ros2_publish.h"
#include "core/geometry/head_ik.h"
#include "core/pipeline/engine.h"
#include "core/pipeline/session.h"
#include "core/util/strict_number.h"

extern "C" {
#include "geometry_msgs.h"
#include "sensor_msgs.h"
#include "std_msgs.h"
#include "tf2_msgs.h"
#include "visualization_msgs.h"
}

namespace ag::ros2 {

namespace {

struct LookAtCommand {
  std::string frame_id;
  Eigen::Vector3d point;
};

std::string FormatPoint(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

// The domains this process created with the loopback configuration, shared by the bridges in
// it (a front end may start a session's bridge before the last one is gone): the last one out
// deletes it. A domain opened otherwise in this process cannot be given the configuration.
class LoopbackDomains {
 public:
  static LoopbackDomains& Get() {
    static LoopbackDomains d;
    return d;
  }
  void Acquire(int id, const std::string& where) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = domains_.find(id);
    if (it != domains_.end()) {
      ++it->second.users;
      return;
    }
    const dds_entity_t d =
        dds_create_domain(static_cast<dds_domainid_t>(id), LoopbackConfig().c_str());
    if (d == DDS_RETCODE_PRECONDITION_NOT_MET)
      throw std::runtime_error(where +
                               " is already open in this process without the loopback "
                               "configuration (close the other ROS 2 session first)");
    CheckDds(d, where + " (the loopback configuration)");
    domains_[id] = {d, 1};
  }
  void Release(int id) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = domains_.find(id);
    if (it == domains_.end()) return;
    if (--it->second.users == 0) {
      dds_delete(it->second.entity);
      domains_.erase(it);
    }
  }

 private:
  struct Entry {
    dds_entity_t entity = 0;
    int users = 0;
  };
  std::mutex mutex_;
  std::map<int, Entry> domains_;
};

}  // namespace

struct Ros2Bridge::Impl {
  Ros2Options options;
  Engine* engine = nullptr;
  HeadKinematics kinematics;
  StereoZoomCamera cameras;
  bool stepped = true;
  double stamp_offset_s = 0.0;  // stamp = offset + the engine's time (real time: the epoch's)
  bool holds_domain = false;
  dds_entity_t participant = 0;
  Writers w;
  dds_entity_t look_at = 0, stop = 0, resume = 0;
  std::atomic<std::uint64_t> joint_states{0}, images{0}, markers{0}, events{0};
  std::atomic<std::uint64_t> applied{0}, rejected{0}, dropped{0};
  bool static_sent = false;      // control thread
  bool stopped = false;          // control thread: a ROS stop holds until a ROS resume
  // Off once the bridge object is gone: the engine's observers (which keep this alive) then do
  // nothing, and DDS is closed. Shared by the two engine threads, exclusive for closing.
  std::shared_mutex active_mutex;
  bool active = true;
  SnapshotPublisherState shown;  // vision thread

  ~Impl() { Close(); }

  // Deleting the participant deletes its topics, writers and readers.
  void Close() {
    std::unique_lock<std::shared_mutex> lock(active_mutex);
    active = false;
    if (participant > 0) dds_delete(participant);
    participant = 0;
    if (holds_domain) LoopbackDomains::Get().Release(options.domain_id);
    holds_domain = false;
  }

  std::string Topic(const std::string& name) const { return "rt" + options.ns + "/" + name; }

  dds_entity_t Writer(const dds_topic_descriptor_t* desc, const std::string& topic,
                      QosProfile profile = QosProfile::kDefault) {
    const dds_entity_t t =
        CheckDds(dds_create_topic(participant, desc, topic.c_str(), nullptr, nullptr),
                 "ROS 2 topic " + topic);
    dds_qos_t* qos = MakeQos(profile);
    const dds_entity_t wr = dds_create_writer(participant, t, qos, nullptr);
    dds_delete_qos(qos);
    return CheckDds(wr, "ROS 2 publisher on " + topic);
  }
  dds_entity_t Reader(const dds_topic_descriptor_t* desc, const std::string& topic) {
    const dds_entity_t t =
        CheckDds(dds_create_topic(participant, desc, topic.c_str(), nullptr, nullptr),
                 "ROS 2 topic " + topic);
    dds_qos_t* qos = MakeQos(QosProfile::kDefault);
    const dds_entity_t rd = dds_create_reader(participant, t, qos, nullptr);
    dds_delete_qos(qos);
    return CheckDds(rd, "ROS 2 subscription on " + topic);
  }

  void Start() {
    const std::string where = "ROS 2 domain " + std::to_string(options.domain_id);
    if (options.loopback) {
      LoopbackDomains::Get().Acquire(options.domain_id, where);
      holds_domain = true;
    }
    const char* uri = std::getenv("CYCLONEDDS_URI");
    const std::string config = options.loopback ? " (the loopback configuration)"
                               : uri && *uri    ? std::string(" (CYCLONEDDS_URI='") + uri + "')"
                                                : " (Cyclone DDS's defaults)";
    participant = CheckDds(
        dds_create_participant(static_cast<dds_domainid_t>(options.domain_id), nullptr, nullptr),
        where + config + ": cannot start DDS (Cyclone's reason is logged above)");
    w.joint_states = Writer(&sensor_msgs_msg_dds__JointState__desc, Topic("joint_states"));
    w.tf = Writer(&tf2_msgs_msg_dds__TFMessage__desc, "rt/tf");
    w.tf_static =
        Writer(&tf2_msgs_msg_dds__TFMessage__desc, "rt/tf_static", QosProfile::kTransientLast);
    if (stepped) w.clock = Writer(&rosgraph_msgs_msg_dds__Clock__desc, "rt/clock");
    for (int i = 0; i < 2; ++i) {
      const std::string side = i == 0 ? "left" : "right";
      if (options.image_rate_hz > 0)
        w.image[i] = Writer(&sensor_msgs_msg_dds__Image__desc, Topic(side + "/image_raw"));
      w.camera_info[i] =
          Writer(&sensor_msgs_msg_dds__CameraInfo__desc, Topic(side + "/camera_info"));
    }
    w.person = Writer(&geometry_msgs_msg_dds__PoseStamped__desc, Topic("person"));
    w.head_pose = Writer(&geometry_msgs_msg_dds__PoseStamped__desc, Topic("head_pose"));
    w.gaze_pose = Writer(&geometry_msgs_msg_dds__PoseStamped__desc, Topic("gaze_pose"));
    w.markers = Writer(&visualization_msgs_msg_dds__MarkerArray__desc, Topic("markers"));
    w.state = Writer(&std_msgs_msg_dds__String__desc, Topic("state"), QosProfile::kTransientLast);
    w.events = Writer(&std_msgs_msg_dds__String__desc, Topic("events"));
    look_at = Reader(&geometry_msgs_msg_dds__PointStamped__desc, Topic("look_at"));
    stop = Reader(&std_msgs_msg_dds__Empty__desc, Topic("stop"));
    resume = Reader(&std_msgs_msg_dds__Empty__desc, Topic("resume"));
  }

  Stamp StampAt(double t_s) const { return ToStamp(stamp_offset_s + t_s); }

  void Reject(const std::string& why) {
    ++rejected;
    engine->LogEvent("ros2_rejected", why);
  }

  // A frame id as it may go into an event: printable ASCII, at most 64 characters (it came from
  // the network).
  static std::string Quoted(const std::string& frame_id) { return QuoteForError(frame_id, 64); }

  // The head is the operator's (the GUI's manual control or stop, a reconnect): not ROS's to take.
  bool OperatorHolds() const { return engine->Manual() && engine->ManualOwner() != "ros2"; }

  void ApplyLookAt(const LookAtCommand& c, const JointState& q) {
    if (stopped) return Reject("look_at: stopped from ROS; send resume first");
    if (OperatorHolds()) return Reject("look_at: the operator holds the head (manual)");
    std::string error;
    const auto p = LookAtPointInWorld(c.frame_id, c.point, kinematics, q, &error);
    if (!p) return Reject("look_at: " + error);  // the frame id in it is quoted already
    const IkResult ik = SolveFixationIk(kinematics, *p, q);
    if (ik.status == IkStatus::kBehindHead || ik.status == IkStatus::kNotConverged)
      return Reject("look_at " + FormatPoint(c.point) + " in '" + Quoted(c.frame_id) +
                    "': " + ik.message);
    engine->SetManualTarget(ik.joints, "ros2");
    ++applied;
    engine->LogEvent("ros2_look_at",
                     FormatPoint(ToRosWorld(*p)) + " m (world)" +
                         (ik.status == IkStatus::kJointLimit ? "; " + ik.message : ""));
  }

  void ApplyResume() {
    stopped = false;
    if (OperatorHolds()) return Reject("resume: the operator holds the head (manual)");
    ++applied;
    if (!engine->Manual()) {
      engine->LogEvent("ros2_resume", "the behaviour has the head already");
      return;
    }
    engine->SetManualTarget(std::nullopt, "ros2");
    engine->LogEvent("ros2_resume", "the behaviour has the head again");
  }

  // The control thread, every tick: the commands first (a stop acts before anything else), then
  // the joint states and the frame tree at this tick. A stop latches: look_at targets are refused
  // until a resume. A hold the operator made (manual control, their stop) is never released or
  // taken from ROS.
  void OnTick(double t_s, const EncoderReading* reading) {
    std::shared_lock<std::shared_mutex> lock(active_mutex);
    if (!active) return;
    const auto stops = TakeAll<std_msgs_msg_dds__Empty_, int>(
        stop, [](const std_msgs_msg_dds__Empty_&) { return 0; });
    const auto resumes = TakeAll<std_msgs_msg_dds__Empty_, int>(
        resume, [](const std_msgs_msg_dds__Empty_&) { return 0; });
    const auto looks = TakeAll<geometry_msgs_msg_dds__PointStamped_, LookAtCommand>(
        look_at, [](const geometry_msgs_msg_dds__PointStamped_& m) {
          return LookAtCommand{m.header.frame_id ? m.header.frame_id : "",
                               {m.point.x, m.point.y, m.point.z}};
        });
    if (!stops.empty()) {
      engine->EmergencyStop("ros2");
      stopped = true;
      ++applied;
      engine->LogEvent("ros2_stop", "the head holds where it stopped (manual) until a resume");
      // A target or resume that came with it in the same tick does not undo it.
      if (!looks.empty() || !resumes.empty())
        Reject("look_at/resume with a stop in the same tick: the stop wins");
    } else {
      if (!resumes.empty()) ApplyResume();
      // Only the newest target counts; the older ones in this tick were already superseded.
      if (!looks.empty()) {
        if (reading)
          ApplyLookAt(looks.back(), reading->position);
        else
          Reject("look_at: the motors are not OK (" + engine->Safety().StatusMessage() + ")");
      }
    }

    const Stamp stamp = StampAt(t_s);
    if (!static_sent) static_sent = PublishStatic(w, kinematics, stamp);
    if (stepped && !PublishClock(w, stamp)) ++dropped;
    if (!reading) return;  // no joint states from motors that do not answer
    if (!PublishJointState(w, stamp, *reading)) ++dropped;
    ++joint_states;
    if (!PublishTf(w, stamp, kinematics, reading->position)) ++dropped;
  }

  // The vision thread, every frame.
  void OnSnapshot(const Snapshot& s) {
    std::shared_lock<std::shared_mutex> lock(active_mutex);
    if (!active) return;
    SnapshotCounts counts;
    PublishSnapshot(w, options, StampAt(s.t_s), s, kinematics, cameras, engine, &shown, &counts);
    images += counts.images;
    markers += counts.markers;
    events += counts.events;
    dropped += counts.dropped;
  }
};

Ros2Bridge::Ros2Bridge(const Ros2Options& options, Session* session)
    : impl_(std::make_shared<Impl>()) {
  std::string error;
  if (!options.Check(&error)) throw std::invalid_argument("ROS 2 bridge: " + error);
  Impl& b = *impl_;
  b.options = options;
  b.engine = &session->GetEngine();
  b.kinematics = session->Kinematics();
  b.cameras = session->Cameras();
  b.stepped = session->Stepped();
  if (!b.stepped) {
    // Real time: stamps are the wall clock's (ROS time), the engine's time plus its start.
    const double now_epoch_s =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    b.stamp_offset_s = now_epoch_s - session->NowSeconds();
  }
  b.Start();
  std::shared_ptr<Impl> keep = impl_;
  b.engine->AddTickObserver(
      [keep](double t_s, const EncoderReading* reading) { keep->OnTick(t_s, reading); });
  b.engine->AddSnapshotObserver([keep](const Snapshot& s) { keep->OnSnapshot(s); });
}

// The engine may live on (a live head in the GUI): its observers stop here, and DDS closes.
Ros2Bridge::~Ros2Bridge() { impl_->Close(); }

BridgeCounters Ros2Bridge::Counters() const {
  BridgeCounters c;
  c.joint_states = impl_->joint_states.load();
  c.images = impl_->images.load();
  c.markers = impl_->markers.load();
  c.events = impl_->events.load();
  c.commands_applied = impl_->applied.load();
  c.commands_rejected = impl_->rejected.load();
  c.dropped = impl_->dropped.load();
  return c;
}

std::string Ros2Bridge::Describe() const {
  return "ROS 2 domain " + std::to_string(impl_->options.domain_id) +
         (impl_->options.loopback ? " (loopback only)" : "") + ", topics under " +
         impl_->options.ns;
}

}  // namespace ag::ros2
