// Threaded real time and stepped mode agree; the watchdog holds the head when vision stalls; no
// command beyond a joint limit reaches the driver.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/control/held_motor_driver.h"
#include "core/pipeline/replay_session.h"
#include "core/pipeline/sim_session.h"
#include "core/sensors/recording.h"
#include "core/sim/sim_camera_source.h"
#include "core/sim/stereo_rig.h"
#include "core/util/logging.h"
#include "tests/support/test_util.h"

namespace ag {
namespace {

const std::string kFace = std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png";

sim::Scenario ShortLookAtCup() {
  sim::Scenario s = sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json");
  s.person.gaze.back().t_s = 0.5;  // look at the cup from 0.5 s: steady at ~3.5 s
  s.duration_s = 8.0;
  return s;
}

TEST(EngineModesTest, ThreadedRealTimeAndSteppedFindTheSameObject) {
  std::string found[2];
  for (int realtime = 0; realtime < 2; ++realtime) {
    SimRunOptions options;
    options.realtime = realtime == 1;
    options.stop_after_searches = true;
    options.expected_searches = 1;
    SimSession session(ShortLookAtCup(), kFace, options);
    const RunReport r = session.Run();
    ASSERT_EQ(r.searches.size(), 1u) << (realtime ? "realtime" : "stepped");
    EXPECT_TRUE(r.searches[0].record.completed);
    found[realtime] = r.searches[0].found_object_id;
    if (realtime) {
      EXPECT_EQ(r.mode, "realtime");
    }
  }
  EXPECT_EQ(found[0], "cup");
  EXPECT_EQ(found[1], found[0]);
}

// A camera that stops delivering frames after `frames` (a stalled vision pipeline), until released.
class StallingSource : public CameraSource {
 public:
  StallingSource(CameraSource* inner, int frames) : inner_(inner), frames_(frames) {}
  std::optional<StereoFrame> Grab() override {
    grabbed_ = count_;
    if (count_++ >= frames_) {
      while (!release_.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return std::nullopt;
    }
    return inner_->Grab();
  }
  double FrameRateHz() const override { return inner_->FrameRateHz(); }
  std::string Describe() const override { return "stalling"; }
  std::atomic<bool> release_{false};
  std::atomic<int> grabbed_{0};  // frames handed out so far (the vision worker may drop some)

 private:
  CameraSource* inner_;
  int frames_, count_ = 0;
};

// Forwards to a driver and records the position commands that reach it.
class RecordingDriver : public MotorDriver {
 public:
  explicit RecordingDriver(MotorDriver* inner) : inner_(inner) {}
  void CommandPosition(const JointState& t) override {
    std::lock_guard<std::mutex> lock(mutex_);
    commands_.push_back(t);
    inner_->CommandPosition(t);
  }
  void CommandVelocity(const JointRates& r) override { inner_->CommandVelocity(r); }
  void Stop() override { inner_->Stop(); }
  EncoderReading Read() override { return inner_->Read(); }
  DriverStatus Status() const override { return inner_->Status(); }
  std::vector<JointState> Commands() {
    std::lock_guard<std::mutex> lock(mutex_);
    return commands_;
  }

 private:
  MotorDriver* inner_;
  std::mutex mutex_;
  std::vector<JointState> commands_;
};

// walk_3kmh in real time on the simulated head: the person walks across, so the head is moving
// when the frames stop.
struct RealTimeWalk {
  const sim::Scenario s =
      sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/walk_3kmh.json");
  const sim::World world{s, kFace};
  const HeadKinematics kin = sim::ScenarioKinematics(s);
  const ZoomCameraModel camera = sim::ScenarioCamera(s);
  RealTimeClock clock;
  SimulatedMotorDriver motors{kin, MotorLimits(), &clock, sim::InitialJoints(world, kin)};
  SimulatedZoomDriver zoom{1.0, 9.5, &clock};
  sim::SimCameraSource sim_source{world, kin, camera, &motors, &zoom, &clock};
};

TEST(EngineModesTest, WatchdogHoldsTheHeadWhenVisionStalls) {
  Logger::Instance().SetStderrEnabled(false);
  RealTimeWalk walk;
  const sim::World& world = walk.world;
  const HeadKinematics& kin = walk.kin;
  const ZoomCameraModel& camera = walk.camera;
  RealTimeClock& clock = walk.clock;
  SimulatedMotorDriver& motors = walk.motors;
  sim::SimCameraSource& sim_source = walk.sim_source;
  StallingSource source(&sim_source, 45);  // 1.5 s of frames, then nothing
  SimulatedGazeSource gaze(world);
  RecordingDriver recorder(&motors);
  Engine engine(kin, camera, &source, &recorder, &gaze, &clock, EngineOptions());
  engine.Start();
  // By events, not by time (a loaded machine may run the control loop late): the watchdog's
  // hold, then the head at rest after braking, then 100 more control ticks with it there.
  const auto wait_for = [](const std::function<bool()>& done) {
    const auto guard = std::chrono::steady_clock::now() + std::chrono::minutes(2);
    while (!done() && std::chrono::steady_clock::now() < guard)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return done();
  };
  const auto has_hold = [&] {
    for (const auto& e : engine.Events())
      if (e.name == "watchdog_hold") return true;
    return false;
  };
  const bool hold_seen = wait_for(has_hold);
  const bool at_rest = wait_for([&] {
    const JointRates v = motors.Read().velocity;
    return v.pan_rad_s == 0.0 && v.tilt_rad_s == 0.0 && v.left_vergence_rad_s == 0.0 &&
           v.right_vergence_rad_s == 0.0;
  });
  const JointState held = motors.TruePosition();
  const std::uint64_t ticks = engine.ControlTicks();
  const bool ticked = wait_for([&] { return engine.ControlTicks() >= ticks + 100; });
  const JointState later = motors.TruePosition();
  source.release_ = true;
  engine.Stop();
  EXPECT_TRUE(hold_seen);
  EXPECT_TRUE(at_rest);
  EXPECT_TRUE(ticked);
  Logger::Instance().SetStderrEnabled(true);
  // Held: the watchdog's event, then no motion over 100 control ticks. (The controller's
  // Holding() flag is not read here: after the source is released and the engine stopped it says
  // what stopping left, and read while the control thread runs it would be a data race.)
  EXPECT_LT((later.AsVector() - held.AsVector()).cwiseAbs().maxCoeff(), 1e-9);
  bool watchdog = false;
  for (const auto& e : engine.Events()) watchdog |= e.name == "watchdog_hold";
  EXPECT_TRUE(watchdog);
  // And nothing beyond a joint limit ever reached the driver.
  for (const JointState& q : recorder.Commands()) EXPECT_TRUE(kin.WithinLimits(q));
}

TEST(EngineModesTest, TargetsBeyondTheJointLimitsNeverReachTheDriver) {
  // The head mounted 2.6 m up and a seated person walking in under it: tracking their face needs
  // the tilt far beyond its 45 deg limit.
  sim::Scenario s = sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json");
  s.head.position_m = Eigen::Vector3d(0, 2.6, 0);
  s.head.initial_fixate = "";
  s.person.path = {{0.0, Eigen::Vector3d(0.0, 0.0, 2.0), 0.0},
                   {1.5, Eigen::Vector3d(0.3, 0.0, 0.6), 0.0}};
  s.table.present = false;
  s.duration_s = 3.0;
  s.noise.gaze_sensor_range_m = 10.0;  // the face is measured all the way in
  const sim::World world(s, kFace);
  const HeadKinematics kin = sim::ScenarioKinematics(s);
  const ZoomCameraModel camera = sim::ScenarioCamera(s);
  VirtualClock clock;
  SimulatedMotorDriver motors(kin, MotorLimits(), &clock);
  SimulatedZoomDriver zoom(1.0, 9.5, &clock);
  sim::SimCameraSource source(world, kin, camera, &motors, &zoom, &clock);
  SimulatedGazeSource gaze(world);
  RecordingDriver recorder(&motors);
  Engine engine(kin, camera, &source, &recorder, &gaze, &clock, EngineOptions());
  Logger::Instance().SetStderrEnabled(false);
  engine.RunStepped(&clock, s.duration_s);
  Logger::Instance().SetStderrEnabled(true);
  const auto commands = recorder.Commands();
  ASSERT_GT(commands.size(), 200u);
  double max_tilt = 0;
  for (const JointState& q : commands) {
    EXPECT_TRUE(kin.WithinLimits(q));
    max_tilt = std::max(max_tilt, q.tilt_rad);
  }
  EXPECT_GT(max_tilt, kin.Geometry().limits[1].max_rad - 0.02);  // it did drive to the limit
  bool ik_limit = false;
  for (const auto& e : engine.Events()) ik_limit |= e.name == "ik_limit";
  EXPECT_TRUE(ik_limit);
}

}  // namespace
}  // namespace ag

namespace ag {
namespace {

TEST(EngineModesTest, ARecordingReplaysToTheSameSearchResult) {
  const std::string dir = ::testing::TempDir() + "/ag_engine_recording";
  std::filesystem::remove_all(dir);
  SimRunOptions options;
  options.stop_after_searches = true;
  options.expected_searches = 1;
  SearchRecord live;
  std::uint64_t live_frames = 0;
  // ShortLookAtCup as a scenario file: the recording carries the truth it was made from.
  nlohmann::json j = nlohmann::json::parse(
      testing::ReadText(std::string(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json"));
  j["person"]["gaze"].back()["t_s"] = 0.5;
  j["duration_s"] = 8.0;
  const std::string scenario_text = j.dump(2);
  {
    const sim::Scenario scenario = sim::ParseScenario(scenario_text);
    SimSession session(scenario, kFace, options);
    RecordingWriter writer(dir);
    writer.WriteScenario(scenario_text, scenario.seed, scenario.width, scenario.height);
    session.GetEngine().SetRecorder(&writer);
    const RunReport r = session.Run();
    ASSERT_EQ(r.searches.size(), 1u);
    live = r.searches[0].record;
    live_frames = r.frames;
  }
  ReplaySession replay(dir, kFace, EngineOptions());
  while (replay.Advance(1.0 / 30.0)) {  // in pieces, as the GUI replays
  }
  const auto replayed = replay.GetEngine().Searches();
  ASSERT_EQ(replayed.size(), 1u);
  ASSERT_TRUE(replayed[0].completed);
  EXPECT_LT((replayed[0].found_point_m - live.found_point_m).norm(), 1e-9);  // the same decisions
  EXPECT_DOUBLE_EQ(replayed[0].t_found_s, live.t_found_s);
  EXPECT_EQ(replay.GetEngine().Frames(), live_frames);  // every recorded frame, once
  EXPECT_EQ(replay.Report().scenario, "look_at_cup");  // scored against the recording's scenario
}

// A camera unplugged mid-run: frames, then none, with the error a device gives.
class UnpluggedCamera : public CameraSource {
 public:
  UnpluggedCamera(CameraSource* inner, int frames) : inner_(inner), frames_(frames) {}
  std::optional<StereoFrame> Grab() override {
    if (count_++ >= frames_) {
      unplugged_ = true;
      return std::nullopt;
    }
    return inner_->Grab();
  }
  double FrameRateHz() const override { return inner_->FrameRateHz(); }
  std::string Describe() const override { return "cameras 0 and 1"; }
  std::optional<std::string> Error() const override {
    if (!unplugged_) return std::nullopt;
    return std::string("cameras 0 and 1: no frame: a camera was unplugged or failed");
  }
  bool Live() const override { return true; }

 private:
  CameraSource* inner_;
  int frames_, count_ = 0;
  std::atomic<bool> unplugged_{false};
};

TEST(EngineModesTest, ACameraUnpluggedMidRunIsNamedTheHeadHoldsAndTheRecordingKeepsItsFrames) {
  Logger::Instance().SetStderrEnabled(false);
  const std::string dir = ::testing::TempDir() + "/ag_engine_unplugged";
  std::filesystem::remove_all(dir);
  RealTimeWalk walk;
  const sim::World& world = walk.world;
  const HeadKinematics& kin = walk.kin;
  const ZoomCameraModel& camera = walk.camera;
  RealTimeClock& clock = walk.clock;
  SimulatedMotorDriver& motors = walk.motors;
  sim::SimCameraSource& sim_source = walk.sim_source;
  UnpluggedCamera source(&sim_source, 45);
  SimulatedGazeSource gaze(world);
  std::uint64_t frames = 0;
  std::vector<EngineEvent> events;
  {
    RecordingWriter writer(dir);
    Engine engine(kin, camera, &source, &motors, &gaze, &clock, EngineOptions());
    engine.SetRecorder(&writer);
    engine.Start();
    const auto guard = std::chrono::steady_clock::now() + std::chrono::minutes(2);
    const auto seen = [&](const std::string& name) {
      for (const auto& e : engine.Events())
        if (e.name == name) return true;
      return false;
    };
    // By events: the loss, then the watchdog's hold (the control loop goes on without frames).
    while (!(seen("cameras_lost") && engine.SourceEnded()) &&
           std::chrono::steady_clock::now() < guard)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const std::uint64_t ticks = engine.ControlTicks();
    while (engine.ControlTicks() < ticks + 50 && std::chrono::steady_clock::now() < guard)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    EXPECT_GE(engine.ControlTicks(), ticks + 50) << "the control loop stopped with the cameras";
    engine.Stop();
    frames = engine.Frames();
    events = engine.Events();
  }
  Logger::Instance().SetStderrEnabled(true);
  std::size_t lost = events.size(), hold = events.size();
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (events[i].name == "cameras_lost" && lost == events.size()) {
      lost = i;
      EXPECT_EQ(events[i].detail, "cameras 0 and 1: no frame: a camera was unplugged or failed");
    }
    if (events[i].name == "watchdog_hold" && lost < events.size() && hold == events.size())
      hold = i;
  }
  ASSERT_LT(lost, events.size()) << "no cameras_lost event";
  EXPECT_LT(hold, events.size()) << "the watchdog did not hold the head after the loss";
  // Everything up to the fault was recorded, and replays (every frame the vision processed).
  ASSERT_GT(frames, 0u);
  RecordingSource recorded(dir);
  std::uint64_t rows = 0;
  while (recorded.Grab()) ++rows;
  EXPECT_EQ(rows, frames);
}

}  // namespace
}  // namespace ag
