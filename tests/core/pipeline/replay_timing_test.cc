// A recording whose frames came at irregular times (a live session: the vision is slower than the
// cameras) replays each frame at its own recorded time, in order, between the control ticks; its
// report is unscored. Checked by the order of events (the clock and the tick count at each
// frame), not by wall-clock time.
#include <chrono>
#include <filesystem>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/control/held_motor_driver.h"
#include "core/pipeline/camera_session.h"
#include "core/pipeline/engine.h"
#include "core/pipeline/replay_session.h"
#include "core/pipeline/session_runner.h"
#include "core/sensors/recording.h"
#include "core/util/check.h"
#include "core/util/logging.h"

namespace ag {
namespace {

const std::string kFace = std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png";

// Frame numbers with gaps (the vision dropped frames) and irregular times, as a live session
// writes them. The old replay refused these (a gap beyond 1.5 median periods).
const std::vector<std::uint64_t> kFrames = {3, 5, 9, 20, 21, 40};
const std::vector<double> kTimes = {0.2, 0.33, 0.5, 0.87, 0.91, 1.64};

StereoFrame LiveFrame(std::size_t i) {
  StereoFrame f;
  f.index = kFrames[i];
  f.t_s = kTimes[i];
  // The default camera model's size: a recording without scenario.json replays with it.
  f.left = cv::Mat(240, 320, CV_8UC3, cv::Scalar(40 + 10 * i, 60, 80));
  f.right = cv::Mat(240, 320, CV_8UC3, cv::Scalar(80, 60 + 10 * i, 40));
  f.joints = {0.01 * i, -0.1, -0.05, 0.05};
  return f;
}

std::string WriteLiveRecording(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/ag_replay_timing_" + name;
  std::filesystem::remove_all(dir);
  RecordingWriter writer(dir);
  for (std::size_t i = 0; i < kFrames.size(); ++i) writer.WriteFrame(LiveFrame(i), {"Attend"});
  return dir;
}

// The control ticks that must run before a frame at t_s: those strictly before it (on a tie the
// frame goes first).
std::uint64_t TicksBefore(double t_s, double rate_hz) {
  std::uint64_t n = 0;
  while (n / rate_hz < t_s - 1e-12) ++n;
  return n;
}

struct Processed {
  std::uint64_t index;
  double t_s, clock_s;
  std::uint64_t ticks;
};

TEST(ReplayTimingTest, EachFrameOfAnIrregularRecordingAtItsOwnTime) {
  const std::string dir = WriteLiveRecording("irregular");
  ReplaySession replay(dir, kFace, EngineOptions());
  std::vector<Processed> seen;
  Engine& engine = replay.GetEngine();
  engine.SetFrameCallback([&](const StereoFrame& f, const Snapshot&) {
    seen.push_back({f.index, f.t_s, replay.NowSeconds(), engine.ControlTicks()});
  });
  while (replay.Advance(0.05)) {  // in pieces, as the GUI replays
  }
  ASSERT_EQ(seen.size(), kFrames.size());  // every recorded frame, once
  const double rate = EngineOptions().control_rate_hz;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(seen[i].index, kFrames[i]);
    EXPECT_DOUBLE_EQ(seen[i].t_s, kTimes[i]);
    EXPECT_NEAR(seen[i].clock_s, kTimes[i], 1e-9);           // the virtual clock counts whole ns
    // Between the right control ticks, counted from the first frame's time (where the replay
    // starts: a recording may begin during a run).
    EXPECT_EQ(seen[i].ticks, TicksBefore(kTimes[i], rate) - TicksBefore(kTimes[0], rate));
  }
  // The recording ends one median period (0.17 s) after its last frame.
  EXPECT_NEAR(replay.DurationSeconds(), 1.64 + 0.17, 1e-9);
  const RunReport r = replay.Report();
  EXPECT_EQ(r.frames, kFrames.size());
  EXPECT_NEAR(r.sim_s, replay.DurationSeconds(), 1e-9);
  // No scenario.json: no ground truth, so the report is unscored (null, not a 0 success rate).
  EXPECT_FALSE(r.scored);
  const std::string json = ReportToJson(r);
  EXPECT_NE(json.find("\"scored\": false"), std::string::npos) << json;
  EXPECT_NE(json.find("\"success_rate\": null"), std::string::npos) << json;
}

TEST(ReplayTimingTest, OneRunAndARunInPiecesProcessTheSameFrameTimes) {
  const std::string dir = WriteLiveRecording("pieces");
  std::vector<double> times[2];
  for (int pieces = 0; pieces < 2; ++pieces) {
    ReplaySession replay(dir, kFace, EngineOptions());
    replay.GetEngine().SetFrameCallback(
        [&](const StereoFrame&, const Snapshot&) { times[pieces].push_back(replay.NowSeconds()); });
    if (pieces) {
      while (replay.Advance(0.013)) {
      }
    } else {
      replay.Run();
    }
  }
  ASSERT_EQ(times[0].size(), kTimes.size());
  EXPECT_EQ(times[0], times[1]);
}

TEST(ReplayTimingTest, ARunnerStepIsOneFrameWhateverTheGap) {
  // The GUI's single step: exactly one frame, across the 0.37 s and 0.73 s gaps too (a step of
  // one median period, 0.17 s, would show nothing there, or two frames where they come closer).
  const std::string dir = WriteLiveRecording("runner");
  ReplaySession replay(dir, kFace, EngineOptions());
  SessionRunner runner(&replay, 0.0);
  for (std::size_t i = 0; i < kTimes.size(); ++i) {
    SCOPED_TRACE(i);
    runner.Step();
    ASSERT_TRUE(runner.WaitUntilIdle(30.0));
    EXPECT_EQ(replay.GetEngine().Frames(), i + 1);
    ASSERT_TRUE(replay.GetEngine().Latest());
    EXPECT_DOUBLE_EQ(replay.GetEngine().Latest()->t_s, kTimes[i]);
    EXPECT_EQ(runner.GetMode(), SessionRunner::Mode::kPaused);
  }
  runner.Step();  // past the last frame: the run ends
  ASSERT_TRUE(runner.WaitUntilIdle(30.0));
  EXPECT_EQ(runner.GetMode(), SessionRunner::Mode::kEnded);
  EXPECT_EQ(replay.GetEngine().Frames(), kTimes.size());
}

TEST(ReplayTimingTest, ALiveSessionStampsNoFrameBeforeTimeZero) {
  // A frame is stamped at its grab less the cameras' latency: a grab in the clock's first
  // latency_s (the session's devices opened quickly) was stamped before 0, and its recording
  // could not be replayed (times 0 to 1e7 s).
  OpenCvStereoSpec spec;
  spec.kind = OpenCvStereoSpec::Kind::kTwoFiles;
  spec.left_file = spec.right_file = std::string(AG_TEST_DATA_DIR) + "/video/vtest_384x288.avi";
  spec.exposure_latency_s = 0.5;  // longer than opening a video file takes
  LiveDevices devices;
  devices.gaze_source = "none";
  CameraSession session(spec, "", EngineOptions(), devices);
  session.StartLive();
  // By events, not by time: the first frame processed (a guard for a hung camera).
  const auto guard = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (session.GetEngine().Frames() == 0 && std::chrono::steady_clock::now() < guard)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  session.StopLive();
  ASSERT_GT(session.GetEngine().Frames(), 0u) << session.SourceError().value_or("");
  const auto history = session.GetEngine().History();
  ASSERT_FALSE(history.empty());
  EXPECT_GE(history.front()->t_s, 0.0);
}

// A source that says when each frame comes: `times`, then the end a period later.
class TimedSource : public CameraSource {
 public:
  explicit TimedSource(std::vector<double> times) : times_(std::move(times)) {}
  std::optional<StereoFrame> Grab() override {
    if (next_ >= times_.size()) return std::nullopt;
    StereoFrame f = LiveFrame(0);
    f.index = next_;
    f.t_s = times_[next_++];
    return f;
  }
  std::optional<double> NextFrameTime() const override {
    return next_ < times_.size() ? times_[next_] : times_.back() + 0.1;
  }
  double FrameRateHz() const override { return 10.0; }
  std::string Describe() const override { return "timed"; }

 private:
  std::vector<double> times_;
  std::size_t next_ = 0;
};

TEST(ReplayTimingTest, FrameTimesThatDoNotIncreaseAreRefused) {
  Logger::Instance().SetStderrEnabled(false);
  TimedSource source({0.1, 0.3, 0.3});
  HeldMotorDriver motors;
  RecordedGazeSource gaze({});
  VirtualClock clock;
  Engine engine(HeadKinematics(), DefaultZoomCamera(), &source, &motors, &gaze, &clock,
                EngineOptions());
  try {
    engine.RunStepped(&clock, 10.0);
    ADD_FAILURE() << "a repeated frame time was accepted";
  } catch (const CheckError& e) {
    EXPECT_NE(std::string(e.what()).find("timed: a frame at 0.3 s"), std::string::npos) << e.what();
  }
  EXPECT_EQ(engine.Frames(), 2u);  // the two frames before it ran
  Logger::Instance().SetStderrEnabled(true);
}

}  // namespace
}  // namespace ag
