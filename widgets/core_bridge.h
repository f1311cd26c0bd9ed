// The GUI's one door to the engine: polls snapshots on QTimers (video and 3-D ~30 Hz, charts
// ~10 Hz) and turns them, the engine's new events and the core log into Qt signals. It never
// blocks a worker: the feed's functions only copy shared pointers and small vectors under the
// engine's short locks. Lives on the GUI thread; the log sink posts across threads (queued).
#pragma once

#include <QObject>
#include <QTimer>

#include <functional>
#include <memory>
#include <vector>

#include "core/pipeline/engine.h"
#include "core/pipeline/snapshot.h"
#include "core/util/logging.h"

Q_DECLARE_METATYPE(std::shared_ptr<const ag::Snapshot>)
Q_DECLARE_METATYPE(ag::BehaviourState)
Q_DECLARE_METATYPE(ag::EngineEvent)

namespace ag {

// Where snapshots come from: an engine, or a test's synthetic snapshots.
struct SnapshotFeed {
  std::function<std::shared_ptr<const Snapshot>()> latest;
  std::function<std::vector<std::shared_ptr<const Snapshot>>()> history;
  std::function<std::vector<EngineEvent>()> events;

  static SnapshotFeed FromEngine(const Engine* engine);
};

class CoreBridge : public QObject {
  Q_OBJECT

 public:
  explicit CoreBridge(QObject* parent = nullptr);
  ~CoreBridge() override;

  // Replaces the feed (a new run); an empty feed detaches. Emits reset().
  void SetFeed(SnapshotFeed feed);
  void SetVideoRateHz(double hz);
  void SetChartRateHz(double hz);
  // One poll of everything now (tests, and a step while paused).
  void PollNow();

  std::shared_ptr<const Snapshot> Latest() const { return latest_; }
  const std::vector<std::shared_ptr<const Snapshot>>& History() const { return history_; }
  const std::vector<EngineEvent>& Events() const { return events_; }

 signals:
  void reset();
  void snapshotChanged(std::shared_ptr<const ag::Snapshot> snapshot);  // a new frame (~30 Hz)
  void historyChanged();                                               // History() (~10 Hz)
  void eventLogged(const ag::EngineEvent& event);                      // every new event
  void stateChanged(ag::BehaviourState state);
  void logMessage(int level, const QString& text);  // the core log (any thread, queued)

 private:
  void PollVideo();
  void PollCharts();
  void PollEvents();

  SnapshotFeed feed_;
  QTimer video_timer_, chart_timer_;
  std::shared_ptr<const Snapshot> latest_;
  std::vector<std::shared_ptr<const Snapshot>> history_;
  std::vector<EngineEvent> events_;
  std::uint64_t last_history_frame_ = ~0ull;
  bool have_state_ = false;
  BehaviourState state_ = BehaviourState::kIdle;
  int log_sink_ = -1;
};

}  // namespace ag
