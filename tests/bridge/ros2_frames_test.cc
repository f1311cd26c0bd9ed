// The ROS conventions of bridge/ros2_frames.h against the project's own kinematics.
#include "bridge/ros2_frames.h"

#include <cmath>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "bridge/ros2_options.h"
#include "bridge/ros2_publish.h"

namespace ag::ros2 {
namespace {

// Composes the published chain base -> tilt -> optical frame in the ROS world.
Eigen::Isometry3d RosWorldFromOptical(const HeadKinematics& k, const JointState& q, Eye eye) {
  const std::vector<FrameTransform> t = JointTransforms(k, q);
  EXPECT_EQ(t.size(), 3u);
  const Eigen::Isometry3d world_base = StaticTransform(k).parent_from_child;
  return world_base * t[0].parent_from_child * t[eye == Eye::kLeft ? 1 : 2].parent_from_child;
}

TEST(Ros2Frames, Rep103AxesAreAProperRotation) {
  const Eigen::Matrix3d& r = RosFromProjectAxes();
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  // The project's forward (z), left (x) and up (y) are REP 103's x, y and z.
  EXPECT_TRUE(ToRosWorld({0, 0, 1}).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(ToRosWorld({1, 0, 0}).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(ToRosWorld({0, 1, 0}).isApprox(Eigen::Vector3d(0, 0, 1)));
  const Eigen::Vector3d p(0.3, -0.2, 1.7);
  EXPECT_TRUE(FromRosWorld(ToRosWorld(p)).isApprox(p));
}

TEST(Ros2Frames, TheChainPutsEachCameraWhereTheKinematicsDo) {
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();
  world_from_base.translate(Eigen::Vector3d(0.1, 1.2, -0.3));
  world_from_base.rotate(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  const HeadKinematics k(HeadGeometry::Default(), world_from_base);
  for (const JointState& q : {JointState{0, 0, -0.1, 0.1}, JointState{0.4, -0.3, -0.2, 0.05},
                              JointState{-1.0, 0.5, 0.1, 0.6}}) {
    for (Eye eye : {Eye::kLeft, Eye::kRight}) {
      const Eigen::Isometry3d t = RosWorldFromOptical(k, q, eye);
      EXPECT_LT((t.translation() - ToRosWorld(k.CameraCentre(q, eye))).norm(), 1e-12);
      // The optical frame's z is the camera's optical axis (REP 103's _optical convention).
      EXPECT_LT((t.linear().col(2) - ToRosWorld(k.OpticalAxis(q, eye))).norm(), 1e-12);
      // Its y points down: against the world's up, for a camera looking roughly level.
      if (std::abs(q.tilt_rad) < 0.6) EXPECT_LT(t.linear().col(1).z(), 0.0);
    }
  }
}

TEST(Ros2Frames, LookAtPointsInEachFrame) {
  const HeadKinematics k;
  const JointState q{0.3, 0.1, -0.15, 0.2};
  std::string error;
  const Eigen::Vector3d p_ros(1.0, 0.2, -0.1);  // 1 m ahead, 20 cm left, 10 cm down
  const auto world = LookAtPointInWorld("world", p_ros, k, q, &error);
  ASSERT_TRUE(world) << error;
  EXPECT_TRUE(world->isApprox(Eigen::Vector3d(0.2, -0.1, 1.0)));
  EXPECT_TRUE(LookAtPointInWorld("", p_ros, k, q, &error)->isApprox(*world));
  EXPECT_TRUE(LookAtPointInWorld("/world", p_ros, k, q, &error)->isApprox(*world));
  // A point given in the left optical frame is where that camera sees it.
  const Eigen::Vector3d in_camera(0.05, -0.02, 0.8);
  const auto seen = LookAtPointInWorld(kLeftOpticalFrame, in_camera, k, q, &error);
  ASSERT_TRUE(seen);
  EXPECT_LT((*seen - k.WorldFromCamera(q, Eye::kLeft) * in_camera).norm(), 1e-12);
  // The tilt frame, via the published transform.
  const Eigen::Isometry3d world_tilt =
      StaticTransform(k).parent_from_child * JointTransforms(k, q)[0].parent_from_child;
  const auto tilt = LookAtPointInWorld(kTiltFrame, p_ros, k, q, &error);
  ASSERT_TRUE(tilt);
  EXPECT_LT((ToRosWorld(*tilt) - world_tilt * p_ros).norm(), 1e-12);

  EXPECT_FALSE(LookAtPointInWorld("map", p_ros, k, q, &error));
  EXPECT_NE(error.find("unknown frame_id 'map'"), std::string::npos) << error;
  EXPECT_FALSE(LookAtPointInWorld("world", {std::nan(""), 0, 1}, k, q, &error));
  EXPECT_NE(error.find("not finite"), std::string::npos) << error;
  EXPECT_FALSE(LookAtPointInWorld("world", {HUGE_VAL, 0, 1}, k, q, &error));
}

TEST(Ros2Frames, Stamps) {
  EXPECT_EQ(ToStamp(12.25).sec, 12);
  EXPECT_EQ(ToStamp(12.25).nanosec, 250000000u);
  EXPECT_EQ(ToStamp(0.9999999999).sec, 1);  // rounds up into the next second
  EXPECT_EQ(ToStamp(0.9999999999).nanosec, 0u);
  EXPECT_EQ(ToStamp(-3.0).sec, 0);
  EXPECT_EQ(ToStamp(std::nan("")).sec, 0);
  EXPECT_EQ(ToStamp(1e12).sec, 2147483647);
  EXPECT_NEAR(FromStamp(ToStamp(1766661234.123456789)), 1766661234.123456789, 1e-6);
}

TEST(Ros2Frames, FacingAlongPointsXAlongTheDirection) {
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-0.3, 0.8, -0.2),
                                   Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -2)}) {
    const Eigen::Quaterniond q = FacingAlong(d);
    EXPECT_NEAR(q.norm(), 1.0, 1e-12);
    EXPECT_LT((q * Eigen::Vector3d::UnitX() - d.normalized()).norm(), 1e-12);
  }
  EXPECT_TRUE(FacingAlong({std::nan(""), 0, 0}).isApprox(Eigen::Quaterniond::Identity()));
}

TEST(Ros2Options, DomainIdsAndChecks) {
  EXPECT_EQ(ParseDomainId("0"), 0);
  EXPECT_EQ(ParseDomainId("232"), 232);
  EXPECT_FALSE(ParseDomainId("233"));
  EXPECT_FALSE(ParseDomainId("-1"));
  EXPECT_FALSE(ParseDomainId("1.5"));
  EXPECT_FALSE(ParseDomainId("7x"));
  EXPECT_FALSE(ParseDomainId(""));
  Ros2Options o;
  std::string error;
  EXPECT_TRUE(o.Check(&error));
  o.image_rate_hz = std::nan("");
  EXPECT_FALSE(o.Check(&error));
  o.image_rate_hz = 5;
  o.ns = "activegaze";
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("namespace"), std::string::npos);
}

TEST(Ros2Options, TheLoopbackConfigurationKeepsToLoopback) {
  const std::string xml = LoopbackConfig();
  EXPECT_NE(xml.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  EXPECT_NE(xml.find("<NetworkInterface address=\"127.0.0.1\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<Peer address=\"127.0.0.1\"/>"), std::string::npos);
}

TEST(Ros2Options, TheShippedConfigurationFileIsTheOneApplied) {
  // resources/ros2/cyclonedds_loopback.xml, for the ROS 2 nodes on this machine, says what
  // --ros2-loopback applies: the same elements, comments and layout aside.
  std::ifstream in(std::string(AG_RESOURCE_DIR) + "/ros2/cyclonedds_loopback.xml");
  ASSERT_TRUE(in) << "no resources/ros2/cyclonedds_loopback.xml";
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text = std::regex_replace(text, std::regex("<\\?xml[^>]*\\?>|<!--[\\s\\S]*?-->"), "");
  text = std::regex_replace(text, std::regex(">\\s+<"), "><");
  text = std::regex_replace(text, std::regex("^\\s+|\\s+$"), "");
  EXPECT_EQ(text, LoopbackConfig());
}

TEST(Ros2Json, StateAndEventsAreJsonEvenForHostileText) {
  EXPECT_EQ(StateJson("searching", false, 1.5),
            R"({"manual":false,"state":"searching","t_s":1.5})");
  const std::string e = EventJson(2.0, "motors_fault", std::string("port \"x\"\n\xff\xfe"));
  EXPECT_NE(e.find(R"(port \"x\"\n)"), std::string::npos) << e;
  EXPECT_EQ(e.find('\xff'), std::string::npos);  // invalid UTF-8 replaced
}

}  // namespace
}  // namespace ag::ros2
