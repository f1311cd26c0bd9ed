#include "widgets/attention_plot.h"

#include <QEvent>
#include <QtCharts/QLegendMarker>

#include <algorithm>

#include "widgets/time_chart.h"

QT_CHARTS_USE_NAMESPACE

namespace ag {

constexpr double kYMax = 1.0;

AttentionPlot::AttentionPlot(QWidget* parent) : QWidget(parent) {
  left_ = new QLineSeries;
  right_ = new QLineSeries;
  threshold_ = new QLineSeries;
  left_->setColor(QColor(30, 90, 220));
  right_->setColor(QColor(220, 40, 40));
  threshold_->setPen(QPen(QColor(90, 90, 90), 1.0, Qt::DashLine));
  const TimeChart c = BuildTimeChart(this, kYMax, "%.1f", {left_, right_, threshold_});
  view_ = c.view;
  x_ = c.x;
  y_ = c.y;
  tracking_upper_ = c.band_upper;
  tracking_lower_ = c.band_lower;
  tracking_ = c.band;
  SetThreshold(threshold_value_);
  Retranslate();
}

void AttentionPlot::SetThreshold(double presence_threshold) {
  threshold_value_ = presence_threshold;
  threshold_->replace(
      QVector<QPointF>{{x_->min(), presence_threshold}, {x_->max(), presence_threshold}});
}

void AttentionPlot::ShowChart(const std::deque<ChartSample>& chart) {
  QVector<QPointF> left, right, upper, lower;
  tracking_points_ = 0;
  for (const ChartSample& c : chart) {
    if (!c.p_o_left || !c.p_o_right) continue;
    const bool tracking = c.state == BehaviourState::kTrackPerson;
    left.append(QPointF(c.t_s, std::min(*c.p_o_left, kYMax)));
    right.append(QPointF(c.t_s, std::min(*c.p_o_right, kYMax)));
    upper.append(QPointF(c.t_s, tracking ? kYMax : 0.0));
    lower.append(QPointF(c.t_s, 0.0));
    tracking_points_ += tracking;
  }
  left_->replace(left);
  right_->replace(right);
  tracking_upper_->replace(upper);
  tracking_lower_->replace(lower);
  if (!chart.empty()) x_->setRange(chart.front().t_s, std::max(chart.back().t_s, 1.0));
  SetThreshold(threshold_value_);
}

void AttentionPlot::Clear() { ShowChart({}); }

int AttentionPlot::Points() const { return left_->count(); }

void AttentionPlot::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWidget::changeEvent(event);
}

void AttentionPlot::Retranslate() {
  view_->chart()->setTitle(tr("Attention: p_o of the particle filters"));
  x_->setTitleText(tr("time (s)"));
  y_->setTitleText(tr("p_o"));
  left_->setName(tr("left"));
  right_->setName(tr("right"));
  threshold_->setName(tr("threshold"));
  tracking_->setName(tr("tracking"));
}

}  // namespace ag
