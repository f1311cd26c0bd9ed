// Hardware in the loop: the shipped scenarios through the Dynamixel driver, the Protocol 2.0 byte
// stream, a termios port and the servo emulator on a pseudo-terminal (`--motors
// dynamixel:emulated`); the simulator renders from the angles the servos report. The searches
// meet the same bounds as with the simulated motors (search_scenarios_test), and a servo that
// stops answering mid-run stops the head, names itself in the events and the report, and the
// session reconnects without a restart.
#include <gtest/gtest.h>

#include "core/pipeline/sim_session.h"

namespace ag {
namespace {

SimRunOptions ThroughTheServos() {
  SimRunOptions options;
  options.motors = ParseMotorSpec("dynamixel:emulated");
  return options;
}

sim::Scenario Scenario(const std::string& name) {
  return sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/" + name + ".json");
}

const std::string kFace = std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png";

void ExpectEverySearchFinds(const RunReport& r, std::size_t searches) {
  EXPECT_EQ(r.motors, "dynamixel:emulated");
  EXPECT_EQ(r.motor_status, "ok");
  ASSERT_EQ(r.searches.size(), searches) << r.scenario;
  for (const auto& s : r.searches) {
    EXPECT_TRUE(s.found) << r.scenario << ": looked at " << s.true_object_id << ", found '"
                         << s.found_object_id << "'";
    // The bounds of search_scenarios_test: 3 cm and 1.5 s. Measured through the servos:
    // look_at_cup 1.5 cm in 0.97 s (0.73 s with the simulated motors: the X-series' coarser
    // encoder, 0.088 deg, settles the fixations a frame or two later); three_objects <= 1.6 cm,
    // <= 1.20 s.
    EXPECT_LE(s.object_error_m, 0.03) << r.scenario << " " << s.true_object_id;
    EXPECT_LE(s.t_search_s, 1.5) << r.scenario << " " << s.true_object_id;
  }
}

TEST(HardwareInTheLoopTest, LookAtCupThroughTheDynamixelDriver) {
  SimSession session(Scenario("look_at_cup"), kFace, ThroughTheServos());
  ExpectEverySearchFinds(session.Run(), 1);
  ASSERT_NE(session.Dynamixel(), nullptr);
  const dxl::BusCounters c = session.Dynamixel()->Driver().Counters();
  EXPECT_GT(c.transactions, 1000);  // every control tick and frame went over the bus
  EXPECT_EQ(c.timeouts + c.corrupt, 0);
}

TEST(HardwareInTheLoopTest, ThreeObjectsThroughTheDynamixelDriver) {
  SimSession session(Scenario("three_objects"), kFace, ThroughTheServos());
  ExpectEverySearchFinds(session.Run(), 3);
}

TEST(HardwareInTheLoopTest, ASilentServoStopsTheHeadAndTheSessionReconnects) {
  SimRunOptions options = ThroughTheServos();
  SimSession session(Scenario("look_at_cup"), kFace, options);
  session.Advance(3.0);
  dxl::ServoEmulator* emulator = session.Dynamixel()->Emulator();
  ASSERT_NE(emulator, nullptr);
  dxl::EmulatorFaults faults;
  faults.silent_ids = {2};  // the tilt servo
  emulator->SetFaults(faults);
  const double pan_at_fault = emulator->Truth(1).position_rad;
  session.Advance(2.0);
  RunReport r = session.Report();
  EXPECT_NE(r.motor_status.find("disconnected: servo 2 on"), std::string::npos) << r.motor_status;
  EXPECT_NE(r.motor_status.find("tilt"), std::string::npos) << r.motor_status;
  bool named = false;
  for (const auto& e : r.events)
    named |= e.name == "motors_disconnected" && e.detail.find("servo 2") != std::string::npos;
  EXPECT_TRUE(named) << "no motors_disconnected event naming servo 2";
  // The other joints hold: the pan has not moved beyond the last goal it had (a few ticks).
  EXPECT_NEAR(emulator->Truth(1).position_rad, pan_at_fault, 0.05);
  emulator->SetFaults({});
  EXPECT_TRUE(session.GetEngine().ReconnectMotors());
  EXPECT_TRUE(session.GetEngine().Manual());  // holding where it stands until handed back
  session.GetEngine().SetManualTarget(std::nullopt);
  session.Advance(1.0);
  r = session.Report();
  EXPECT_EQ(r.motor_status, "ok");
  bool back = false;
  for (const auto& e : r.events) back |= e.name == "motors_ok";
  EXPECT_TRUE(back);
}

TEST(HardwareInTheLoopTest, TorqueOffFreesTheServosAndTorqueOnHoldsWhereTheHandLeftThem) {
  SimSession session(Scenario("look_at_cup"), kFace, ThroughTheServos());
  session.Advance(3.0);
  dxl::ServoEmulator* emulator = session.Dynamixel()->Emulator();
  ASSERT_NE(emulator, nullptr);
  Engine& engine = session.GetEngine();
  ASSERT_TRUE(engine.SetTorque(false));
  EXPECT_FALSE(engine.TorqueOn());
  for (std::uint8_t id = 1; id <= 4; ++id) EXPECT_FALSE(emulator->Truth(id).torque) << int(id);
  // The operator turns the pan by hand while the behaviour goes on: nothing drives it back. The
  // servo's goal stays the old one (a real X-series goes back to it when the torque comes on).
  emulator->MoveByHand(1, 0.30);
  session.Advance(1.0);
  EXPECT_NEAR(emulator->Truth(1).position_rad, 0.30, 1e-9);
  ASSERT_TRUE(engine.SetTorque(true));
  EXPECT_TRUE(engine.TorqueOn());
  EXPECT_TRUE(engine.Manual());  // holding there until the operator hands the head back
  for (std::uint8_t id = 1; id <= 4; ++id) EXPECT_TRUE(emulator->Truth(id).torque) << int(id);
  // No jump at any moment: within one encoder tick (0.088 deg) and the controller's settling of
  // where the hand left it, sampled every 10 ms (a return to the old goal at 4.8 rad/s would be
  // 0.05 rad off within 10 ms).
  double worst = 0.0;
  for (int i = 0; i < 100; ++i) {
    session.Advance(0.01);
    worst = std::max(worst, std::abs(emulator->Truth(1).position_rad - 0.30));
  }
  EXPECT_LT(worst, 0.003);
  const RunReport r = session.Report();
  std::vector<std::string> names;
  for (const auto& e : r.events)
    if (e.name.rfind("torque", 0) == 0) names.push_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{"torque_off", "torque_on"}));
  EXPECT_EQ(r.motor_status, "ok");
}

TEST(HardwareInTheLoopTest, TorqueOnTheSimulatedMotorsToo) {
  SimSession session(Scenario("look_at_cup"), kFace, SimRunOptions());
  session.Advance(1.0);
  Engine& engine = session.GetEngine();
  ASSERT_TRUE(engine.SetTorque(false));
  const JointState before = session.Motors().Read().position;
  session.Advance(2.0);  // the person looks at the cup; with the torque off the head stays
  const JointState after = session.Motors().Read().position;
  EXPECT_EQ(before.AsVector(), after.AsVector());
  ASSERT_TRUE(engine.SetTorque(true));
  engine.SetManualTarget(std::nullopt);
  session.Advance(2.0);
  EXPECT_NE(after.AsVector(), session.Motors().Read().position.AsVector());
}

// A stepped run through the emulator is the same every time: each write to the in-process
// emulator returns once the emulator has handled it, so a goal written at virtual time t acts from
// t, wherever the emulator's thread is scheduled. Before, the same wave_and_walk run gave a depth
// RMSE of 0.06-0.15 m (0.85 m once) from run to run.
TEST(HardwareInTheLoopTest, ASteppedRunThroughTheServosIsTheSameEveryTime) {
  std::vector<Eigen::Vector4d> joints;
  std::vector<std::vector<std::pair<std::string, double>>> events;
  for (int run = 0; run < 2; ++run) {
    SimSession session(Scenario("wave_and_walk"), kFace, ThroughTheServos());
    Eigen::Vector4d sum = Eigen::Vector4d::Zero();
    for (int i = 0; i < 30; ++i) {  // 3 s: the wave, attention and the first 3-D fixes
      session.Advance(0.1);
      sum += session.Motors().Read().position.AsVector();
    }
    joints.push_back(sum);
    events.emplace_back();
    for (const EngineEvent& e : session.Report().events) events.back().emplace_back(e.name, e.t_s);
  }
  EXPECT_EQ(joints[0], joints[1]);  // bit for bit
  EXPECT_EQ(events[0], events[1]);
  bool attention = false;
  for (const auto& [name, t] : events[0]) attention = attention || name == "attention";
  EXPECT_TRUE(attention);  // the head moved: the comparison means something
}

}  // namespace
}  // namespace ag
