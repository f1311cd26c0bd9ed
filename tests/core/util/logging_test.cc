#include "core/util/logging.h"

#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace ag {
namespace {

class LoggingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Logger::Instance().SetStderrEnabled(false);
    sink_id_ = Logger::Instance().AddSink([this](const LogMessage& m) { messages_.push_back(m); });
  }
  void TearDown() override {
    Logger::Instance().RemoveSink(sink_id_);
    Logger::Instance().SetMinLevel(LogLevel::kInfo);
    Logger::Instance().SetStderrEnabled(true);
  }
  int sink_id_ = 0;
  std::vector<LogMessage> messages_;
};

TEST_F(LoggingTest, SinkReceivesFormattedMessageWithLocation) {
  AG_LOG(WARNING) << "joint " << 3 << " at limit";
  ASSERT_EQ(messages_.size(), 1u);
  EXPECT_EQ(messages_[0].level, LogLevel::kWarning);
  EXPECT_EQ(messages_[0].text, "joint 3 at limit");
  EXPECT_EQ(messages_[0].file, "logging_test.cc");
  EXPECT_GT(messages_[0].line, 0);
  EXPECT_GT(messages_[0].wall_time_s, 1.7e9);  // a real wall time (after 2023)
}

TEST_F(LoggingTest, LevelsBelowTheMinimumAreDroppedAndNotEvaluated) {
  Logger::Instance().SetMinLevel(LogLevel::kWarning);
  int evaluated = 0;
  auto side_effect = [&] { return ++evaluated; };
  AG_LOG(INFO) << side_effect();
  AG_LOG(DEBUG) << side_effect();
  AG_LOG(ERROR) << side_effect();
  ASSERT_EQ(messages_.size(), 1u);
  EXPECT_EQ(messages_[0].level, LogLevel::kError);
  EXPECT_EQ(evaluated, 1);
}

TEST_F(LoggingTest, RemovedSinkGetsNothing) {
  Logger::Instance().RemoveSink(sink_id_);
  AG_LOG(ERROR) << "gone";
  EXPECT_TRUE(messages_.empty());
  sink_id_ = Logger::Instance().AddSink([this](const LogMessage& m) { messages_.push_back(m); });
}

TEST_F(LoggingTest, ConcurrentLoggingDeliversEveryMessageWhole) {
  constexpr int kThreads = 4, kPerThread = 200;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([t] {
      for (int i = 0; i < kPerThread; ++i) AG_LOG(INFO) << "thread " << t << " message " << i;
    });
  }
  for (auto& th : threads) th.join();
  ASSERT_EQ(messages_.size(), static_cast<std::size_t>(kThreads * kPerThread));
  for (const auto& m : messages_) EXPECT_EQ(m.text.rfind("thread ", 0), 0u);
}

TEST(LogLevelNameTest, NamesAllLevels) {
  EXPECT_STREQ(LogLevelName(LogLevel::kDebug), "DEBUG");
  EXPECT_STREQ(LogLevelName(LogLevel::kError), "ERROR");
}

}  // namespace
}  // namespace ag
