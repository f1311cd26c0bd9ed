#include "core/util/worker.h"

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "core/util/check.h"
#include "core/util/logging.h"
#include "tests/support/test_util.h"

namespace ag {
namespace {

using ag::testing::Barrier;

// Counts loop iterations; meets the test at a barrier after its first iteration so the test knows
// the thread is inside Run() without sleeping.
class CountingWorker : public Worker {
 public:
  explicit CountingWorker(Barrier* started) : Worker("counting"), started_(started) {}
  ~CountingWorker() override {
    Stop();
    Wait();
  }
  std::atomic<long> iterations{0};

 protected:
  void Run() override {
    bool announced = false;
    while (!IsStopped()) {
      BlockIfPaused();
      ++iterations;
      if (!announced) {
        announced = true;
        started_->ArriveAndWait();
      }
    }
  }

 private:
  Barrier* started_;
};

class ThrowingWorker : public Worker {
 public:
  ThrowingWorker() : Worker("throwing") {}
  ~ThrowingWorker() override {
    Stop();
    Wait();
  }

 protected:
  void Run() override { throw std::runtime_error("camera unplugged"); }
};

TEST(WorkerTest, RunsUntilStoppedAndFinishesCleanly) {
  Barrier started(2);
  CountingWorker worker(&started);
  EXPECT_EQ(worker.GetState(), Worker::State::kIdle);
  worker.Start();
  started.ArriveAndWait();
  EXPECT_TRUE(worker.IsRunning());
  worker.Stop();
  worker.Wait();
  EXPECT_EQ(worker.GetState(), Worker::State::kFinished);
  EXPECT_GE(worker.iterations.load(), 1);
  EXPECT_FALSE(worker.Error().has_value());
}

TEST(WorkerTest, StartingTwiceIsAnError) {
  Barrier started(2);
  CountingWorker worker(&started);
  worker.Start();
  started.ArriveAndWait();
  EXPECT_THROW(worker.Start(), CheckError);
}

TEST(WorkerTest, PausedWorkerMakesNoProgressUntilResumed) {
  Barrier started(2);
  CountingWorker worker(&started);
  worker.Start();
  started.ArriveAndWait();
  worker.Pause();
  EXPECT_EQ(worker.GetState(), Worker::State::kPaused);
  // The loop can finish at most the iteration it was in; after that it blocks in BlockIfPaused.
  // Wait for that event (polling counted it before, and a descheduled thread beat it).
  while (!worker.HeldInPause()) std::this_thread::yield();
  const long paused_count = worker.iterations.load();
  for (int i = 0; i < 1000000; ++i) ASSERT_EQ(worker.iterations.load(), paused_count);
  worker.Resume();
  EXPECT_EQ(worker.GetState(), Worker::State::kRunning);
  while (worker.iterations.load() == paused_count) {
  }
  EXPECT_GT(worker.iterations.load(), paused_count);
}

TEST(WorkerTest, StopWakesAPausedWorker) {
  Barrier started(2);
  CountingWorker worker(&started);
  worker.Start();
  started.ArriveAndWait();
  worker.Pause();
  worker.Stop();
  worker.Wait();  // would hang if Stop did not wake the paused loop
  EXPECT_EQ(worker.GetState(), Worker::State::kFinished);
}

TEST(WorkerTest, ExceptionInRunIsReportedNotFatal) {
  Logger::Instance().SetStderrEnabled(false);
  ThrowingWorker worker;
  std::string reported;
  worker.SetErrorCallback([&](const std::string& message) { reported = message; });
  worker.Start();
  worker.Wait();
  Logger::Instance().SetStderrEnabled(true);
  EXPECT_EQ(worker.GetState(), Worker::State::kFailed);
  ASSERT_TRUE(worker.Error().has_value());
  EXPECT_EQ(*worker.Error(), "camera unplugged");
  EXPECT_EQ(reported, "camera unplugged");
}

TEST(WorkerTest, WaitWithoutStartReturns) {
  ThrowingWorker worker;
  worker.Wait();
  EXPECT_EQ(worker.GetState(), Worker::State::kIdle);
}

}  // namespace
}  // namespace ag
