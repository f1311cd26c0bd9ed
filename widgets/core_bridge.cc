#include "widgets/core_bridge.h"

#include <QMetaObject>
#include <QPointer>

namespace ag {

SnapshotFeed SnapshotFeed::FromEngine(const Engine* engine) {
  SnapshotFeed f;
  f.latest = [engine] { return engine->Latest(); };
  f.history = [engine] { return engine->History(); };
  f.events = [engine] { return engine->Events(); };
  return f;
}

CoreBridge::CoreBridge(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<const Snapshot>>();
  qRegisterMetaType<BehaviourState>();
  qRegisterMetaType<EngineEvent>();
  connect(&video_timer_, &QTimer::timeout, this, [this] {
    PollVideo();
    PollEvents();
  });
  connect(&chart_timer_, &QTimer::timeout, this, [this] { PollCharts(); });
  SetVideoRateHz(30.0);
  SetChartRateHz(10.0);
  // The core log arrives on any thread; hop to this object's thread through the event loop.
  QPointer<CoreBridge> self(this);
  log_sink_ = Logger::Instance().AddSink([self](const LogMessage& m) {
    const int level = static_cast<int>(m.level);
    const QString text = QString::fromStdString(m.text);
    QObject* target = self.data();
    if (!target) return;
    QMetaObject::invokeMethod(
        target,
        [self, level, text] {
          if (self) emit self->logMessage(level, text);
        },
        Qt::QueuedConnection);
  });
}

CoreBridge::~CoreBridge() { Logger::Instance().RemoveSink(log_sink_); }

void CoreBridge::SetFeed(SnapshotFeed feed) {
  feed_ = std::move(feed);
  latest_.reset();
  history_.clear();
  events_.clear();
  chart_.clear();
  have_chart_frame_ = false;
  last_history_frame_ = ~0ull;
  have_state_ = false;
  emit reset();
  if (feed_.latest) {
    video_timer_.start();
    chart_timer_.start();
  } else {
    video_timer_.stop();
    chart_timer_.stop();
  }
}

void CoreBridge::SetVideoRateHz(double hz) {
  video_timer_.setInterval(static_cast<int>(1000.0 / std::max(1.0, hz)));
}

void CoreBridge::SetChartRateHz(double hz) {
  chart_timer_.setInterval(static_cast<int>(1000.0 / std::max(0.5, hz)));
}

void CoreBridge::PollNow() {
  PollVideo();
  PollEvents();
  PollCharts();
}

void CoreBridge::PollVideo() {
  if (!feed_.latest) return;
  std::shared_ptr<const Snapshot> s = feed_.latest();
  if (!s || s == latest_) return;
  latest_ = std::move(s);
  if (!have_state_ || latest_->state != state_) {
    have_state_ = true;
    state_ = latest_->state;
    emit stateChanged(state_);
  }
  emit snapshotChanged(latest_);
}

void CoreBridge::PollCharts() {
  if (!feed_.history) return;
  std::vector<std::shared_ptr<const Snapshot>> h = feed_.history();
  const std::uint64_t newest = h.empty() ? ~0ull : h.back()->frame;
  if (newest == last_history_frame_ && h.size() == history_.size()) return;
  last_history_frame_ = newest;
  history_ = std::move(h);
  for (const auto& s : history_) {
    if (have_chart_frame_ && s->frame <= last_chart_frame_) continue;
    have_chart_frame_ = true;
    last_chart_frame_ = s->frame;
    ChartSample c{s->t_s,          s->zdf,   s->sigma.sigma_yaw_deg, s->sigma.sigma_pitch_deg,
                  s->sigma.steady, s->state, std::nullopt,           std::nullopt};
    if (s->person) {
      c.p_o_left = s->person->left.p_o;
      c.p_o_right = s->person->right.p_o;
    }
    chart_.push_back(c);
  }
  while (!chart_.empty() && chart_.back().t_s - chart_.front().t_s > chart_span_s_)
    chart_.pop_front();
  emit historyChanged();
}

void CoreBridge::PollEvents() {
  if (!feed_.events) return;
  std::vector<EngineEvent> all = feed_.events();
  for (std::size_t i = events_.size(); i < all.size(); ++i) emit eventLogged(all[i]);
  events_ = std::move(all);
}

}  // namespace ag
