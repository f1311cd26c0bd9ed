// The bridge in a stepped simulator run, with a ROS 2 peer in the same process and domain: every
// topic's content against the engine, and the commands (look_at, stop, resume) through the
// engine's manual mode and safety layer. Deterministic: Cyclone delivers to a reader in the same
// process within dds_write, so each step's samples are there when Advance returns.
#include "bridge/ros2_bridge.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bridge/ros2_frames.h"
#include "core/geometry/head_ik.h"
#include "core/pipeline/report.h"
#include "core/pipeline/sim_session.h"
#include "core/sim/scenario.h"
#include "tests/bridge/ros2_peer.h"

namespace ag::ros2 {
namespace {

using test::Peer;

const std::string kFace = std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png";
constexpr int kDomain = 91;  // this test's own, apart from the wire test's

struct Joints {
  double t_s = 0;
  std::vector<std::string> names;
  std::vector<double> position, velocity;
};
Joints CopyJoints(const sensor_msgs_msg_dds__JointState_& m) {
  Joints j;
  j.t_s = m.header.stamp.sec + m.header.stamp.nanosec * 1e-9;
  for (uint32_t i = 0; i < m.name._length; ++i) j.names.push_back(m.name._buffer[i]);
  j.position.assign(m.position._buffer, m.position._buffer + m.position._length);
  j.velocity.assign(m.velocity._buffer, m.velocity._buffer + m.velocity._length);
  return j;
}
std::string CopyString(const std_msgs_msg_dds__String_& m) { return m.data; }

struct Fixture {
  sim::Scenario scenario;
  std::unique_ptr<SimSession> session;
  std::unique_ptr<Ros2Bridge> bridge;
  std::unique_ptr<Peer> peer;
  dds_entity_t joints = 0, events = 0, state = 0, markers = 0, info = 0, image = 0, tf = 0,
               tf_static = 0, clock = 0, person = 0;
  dds_entity_t look_at = 0, stop = 0, resume = 0;

  explicit Fixture(double image_rate_hz = 10.0, const std::string& name = "look_at_cup") {
    scenario = sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/" + name + ".json");
    session = std::make_unique<SimSession>(scenario, kFace, SimRunOptions{});
    Ros2Options o;
    o.enabled = true;
    o.loopback = true;
    o.domain_id = kDomain;
    o.image_rate_hz = image_rate_hz;
    bridge = std::make_unique<Ros2Bridge>(o, session.get());
    peer = std::make_unique<Peer>(kDomain);  // joins the bridge's loopback domain
    joints = peer->Reader(&sensor_msgs_msg_dds__JointState__desc, "rt/activegaze/joint_states",
                          false, 1000);
    events = peer->Reader(&std_msgs_msg_dds__String__desc, "rt/activegaze/events", false, 1000);
    state = peer->Reader(&std_msgs_msg_dds__String__desc, "rt/activegaze/state", false, 100);
    markers = peer->Reader(&visualization_msgs_msg_dds__MarkerArray__desc, "rt/activegaze/markers",
                           false, 1);
    info = peer->Reader(&sensor_msgs_msg_dds__CameraInfo__desc, "rt/activegaze/left/camera_info",
                        false, 1);
    image =
        peer->Reader(&sensor_msgs_msg_dds__Image__desc, "rt/activegaze/left/image_raw", false, 100);
    tf = peer->Reader(&tf2_msgs_msg_dds__TFMessage__desc, "rt/tf", false, 1);
    clock = peer->Reader(&rosgraph_msgs_msg_dds__Clock__desc, "rt/clock", false, 1);
    person = peer->Reader(&geometry_msgs_msg_dds__PoseStamped__desc, "rt/activegaze/person", false,
                          1000);
    look_at = peer->Writer(&geometry_msgs_msg_dds__PointStamped__desc, "rt/activegaze/look_at");
    stop = peer->Writer(&std_msgs_msg_dds__Empty__desc, "rt/activegaze/stop");
    resume = peer->Writer(&std_msgs_msg_dds__Empty__desc, "rt/activegaze/resume");
  }
  ~Fixture() {
    peer.reset();
    bridge.reset();
    session.reset();
  }
  Engine& engine() { return session->GetEngine(); }

  std::vector<Joints> TakeJoints() {
    return Peer::Take<sensor_msgs_msg_dds__JointState_, Joints>(joints, CopyJoints);
  }
  std::vector<std::string> TakeEvents() {
    return Peer::Take<std_msgs_msg_dds__String_, std::string>(events, CopyString);
  }
  void LookAt(const std::string& frame, double x, double y, double z) {
    geometry_msgs_msg_dds__PointStamped_ m{};
    m.header.frame_id = const_cast<char*>(frame.c_str());
    m.point = {x, y, z};
    ASSERT_EQ(dds_write(look_at, &m), DDS_RETCODE_OK);
  }
  void Send(dds_entity_t writer) {
    std_msgs_msg_dds__Empty_ m{};
    ASSERT_EQ(dds_write(writer, &m), DDS_RETCODE_OK);
  }
  bool EngineHasEvent(const std::string& name, const std::string& detail_part = "") {
    for (const EngineEvent& e : engine().Events())
      if (e.name == name && e.detail.find(detail_part) != std::string::npos) return true;
    return false;
  }
};

TEST(Ros2Bridge, PublishesTheRunAsRos2Topics) {
  Fixture f;
  ASSERT_TRUE(f.session->Advance(1.0));
  // The joint states: every control tick (100 Hz) of the second, stamped with the run's time
  // (a stepped run's clock is the simulator's; /clock says so).
  const std::vector<Joints> joints = f.TakeJoints();
  ASSERT_EQ(joints.size(), 100u);
  EXPECT_EQ(joints[0].names,
            (std::vector<std::string>{"activegaze_pan", "activegaze_tilt",
                                      "activegaze_left_vergence", "activegaze_right_vergence"}));
  for (std::size_t i = 0; i < joints.size(); ++i) {
    EXPECT_NEAR(joints[i].t_s, 0.01 * static_cast<double>(i), 1e-6);
    ASSERT_EQ(joints[i].position.size(), 4u);
    ASSERT_EQ(joints[i].velocity.size(), 4u);
  }
  const auto clocks = Peer::Take<rosgraph_msgs_msg_dds__Clock_, double>(
      f.clock,
      [](const rosgraph_msgs_msg_dds__Clock_& c) { return c.clock.sec + c.clock.nanosec * 1e-9; });
  ASSERT_EQ(clocks.size(), 1u);  // keep last 1
  EXPECT_NEAR(clocks[0], 0.99, 1e-6);

  // /tf at the last tick agrees with the last joint state through the project's kinematics.
  const JointState q{joints.back().position[0], joints.back().position[1],
                     joints.back().position[2], joints.back().position[3]};
  struct Tf {
    std::string parent, child;
    Eigen::Vector3d t;
  };
  const auto tfs = Peer::Take<tf2_msgs_msg_dds__TFMessage_, std::vector<Tf>>(
      f.tf, [](const tf2_msgs_msg_dds__TFMessage_& m) {
        std::vector<Tf> out;
        for (uint32_t i = 0; i < m.transforms._length; ++i) {
          const auto& t = m.transforms._buffer[i];
          out.push_back(
              {t.header.frame_id,
               t.child_frame_id,
               {t.transform.translation.x, t.transform.translation.y, t.transform.translation.z}});
        }
        return out;
      });
  ASSERT_EQ(tfs.size(), 1u);
  ASSERT_EQ(tfs[0].size(), 3u);
  EXPECT_EQ(tfs[0][0].parent, "activegaze_base");
  EXPECT_EQ(tfs[0][0].child, "activegaze_tilt");
  EXPECT_EQ(tfs[0][1].child, "activegaze_left_camera_optical_frame");
  const auto expected = JointTransforms(f.session->Kinematics(), q);
  for (int i = 0; i < 3; ++i)
    EXPECT_LT((tfs[0][i].t - expected[i].parent_from_child.translation()).norm(), 1e-9);
  // /tf_static, transient local: a reader that joins late still gets the mount.
  const dds_entity_t late =
      f.peer->Reader(&tf2_msgs_msg_dds__TFMessage__desc, "rt/tf_static", true, 1);
  ASSERT_TRUE(Peer::WaitFor(late, DDS_DATA_AVAILABLE_STATUS, 30.0));
  const auto statics = Peer::Take<tf2_msgs_msg_dds__TFMessage_, std::string>(
      late, [](const tf2_msgs_msg_dds__TFMessage_& m) {
        return std::string(m.transforms._buffer[0].header.frame_id) + ">" +
               m.transforms._buffer[0].child_frame_id;
      });
  ASSERT_EQ(statics.size(), 1u);
  EXPECT_EQ(statics[0], "world>activegaze_base");

  // camera_info at the frame's zoom, with the images at 10 Hz of the run's clock: 10 pairs.
  EXPECT_EQ(f.bridge->Counters().images, 20u);
  struct Info {
    std::string frame, model;
    double fx, cx;
    uint32_t width;
  };
  const auto infos = Peer::Take<sensor_msgs_msg_dds__CameraInfo_, Info>(
      f.info, [](const sensor_msgs_msg_dds__CameraInfo_& m) {
        return Info{m.header.frame_id, m.distortion_model, m.k[0], m.k[2], m.width};
      });
  ASSERT_EQ(infos.size(), 1u);
  const auto latest = f.engine().Latest();
  const CameraIntrinsics c = f.session->Cameras().AtZoom(Eye::kLeft, latest->zoom);
  EXPECT_EQ(infos[0].frame, "activegaze_left_camera_optical_frame");
  EXPECT_EQ(infos[0].model, "plumb_bob");
  EXPECT_NEAR(infos[0].fx, c.fx, 1e-9);
  EXPECT_NEAR(infos[0].cx, c.cx, 1e-9);
  EXPECT_EQ(infos[0].width, static_cast<uint32_t>(c.width));
  // The images are the frames' own bytes, bgr8.
  struct Img {
    double t_s;
    std::string encoding;
    uint32_t w, h, step;
    std::vector<uint8_t> data;
  };
  const auto images = Peer::Take<sensor_msgs_msg_dds__Image_, Img>(
      f.image, [](const sensor_msgs_msg_dds__Image_& m) {
        return Img{m.header.stamp.sec + m.header.stamp.nanosec * 1e-9,
                   m.encoding,
                   m.width,
                   m.height,
                   m.step,
                   std::vector<uint8_t>(m.data._buffer, m.data._buffer + m.data._length)};
      });
  ASSERT_EQ(images.size(), 10u);
  EXPECT_EQ(images[0].encoding, "bgr8");
  EXPECT_EQ(images[0].step, images[0].w * 3);
  bool compared = false;
  for (const auto& snap : f.engine().History()) {
    if (std::abs(snap->t_s - images.back().t_s) > 1e-6) continue;
    ASSERT_EQ(images.back().data.size(), snap->left.total() * 3);
    EXPECT_TRUE(std::equal(images.back().data.begin(), images.back().data.end(),
                           snap->left.ptr<uint8_t>()));
    compared = true;
  }
  EXPECT_TRUE(compared);

  // The state and the events as JSON; the events are the engine's, in order.
  const auto states = Peer::Take<std_msgs_msg_dds__String_, std::string>(f.state, CopyString);
  ASSERT_FALSE(states.empty());
  EXPECT_EQ(nlohmann::json::parse(states.back())["state"],
            BehaviourStateName(f.engine().Latest()->state));
  const std::vector<std::string> events = f.TakeEvents();
  const std::vector<EngineEvent> engine_events = f.engine().Events();
  ASSERT_EQ(events.size(), engine_events.size());
  for (std::size_t i = 0; i < events.size(); ++i)
    EXPECT_EQ(nlohmann::json::parse(events[i])["name"], engine_events[i].name);
}

TEST(Ros2Bridge, TheFoundCupIsAMarker) {
  Fixture f(0.0);
  while (f.session->Advance(0.5) && f.engine().Searches().empty()) {
  }
  // On to the end of the first search.
  while (f.session->Advance(0.5) && !f.engine().Searches().front().completed) {
  }
  ASSERT_TRUE(f.engine().Searches().front().completed);
  f.session->Advance(0.1);
  struct Marker {
    std::string ns;
    int action;
    Eigen::Vector3d p;
    std::string frame;
  };
  const auto arrays = Peer::Take<visualization_msgs_msg_dds__MarkerArray_, std::vector<Marker>>(
      f.markers, [](const visualization_msgs_msg_dds__MarkerArray_& a) {
        std::vector<Marker> out;
        for (uint32_t i = 0; i < a.markers._length; ++i) {
          const auto& m = a.markers._buffer[i];
          out.push_back({m.ns,
                         m.action,
                         {m.pose.position.x, m.pose.position.y, m.pose.position.z},
                         m.header.frame_id});
        }
        return out;
      });
  ASSERT_EQ(arrays.size(), 1u);
  const std::vector<Marker>& m = arrays[0];
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m[0].action, 3);  // DELETEALL first: nothing stale stays in rviz
  const Eigen::Vector3d found = f.engine().Searches().front().found_point_m;
  bool seen = false;
  for (const Marker& k : m) {
    EXPECT_EQ(k.frame, "world");
    if (k.ns == "found_objects") {
      EXPECT_LT((k.p - ToRosWorld(found)).norm(), 1e-9);
      seen = true;
    }
  }
  EXPECT_TRUE(seen);
}

TEST(Ros2Bridge, ThePersonsEstimateIsAPose) {
  // walk_3kmh: attention finds the walking person and tracks them in 3-D.
  Fixture f(0.0, "walk_3kmh");
  ASSERT_TRUE(f.session->Advance(3.0));
  struct Pose {
    double t_s;
    Eigen::Vector3d p;
    std::string frame;
  };
  const auto persons = Peer::Take<geometry_msgs_msg_dds__PoseStamped_, Pose>(
      f.person, [](const geometry_msgs_msg_dds__PoseStamped_& m) {
        return Pose{m.header.stamp.sec + m.header.stamp.nanosec * 1e-9,
                    {m.pose.position.x, m.pose.position.y, m.pose.position.z},
                    m.header.frame_id};
      });
  ASSERT_FALSE(persons.empty()) << "no person estimate in 3 s of walk_3kmh";
  int compared = 0;
  for (const auto& snap : f.engine().History()) {
    const bool has = snap->person && snap->person->filtered_m;
    int published = 0;
    for (const Pose& p : persons) {
      if (std::abs(p.t_s - snap->t_s) > 1e-6) continue;
      ++published;
      ASSERT_TRUE(has) << "a pose at " << p.t_s << " s without an estimate";
      EXPECT_EQ(p.frame, "world");
      EXPECT_LT((p.p - ToRosWorld(*snap->person->filtered_m)).norm(), 1e-9);
      ++compared;
    }
    EXPECT_EQ(published, has ? 1 : 0) << snap->t_s;
  }
  EXPECT_GT(compared, 0);
}

TEST(Ros2Bridge, LookAtMovesTheHeadThroughTheSafetyLayer) {
  Fixture f(0.0);
  ASSERT_TRUE(f.session->Advance(0.5));
  f.TakeJoints();
  // 1.2 m ahead of the head, 15 cm to its left, 10 cm down (REP 103, the head's base frame).
  f.LookAt("activegaze_base", 1.2, 0.15, -0.1);
  ASSERT_TRUE(f.session->Advance(0.02));
  EXPECT_TRUE(f.engine().Manual());
  EXPECT_TRUE(f.EngineHasEvent("ros2_look_at", "m (world)"));
  ASSERT_TRUE(f.session->Advance(2.0));
  const std::vector<Joints> joints = f.TakeJoints();
  ASSERT_FALSE(joints.empty());
  const HeadKinematics& k = f.session->Kinematics();
  const IkResult ik = SolveFixationIk(k, k.WorldFromBase() * Eigen::Vector3d(0.15, -0.1, 1.2));
  ASSERT_TRUE(ik.ok()) << ik.message;
  const Eigen::Vector4d q = Eigen::Map<const Eigen::Vector4d>(joints.back().position.data());
  // 2 s is ample for these moves at the controller's limits; the encoders are quantised to
  // 0.088 deg (1.5e-3 rad) in the simulated servos.
  EXPECT_LT((q - ik.joints.AsVector()).cwiseAbs().maxCoeff(), 2e-3)
      << q.transpose() << " vs " << ik.joints.AsVector().transpose();

  // Far above the head (76 deg up; tilt reaches 45): the head goes as far as the safety layer's
  // range allows, no further.
  f.LookAt("activegaze_base", 0.5, 0.0, 2.0);
  ASSERT_TRUE(f.session->Advance(2.0));
  EXPECT_TRUE(f.EngineHasEvent("ros2_look_at", "tilt"));
  const std::vector<Joints> at_limit = f.TakeJoints();
  const JointLimit tilt = f.engine().Safety().SafeRange(Joint::kTilt);
  ASSERT_FALSE(at_limit.empty());
  for (const Joints& j : at_limit) {
    EXPECT_GE(j.position[1], tilt.min_rad - 2e-3);
    EXPECT_LE(j.position[1], tilt.max_rad + 2e-3);
  }
  EXPECT_LT(std::abs(at_limit.back().position[1] - tilt.min_rad), 0.02)
      << at_limit.back().position[1] << " vs the range's end " << tilt.min_rad;
}

TEST(Ros2Bridge, BadTargetsAreRejectedWithTheReason) {
  Fixture f(0.0);
  ASSERT_TRUE(f.session->Advance(0.2));
  f.LookAt("world", std::nan(""), 0.0, 0.0);
  ASSERT_TRUE(f.session->Advance(0.02));
  EXPECT_TRUE(f.EngineHasEvent("ros2_rejected", "look_at: the point is not finite"));
  f.LookAt("map", 1.0, 0.0, 0.0);
  ASSERT_TRUE(f.session->Advance(0.02));
  EXPECT_TRUE(f.EngineHasEvent("ros2_rejected", "unknown frame_id 'map'"));
  f.LookAt("world", -1.0, 0.0, 0.0);  // behind the head
  ASSERT_TRUE(f.session->Advance(0.02));
  EXPECT_TRUE(f.EngineHasEvent("ros2_rejected", "look_at (-1.000, 0.000, 0.000) in 'world'"));
  EXPECT_FALSE(f.engine().Manual());  // none of them took the head
  EXPECT_EQ(f.bridge->Counters().commands_rejected, 3u);
  EXPECT_EQ(f.bridge->Counters().commands_applied, 0u);
}

TEST(Ros2Bridge, StopHoldsTheHeadUntilResume) {
  Fixture f(0.0);
  ASSERT_TRUE(f.session->Advance(0.5));
  f.LookAt("activegaze_base", 1.0, -0.4, 0.2);
  ASSERT_TRUE(f.session->Advance(0.1));  // on its way
  f.Send(f.stop);
  f.LookAt("activegaze_base", 1.0, 0.4, 0.2);  // in the same tick as the stop: the stop wins
  ASSERT_TRUE(f.session->Advance(0.01));
  EXPECT_TRUE(f.EngineHasEvent("emergency_stop", "stopped by ros2"));
  EXPECT_TRUE(f.EngineHasEvent("ros2_stop"));
  EXPECT_TRUE(f.EngineHasEvent("ros2_rejected", "the stop wins"));
  EXPECT_TRUE(f.engine().Manual());
  EXPECT_EQ(f.engine().ManualOwner(), "ros2");
  const JointState at_stop = *f.engine().ManualTarget();
  // A target after the stop is refused too (a node streaming targets cannot undo a stop).
  ASSERT_TRUE(f.session->Advance(0.3));
  f.LookAt("activegaze_base", 1.0, 0.4, 0.2);
  ASSERT_TRUE(f.session->Advance(0.5));
  EXPECT_TRUE(f.EngineHasEvent("ros2_rejected", "stopped from ROS; send resume first"));
  f.TakeJoints();
  ASSERT_TRUE(f.session->Advance(0.5));
  const std::vector<Joints> held = f.TakeJoints();
  ASSERT_GT(held.size(), 10u);
  for (const Joints& j : held)  // standing where it stopped, not at either target
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(j.position[i], at_stop.AsVector()(i), 2e-3) << i;
  f.Send(f.resume);
  ASSERT_TRUE(f.session->Advance(0.1));
  EXPECT_FALSE(f.engine().Manual());
  EXPECT_TRUE(f.EngineHasEvent("ros2_resume", "the behaviour has the head again"));
  // The state topic said manual while held, and not after (it is sent on every change).
  const auto states = Peer::Take<std_msgs_msg_dds__String_, std::string>(f.state, CopyString);
  ASSERT_GE(states.size(), 2u);
  EXPECT_TRUE(nlohmann::json::parse(states[states.size() - 2])["manual"].get<bool>());
  EXPECT_FALSE(nlohmann::json::parse(states.back())["manual"].get<bool>());
  // After the resume, targets are taken again.
  f.LookAt("activegaze_base", 1.0, 0.0, 0.0);
  ASSERT_TRUE(f.session->Advance(0.05));
  EXPECT_EQ(f.engine().ManualOwner(), "ros2");
}

TEST(Ros2Bridge, TheOperatorsHoldIsNotRos2s) {
  // The GUI's Stop motors (or manual control): ROS can neither take the head nor hand it back.
  Fixture f(0.0);
  ASSERT_TRUE(f.session->Advance(0.5));
  f.engine().EmergencyStop();
  ASSERT_TRUE(f.session->Advance(0.05));
  const JointState held = *f.engine().ManualTarget();
  f.LookAt("activegaze_base", 1.0, 0.3, 0.0);
  ASSERT_TRUE(f.session->Advance(0.05));
  EXPECT_TRUE(f.EngineHasEvent("ros2_rejected", "look_at: the operator holds the head (manual)"));
  f.Send(f.resume);
  ASSERT_TRUE(f.session->Advance(0.05));
  EXPECT_TRUE(f.EngineHasEvent("ros2_rejected", "resume: the operator holds the head (manual)"));
  EXPECT_TRUE(f.engine().Manual());
  EXPECT_EQ(f.engine().ManualOwner(), "operator");
  EXPECT_LT((f.engine().ManualTarget()->AsVector() - held.AsVector()).norm(), 1e-12);
  // A ROS stop on top of it leaves it the operator's.
  f.Send(f.stop);
  ASSERT_TRUE(f.session->Advance(0.05));
  EXPECT_EQ(f.engine().ManualOwner(), "operator");
  // The operator hands it back; ROS may then take it.
  f.engine().SetManualTarget(std::nullopt);
  f.Send(f.resume);  // the ROS stop above latched; resume clears it
  f.LookAt("activegaze_base", 1.0, 0.3, 0.0);
  ASSERT_TRUE(f.session->Advance(0.05));
  EXPECT_EQ(f.engine().ManualOwner(), "ros2");
}

TEST(Ros2Bridge, HostileFrameIdsAreQuotedAndTheReportSurvives) {
  Fixture f(0.0);
  ASSERT_TRUE(f.session->Advance(0.2));
  f.LookAt(std::string("\xff\xfe bad\n") + std::string(100000, 'x'), 1.0, 0.0, 0.0);
  ASSERT_TRUE(f.session->Advance(0.05));
  bool seen = false;
  for (const EngineEvent& e : f.engine().Events()) {
    if (e.name != "ros2_rejected") continue;
    seen = true;
    EXPECT_LT(e.detail.size(), 300u) << "the frame id is cut";
    for (unsigned char c : e.detail) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << int(c);
  }
  EXPECT_TRUE(seen);
  // The run's report is still written (strict JSON, whatever came in).
  const std::string json = ReportToJson(f.session->Report());
  EXPECT_NE(json.find("ros2_rejected"), std::string::npos);
}

}  // namespace
}  // namespace ag::ros2
