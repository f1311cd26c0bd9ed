#include "core/util/clock.h"

#include <thread>

#include <gtest/gtest.h>

#include "core/util/check.h"
#include "tests/support/test_util.h"

namespace ag {
namespace {

TEST(VirtualClockTest, StartsAtItsEpochAndStepsExactly) {
  VirtualClock clock;
  EXPECT_EQ(clock.NowSeconds(), 0.0);
  for (int i = 0; i < 1000; ++i) clock.Advance(0.001);
  EXPECT_DOUBLE_EQ(clock.NowSeconds(), 1.0);  // nanosecond ticks: no drift over 1000 steps
  clock.AdvanceTo(0.5);                       // never backwards
  EXPECT_DOUBLE_EQ(clock.NowSeconds(), 1.0);
  EXPECT_THROW(clock.Advance(-0.1), CheckError);
}

TEST(VirtualClockTest, SleepUntilReturnsAtOnceForThePast) {
  VirtualClock clock(2.0);
  clock.SleepUntil(1.5);
  EXPECT_DOUBLE_EQ(clock.NowSeconds(), 2.0);
}

TEST(VirtualClockTest, SleeperWakesOnlyWhenTimeReachesItsDeadline) {
  VirtualClock clock;
  ag::testing::Barrier ready(2);
  std::atomic<bool> woke{false};
  std::thread sleeper([&] {
    ready.ArriveAndWait();
    clock.SleepUntil(0.1);
    woke = true;
  });
  ready.ArriveAndWait();
  clock.Advance(0.05);
  // The sleeper cannot have woken: the deadline is not reached (no timing involved).
  EXPECT_FALSE(woke.load());
  clock.Advance(0.05);
  sleeper.join();
  EXPECT_TRUE(woke.load());
}

TEST(VirtualClockTest, InterruptReleasesSleepers) {
  VirtualClock clock;
  std::thread sleeper([&] { clock.SleepUntil(1e6); });
  clock.Interrupt();
  sleeper.join();
  EXPECT_EQ(clock.NowSeconds(), 0.0);
}

TEST(RealTimeClockTest, IsMonotonicAndSleepUntilReachesTheDeadline) {
  RealTimeClock clock;
  const double t0 = clock.NowSeconds();
  EXPECT_GE(t0, 0.0);
  clock.SleepUntil(t0 + 0.002);
  EXPECT_GE(clock.NowSeconds(), t0 + 0.002);
}

}  // namespace
}  // namespace ag
