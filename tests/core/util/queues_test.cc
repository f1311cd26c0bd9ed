#include "core/util/queues.h"

#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/util/latest_value.h"
#include "tests/support/test_util.h"

namespace ag {
namespace {

TEST(OneSlotQueueTest, PushDropsTheOldestUnconsumedItem) {
  OneSlotQueue<int> q;
  EXPECT_FALSE(q.Push(1));
  EXPECT_TRUE(q.Push(2));  // 1 was never consumed
  EXPECT_TRUE(q.Push(3));
  EXPECT_EQ(q.DroppedCount(), 2u);
  EXPECT_EQ(q.TryPop(), 3);
  EXPECT_EQ(q.TryPop(), std::nullopt);
}

TEST(OneSlotQueueTest, PopBlocksUntilAProducerPushes) {
  OneSlotQueue<int> q;
  ag::testing::Barrier ready(2);
  std::optional<int> got;
  std::thread consumer([&] {
    ready.ArriveAndWait();
    got = q.Pop();
  });
  ready.ArriveAndWait();
  q.Push(42);
  consumer.join();
  EXPECT_EQ(got, 42);
}

TEST(OneSlotQueueTest, CloseWakesConsumerAndRejectsPushes) {
  OneSlotQueue<int> q;
  std::optional<int> got = 7;
  std::thread consumer([&] { got = q.Pop(); });
  q.Close();
  consumer.join();
  EXPECT_EQ(got, std::nullopt);
  EXPECT_FALSE(q.Push(1));
  EXPECT_EQ(q.TryPop(), std::nullopt);
}

TEST(FifoQueueTest, KeepsOrderAndNeverDrops) {
  FifoQueue<int> q;
  for (int i = 0; i < 100; ++i) EXPECT_TRUE(q.Push(i));
  EXPECT_EQ(q.Size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(q.Pop(), i);
  EXPECT_EQ(q.TryPop(), std::nullopt);
}

TEST(FifoQueueTest, ManyProducersDeliverEveryCommand) {
  FifoQueue<int> q;
  constexpr int kProducers = 4, kEach = 1000;
  ag::testing::Barrier go(kProducers);
  std::vector<std::thread> producers;
  for (int p = 0; p < kProducers; ++p) {
    producers.emplace_back([&, p] {
      go.ArriveAndWait();
      for (int i = 0; i < kEach; ++i) q.Push(p * kEach + i);
    });
  }
  std::vector<int> last(kProducers, -1);
  int received = 0;
  while (received < kProducers * kEach) {
    const int v = *q.Pop();
    const int p = v / kEach;
    EXPECT_GT(v, last[p]);  // each producer's commands arrive in order
    last[p] = v;
    ++received;
  }
  for (auto& t : producers) t.join();
  EXPECT_EQ(q.TryPop(), std::nullopt);
}

TEST(FifoQueueTest, CloseLetsConsumerDrainThenEnds) {
  FifoQueue<int> q;
  q.Push(1);
  q.Close();
  EXPECT_FALSE(q.Push(2));
  EXPECT_EQ(q.Pop(), 1);
  EXPECT_EQ(q.Pop(), std::nullopt);
}

TEST(LatestValueTest, ReadersSeeTheLatestImmutableValueAndVersion) {
  LatestValue<std::vector<int>> box;
  EXPECT_EQ(box.Get(), nullptr);
  EXPECT_EQ(box.Version(), 0u);
  EXPECT_EQ(box.Set(std::vector<int>{1, 2}), 1u);
  const auto first = box.Get();
  EXPECT_EQ(box.Set(std::vector<int>{3}), 2u);
  EXPECT_EQ(*first, (std::vector<int>{1, 2}));  // a reader's value is never changed under it
  EXPECT_EQ(*box.Get(), (std::vector<int>{3}));
}

TEST(LatestValueTest, WaitNewerReturnsWhenAWriterPublishes) {
  LatestValue<int> box;
  ag::testing::Barrier ready(2);
  std::thread writer([&] {
    ready.ArriveAndWait();
    box.Set(5);
  });
  ready.ArriveAndWait();
  std::uint64_t version = 0;
  // The long timeout only bounds a broken implementation; a correct one returns on Set.
  const auto value = box.WaitNewer(0, std::chrono::seconds(60), &version);
  writer.join();
  ASSERT_NE(value, nullptr);
  EXPECT_EQ(*value, 5);
  EXPECT_EQ(version, 1u);
}

}  // namespace
}  // namespace ag
