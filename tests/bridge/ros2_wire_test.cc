// The bridge over the wire: `activegaze-cli run --realtime --ros2 --ros2-loopback` in its own
// process, and this test process as the ROS 2 node on the other side (a Cyclone DDS participant
// with the ROS 2 types and QoS, on the same loopback configuration): a look-at target in, the
// joint states moving to it out, then a stop. Waits are for events; the run's own duration and
// a generous guard only end a hang.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bridge/ros2_options.h"
#include "core/geometry/head_ik.h"
#include "core/geometry/head_kinematics.h"
#include "tests/bridge/ros2_peer.h"

extern char** environ;

namespace ag::ros2 {
namespace {

using test::Peer;
constexpr int kDomain = 92;

struct Child {
  pid_t pid = -1;
  ~Child() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
  bool Running() {
    if (pid <= 0) return false;
    int status = 0;
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == 0) return true;
    exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    pid = -1;
    return false;
  }
  int Wait() {
    if (pid > 0) {
      int status = 0;
      waitpid(pid, &status, 0);
      exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      pid = -1;
    }
    return exit_status;
  }
  int exit_status = -1;
};

std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The users of the group 239.255.0.1 over every interface, from /proc/net/igmp's lines
// "\t\t\t\t0100FFEF     2 0:00000000\t\t0".
int DiscoveryGroupUsers(const std::string& igmp) {
  int users = 0;
  std::istringstream lines(igmp);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::string group;
    int n = 0;
    if (fields >> group >> n && group == "0100FFEF") users += n;
  }
  return users;
}

TEST(Ros2Wire, ALookAtTargetInTheJointStatesOutAndAStop) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("ag_ros2_wire_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  // look_at_cup for 15 s of real time: the commands below need a second or two of it.
  nlohmann::json scenario =
      nlohmann::json::parse(ReadFile(std::string(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json"));
  scenario["duration_s"] = 15.0;
  std::ofstream(dir / "scenario.json") << scenario.dump(2);

  const int igmp_before = DiscoveryGroupUsers(ReadFile("/proc/net/igmp"));
  // This process's side: the same loopback configuration, so nothing leaves the machine.
  const dds_entity_t domain = dds_create_domain(kDomain, LoopbackConfig().c_str());
  ASSERT_GT(domain, 0) << dds_strretcode(domain);
  Peer peer(kDomain);
  const dds_entity_t joints =
      peer.Reader(&sensor_msgs_msg_dds__JointState__desc, "rt/activegaze/joint_states", false, 200);
  const dds_entity_t events =
      peer.Reader(&std_msgs_msg_dds__String__desc, "rt/activegaze/events", false, 1000);
  const dds_entity_t look_at =
      peer.Writer(&geometry_msgs_msg_dds__PointStamped__desc, "rt/activegaze/look_at");
  const dds_entity_t stop = peer.Writer(&std_msgs_msg_dds__Empty__desc, "rt/activegaze/stop");

  const std::string report = (dir / "report.json").string();
  const std::string scenario_path = (dir / "scenario.json").string();
  std::vector<std::string> args = {
      AG_CLI_PATH, "run",    "--scenario",      scenario_path,   "--realtime",           "--report",
      report,      "--ros2", "--ros2-loopback", "--ros2-domain", std::to_string(kDomain)};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  Child child;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = (dir / "cli.log").string();
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_EQ(posix_spawn(&child.pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);

  // The run's subscription found (discovery over loopback), and its joint states arriving.
  const auto guard = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  auto in_time = [&] { return std::chrono::steady_clock::now() < guard; };
  while (Peer::Matched(look_at) == 0 && child.Running() && in_time())
    Peer::WaitFor(look_at, DDS_PUBLICATION_MATCHED_STATUS, 1.0);
  ASSERT_GT(Peer::Matched(look_at), 0u) << ReadFile(log);
  ASSERT_TRUE(Peer::WaitFor(joints, DDS_DATA_AVAILABLE_STATUS, 30.0)) << ReadFile(log);

  // Loopback only: neither process has joined DDS's discovery multicast group (239.255.0.1,
  // "0100FFEF" in the kernel's table) on any interface, as Cyclone does by default: its users are
  // as many as before the run (other DDS programs on the machine may hold it).
  const std::string igmp = ReadFile("/proc/net/igmp");
  ASSERT_NE(igmp.find("Device"), std::string::npos) << "no /proc/net/igmp to check";
  EXPECT_EQ(DiscoveryGroupUsers(igmp), igmp_before) << igmp;

  // 1 m ahead of the head, 20 cm to its right, 5 cm up (REP 103, the head's base frame).
  geometry_msgs_msg_dds__PointStamped_ target{};
  target.header.frame_id = const_cast<char*>("activegaze_base");
  target.point = {1.0, -0.2, 0.05};
  ASSERT_EQ(dds_write(look_at, &target), DDS_RETCODE_OK);
  const HeadKinematics kinematics;  // look_at_cup's head: the default, on its stand
  const IkResult ik = SolveFixationIk(kinematics, Eigen::Vector3d(-0.2, 0.05, 1.0));
  ASSERT_TRUE(ik.ok());

  auto names = [](const std::vector<std::string>& json) {
    std::vector<std::string> out;
    for (const auto& j : json) out.push_back(nlohmann::json::parse(j)["name"]);
    return out;
  };
  auto copy_string = [](const std_msgs_msg_dds__String_& m) { return std::string(m.data); };
  std::vector<std::string> seen;
  double error = 1e9;
  while (error > 2e-3 && child.Running() && in_time()) {
    Peer::WaitFor(joints, DDS_DATA_AVAILABLE_STATUS, 1.0);
    const auto q = Peer::Take<sensor_msgs_msg_dds__JointState_, Eigen::Vector4d>(
        joints, [](const sensor_msgs_msg_dds__JointState_& m) {
          return Eigen::Vector4d(Eigen::Map<const Eigen::Vector4d>(m.position._buffer));
        });
    if (!q.empty()) error = (q.back() - ik.joints.AsVector()).cwiseAbs().maxCoeff();
    for (const auto& n :
         names(Peer::Take<std_msgs_msg_dds__String_, std::string>(events, copy_string)))
      seen.push_back(n);
  }
  // The head reached the target (the simulated encoders' 0.088 deg steps, 1.5e-3 rad).
  EXPECT_LT(error, 2e-3) << ReadFile(log);
  EXPECT_NE(std::find(seen.begin(), seen.end(), "ros2_look_at"), seen.end());
  EXPECT_NE(std::find(seen.begin(), seen.end(), "manual_on"), seen.end());

  std_msgs_msg_dds__Empty_ empty{};
  ASSERT_EQ(dds_write(stop, &empty), DDS_RETCODE_OK);
  while (std::find(seen.begin(), seen.end(), "ros2_stop") == seen.end() && child.Running() &&
         in_time()) {
    Peer::WaitFor(events, DDS_DATA_AVAILABLE_STATUS, 1.0);
    for (const auto& n :
         names(Peer::Take<std_msgs_msg_dds__String_, std::string>(events, copy_string)))
      seen.push_back(n);
  }
  EXPECT_NE(std::find(seen.begin(), seen.end(), "ros2_stop"), seen.end());
  EXPECT_NE(std::find(seen.begin(), seen.end(), "emergency_stop"), seen.end());

  // The run ends at its duration, and its report has the commands among its events.
  EXPECT_EQ(child.Wait(), 0) << ReadFile(log);
  const nlohmann::json r = nlohmann::json::parse(ReadFile(report));
  std::vector<std::string> logged;
  for (const auto& e : r["events"]) logged.push_back(e["name"]);
  EXPECT_NE(std::find(logged.begin(), logged.end(), "ros2_look_at"), logged.end());
  EXPECT_NE(std::find(logged.begin(), logged.end(), "ros2_stop"), logged.end());
  EXPECT_NE(ReadFile(log).find("ros2: ROS 2 domain 92 (loopback only)"), std::string::npos);
  dds_delete(domain);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ag::ros2
