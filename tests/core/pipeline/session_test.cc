// Sessions advanced in pieces give the same run as one call; the runner plays, pauses, steps and
// ends a stepped session and reports a failing one.
#include <thread>

#include <gtest/gtest.h>

#include "core/pipeline/session_runner.h"
#include "core/pipeline/sim_session.h"

namespace ag {
namespace {

const std::string kFace = std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png";

sim::Scenario ShortLookAtCup(double duration_s) {
  sim::Scenario s = sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/look_at_cup.json");
  s.person.gaze.back().t_s = 0.5;  // look at the cup from 0.5 s: steady at ~3.5 s, found by ~4.5 s
  s.duration_s = duration_s;
  return s;
}

TEST(SessionTest, AdvancingFrameByFrameEqualsOneRun) {
  SimSession whole(ShortLookAtCup(6.0), kFace, SimRunOptions());
  const RunReport one = whole.Run();
  SimSession pieces(ShortLookAtCup(6.0), kFace, SimRunOptions());
  int calls = 0;
  while (pieces.Advance(1.0 / 30.0)) ++calls;
  EXPECT_FALSE(pieces.Advance(1.0 / 30.0));  // ended: nothing more happens
  const RunReport split = pieces.Report();
  EXPECT_GE(calls, 170);  // ~180 frames in 6 s at 30 Hz
  EXPECT_EQ(split.frames, one.frames);
  ASSERT_EQ(one.searches.size(), 1u);
  ASSERT_EQ(split.searches.size(), 1u);
  EXPECT_TRUE(one.searches[0].record.completed);
  // Bit-identical decisions: the same ticks and frames in the same order.
  EXPECT_EQ(split.searches[0].record.found_point_m, one.searches[0].record.found_point_m);
  EXPECT_DOUBLE_EQ(split.searches[0].record.t_found_s, one.searches[0].record.t_found_s);
  EXPECT_EQ(split.events.size(), one.events.size());
}

TEST(SessionTest, RunnerStepsExactlyOneFrameAndPausesThere) {
  SimSession session(ShortLookAtCup(2.0), kFace, SimRunOptions());
  SessionRunner runner(&session, 0.0);
  EXPECT_EQ(runner.GetMode(), SessionRunner::Mode::kPaused);
  for (int i = 0; i < 3; ++i) runner.Step();
  ASSERT_TRUE(runner.WaitUntilIdle(30.0));
  EXPECT_EQ(session.GetEngine().Frames(), 3u);
  EXPECT_EQ(runner.GetMode(), SessionRunner::Mode::kPaused);
}

TEST(SessionTest, RunnerPlaysToTheEndAsFastAsPossibleAtSpeedZero) {
  SimSession session(ShortLookAtCup(1.0), kFace, SimRunOptions());
  SessionRunner runner(&session, 0.0);
  runner.Play();
  ASSERT_TRUE(runner.WaitUntilIdle(60.0));
  EXPECT_EQ(runner.GetMode(), SessionRunner::Mode::kEnded);
  EXPECT_EQ(session.GetEngine().Frames(), 30u);  // frames at 0, 1/30, ..., 29/30 s
  runner.Play();  // an ended run stays ended
  EXPECT_EQ(runner.GetMode(), SessionRunner::Mode::kEnded);
}

TEST(SessionTest, RunnerPausesAPlayingRunBetweenFrames) {
  SimSession session(ShortLookAtCup(20.0), kFace, SimRunOptions());
  SessionRunner runner(&session, 1.0);  // real time: 20 s would be far longer than this test
  runner.Play();
  while (session.GetEngine().Frames() < 2) std::this_thread::yield();
  runner.Pause();
  ASSERT_TRUE(runner.WaitUntilIdle(30.0));
  const auto frames = session.GetEngine().Frames();
  EXPECT_EQ(runner.GetMode(), SessionRunner::Mode::kPaused);
  runner.Step();
  ASSERT_TRUE(runner.WaitUntilIdle(30.0));
  EXPECT_EQ(session.GetEngine().Frames(), frames + 1);  // nothing ran while paused but the step
}

// A session whose engine throws: the runner reports the message and stops.
class FailingSession : public Session {
 public:
  explicit FailingSession(SimSession* inner) : inner_(inner) {}
  Engine& GetEngine() override { return inner_->GetEngine(); }
  std::string Describe() const override { return "failing"; }
  bool Stepped() const override { return true; }
  bool Advance(double) override { throw std::runtime_error("camera unplugged"); }
  double NowSeconds() const override { return 0.0; }
  double FrameRateHz() const override { return 30.0; }
  const HeadKinematics& Kinematics() const override { return inner_->Kinematics(); }
  const StereoZoomCamera& Cameras() const override { return inner_->Cameras(); }

 private:
  SimSession* inner_;
};

TEST(SessionTest, RunnerReportsAFailure) {
  SimSession inner(ShortLookAtCup(1.0), kFace, SimRunOptions());
  FailingSession failing(&inner);
  SessionRunner runner(&failing, 0.0);
  runner.Play();
  ASSERT_TRUE(runner.WaitUntilIdle(10.0));
  EXPECT_EQ(runner.GetMode(), SessionRunner::Mode::kFailed);
  EXPECT_EQ(runner.Error(), "camera unplugged");
}

TEST(SessionTest, ManualTargetSuspendsTheBehaviourAndHoldsTheHead) {
  SimSession session(ShortLookAtCup(6.0), kFace, SimRunOptions());
  JointState target = session.HomeJoints();
  target.pan_rad += 0.2;
  session.GetEngine().SetManualTarget(target);
  while (session.Advance(1.0 / 30.0)) {
  }
  const RunReport r = session.Report();
  EXPECT_TRUE(r.searches.empty());  // the behaviour never ran
  const JointState at = session.Motors().Read().position;
  EXPECT_NEAR(at.pan_rad, target.pan_rad, 1e-3);  // encoder resolution and settle
}

TEST(SessionTest, InterruptEndsALongStep) {
  // A step of a whole scenario (a replay whose frame period was huge made one step last for
  // ever): interrupted from another thread, it returns at its next tick or frame. The runner's
  // destructor does this, so closing a run never waits for the rest of a step.
  SimSession session(ShortLookAtCup(20.0), kFace, SimRunOptions());
  std::thread stepping([&] { session.Advance(20.0); });
  while (session.GetEngine().Frames() < 3) std::this_thread::yield();
  session.GetEngine().InterruptStepped();
  stepping.join();
  const auto frames = session.GetEngine().Frames();
  EXPECT_LT(frames, 600u);  // it stopped part-way: 20 s would be 600 frames
  session.Advance(1.0);     // and stays stopped
  EXPECT_EQ(session.GetEngine().Frames(), frames);
}

}  // namespace
}  // namespace ag
