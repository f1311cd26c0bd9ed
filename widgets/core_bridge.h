// The GUI's one door to the engine: polls snapshots on QTimers (video and 3-D ~30 Hz, charts
// ~10 Hz) and turns them, the engine's new events and the core log into Qt signals. It never
// blocks a worker: the feed's functions only copy shared pointers and small vectors under the
// engine's short locks. Lives on the GUI thread; the log sink posts across threads (queued).
#pragma once

#include <QObject>
#include <QTimer>

#include <deque>
#include <functional>
#include <memory>
#include <optional>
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

// The scalars the charts plot, one per frame: kept by the bridge for much longer than the engine's
// snapshot history (which holds images), so the plots can show a whole run.
struct ChartSample {
  double t_s = 0.0;
  std::optional<double> zdf;
  double sigma_yaw_deg = 0.0, sigma_pitch_deg = 0.0;
  bool steady = false;
  BehaviourState state = BehaviourState::kIdle;
  std::optional<double> p_o_left, p_o_right;  // attention (with a skin chart)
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
  // Every frame's chart scalars seen so far, oldest first, at most ChartSpanSeconds() long.
  const std::deque<ChartSample>& Chart() const { return chart_; }
  void SetChartSpanSeconds(double s) { chart_span_s_ = s; }
  double ChartSpanSeconds() const { return chart_span_s_; }

 signals:
  void reset();
  void snapshotChanged(std::shared_ptr<const ag::Snapshot> snapshot);  // a new frame (~30 Hz)
  void historyChanged();                           // History() and Chart() (~10 Hz)
  void eventLogged(const ag::EngineEvent& event);  // every new event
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
  std::deque<ChartSample> chart_;
  double chart_span_s_ = 60.0;
  std::uint64_t last_history_frame_ = ~0ull;
  bool have_chart_frame_ = false;
  std::uint64_t last_chart_frame_ = 0;
  bool have_state_ = false;
  BehaviourState state_ = BehaviourState::kIdle;
  int log_sink_ = -1;
};

}  // namespace ag
