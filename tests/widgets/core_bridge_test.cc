// The CoreBridge turns a feed of snapshots and events into signals: one per new frame, a state
// change only when the state changes, every new event once, and the core log across threads.
#include <QSignalSpy>

#include <thread>

#include "tests/widgets/qtest_support.h"
#include "widgets/core_bridge.h"

namespace ag {

class CoreBridgeTest : public QObject {
  Q_OBJECT

 private slots:
  void EmitsOncePerNewSnapshotAndOnStateChanges() {
    std::shared_ptr<const Snapshot> latest;
    std::vector<std::shared_ptr<const Snapshot>> history;
    std::vector<EngineEvent> events;
    SnapshotFeed feed;
    feed.latest = [&] { return latest; };
    feed.history = [&] { return history; };
    feed.events = [&] { return events; };
    CoreBridge bridge;
    QSignalSpy frames(&bridge, &CoreBridge::snapshotChanged);
    QSignalSpy states(&bridge, &CoreBridge::stateChanged);
    QSignalSpy logged(&bridge, &CoreBridge::eventLogged);
    QSignalSpy charts(&bridge, &CoreBridge::historyChanged);
    bridge.SetFeed(feed);
    bridge.PollNow();
    QCOMPARE(frames.count(), 0);  // nothing published yet
    latest = testing::MakeSnapshot(1, 0.0, BehaviourState::kTrackHead, 0.3);
    history.push_back(latest);
    events.push_back({0.0, "state:TrackHead", ""});
    bridge.PollNow();
    bridge.PollNow();  // the same snapshot again: no second signal
    QCOMPARE(frames.count(), 1);
    QCOMPARE(states.count(), 1);
    QCOMPARE(logged.count(), 1);
    QCOMPARE(charts.count(), 1);
    latest = testing::MakeSnapshot(2, 1.0 / 30, BehaviourState::kTrackHead, 0.31);
    history.push_back(latest);
    bridge.PollNow();
    QCOMPARE(frames.count(), 2);
    QCOMPARE(states.count(), 1);  // the state did not change
    latest = testing::MakeSnapshot(3, 2.0 / 30, BehaviourState::kWaitSteadyGaze, 0.32);
    history.push_back(latest);
    events.push_back({2.0 / 30, "state:WaitSteadyGaze", ""});
    events.push_back({2.0 / 30, "steady_gaze_on", ""});
    bridge.PollNow();
    QCOMPARE(states.count(), 2);
    QCOMPARE(qvariant_cast<BehaviourState>(states.last().at(0)), BehaviourState::kWaitSteadyGaze);
    QCOMPARE(logged.count(), 3);
    QCOMPARE(bridge.History().size(), std::size_t(3));
  }

  void ChartKeepsMoreThanTheEngineHistory() {
    std::vector<std::shared_ptr<const Snapshot>> history;  // the engine keeps the last 3
    std::uint64_t frame = 0;
    SnapshotFeed feed;
    feed.latest = [&] { return history.empty() ? nullptr : history.back(); };
    feed.history = [&] { return history; };
    feed.events = [] { return std::vector<EngineEvent>{}; };
    CoreBridge bridge;
    bridge.SetChartSpanSeconds(1.0);
    bridge.SetFeed(feed);
    for (int poll = 0; poll < 20; ++poll) {
      for (int k = 0; k < 2; ++k) {  // two new frames between polls
        ++frame;
        history.push_back(testing::MakeSnapshot(frame, frame / 30.0, BehaviourState::kTrackHead,
                                                0.01 * frame));
        if (history.size() > 3) history.erase(history.begin());
      }
      bridge.PollNow();
    }
    // Every frame once, in order, none twice; trimmed to the 1 s span (31 samples at 30 Hz).
    const auto& chart = bridge.Chart();
    QCOMPARE(static_cast<int>(chart.size()), 31);
    for (std::size_t i = 1; i < chart.size(); ++i)
      QVERIFY(std::abs(chart[i].t_s - chart[i - 1].t_s - 1.0 / 30) < 1e-9);
    QVERIFY(std::abs(chart.back().t_s - 40.0 / 30) < 1e-9);
  }

  void TimersPollWithoutBeingAsked() {
    auto snap = testing::MakeSnapshot(7, 0.2, BehaviourState::kIdle, std::nullopt);
    SnapshotFeed feed;
    feed.latest = [&] { return std::shared_ptr<const Snapshot>(snap); };
    feed.history = [&] { return std::vector<std::shared_ptr<const Snapshot>>{snap}; };
    feed.events = [] { return std::vector<EngineEvent>{}; };
    CoreBridge bridge;
    QSignalSpy frames(&bridge, &CoreBridge::snapshotChanged);
    QSignalSpy charts(&bridge, &CoreBridge::historyChanged);
    bridge.SetFeed(feed);
    QVERIFY(frames.wait(2000));  // the 30 Hz timer
    QTRY_COMPARE_WITH_TIMEOUT(charts.count(), 1, 30000);  // a guard, not a bound  // the 10 Hz timer
  }

  void LogMessagesFromAnotherThreadArriveQueued() {
    CoreBridge bridge;
    QSignalSpy log(&bridge, &CoreBridge::logMessage);
    Logger::Instance().SetStderrEnabled(false);
    std::thread([] { AG_LOG(WARNING) << "from a worker"; }).join();
    QCOMPARE(log.count(), 0);  // queued: not delivered on the worker thread
    QTRY_COMPARE_WITH_TIMEOUT(log.count(), 1, 30000);  // a guard, not a bound
    QCOMPARE(log.at(0).at(0).toInt(), static_cast<int>(LogLevel::kWarning));
    QVERIFY(log.at(0).at(1).toString().contains("from a worker"));
    Logger::Instance().SetStderrEnabled(true);
  }

  void AnEmptyFeedDetaches() {
    CoreBridge bridge;
    QSignalSpy reset(&bridge, &CoreBridge::reset);
    bridge.SetFeed(SnapshotFeed());
    bridge.PollNow();  // must not call an empty function
    QCOMPARE(reset.count(), 1);
    QVERIFY(!bridge.Latest());
  }
};

}  // namespace ag

AG_QTEST_MAIN(ag::CoreBridgeTest)
#include "core_bridge_test.moc"
