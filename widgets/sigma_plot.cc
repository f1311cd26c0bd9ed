#include "widgets/sigma_plot.h"

#include <QEvent>
#include <QtCharts/QLegendMarker>

#include <algorithm>

#include "widgets/time_chart.h"

QT_CHARTS_USE_NAMESPACE

namespace ag {

constexpr double kYMaxDeg = 20.0;

SigmaPlot::SigmaPlot(QWidget* parent) : QWidget(parent) {
  yaw_ = new QLineSeries;
  pitch_ = new QLineSeries;
  yaw_limit_ = new QLineSeries;
  pitch_limit_ = new QLineSeries;
  yaw_->setColor(QColor(30, 90, 220));
  pitch_->setColor(QColor(230, 120, 20));
  yaw_limit_->setPen(QPen(QColor(30, 90, 220), 1.0, Qt::DashLine));
  pitch_limit_->setPen(QPen(QColor(230, 120, 20), 1.0, Qt::DotLine));
  const TimeChart c =
      BuildTimeChart(this, kYMaxDeg, "%.0f", {yaw_, pitch_, yaw_limit_, pitch_limit_});
  view_ = c.view;
  x_ = c.x;
  y_ = c.y;
  steady_upper_ = c.band_upper;
  steady_lower_ = c.band_lower;
  steady_ = c.band;
  SetThresholds(options_);
  Retranslate();
}

void SigmaPlot::SetThresholds(const SteadyGazeOptions& options) {
  options_ = options;
  const double t0 = x_->min(), t1 = x_->max();
  yaw_limit_->replace(
      QVector<QPointF>{{t0, options.yaw_threshold_deg}, {t1, options.yaw_threshold_deg}});
  pitch_limit_->replace(
      QVector<QPointF>{{t0, options.pitch_threshold_deg}, {t1, options.pitch_threshold_deg}});
}

void SigmaPlot::ShowChart(const std::deque<ChartSample>& chart) {
  QVector<QPointF> yaw, pitch, upper, lower;
  steady_points_ = 0;
  for (const ChartSample& c : chart) {
    const double t = c.t_s;
    yaw.append(QPointF(t, std::min(c.sigma_yaw_deg, kYMaxDeg)));
    pitch.append(QPointF(t, std::min(c.sigma_pitch_deg, kYMaxDeg)));
    upper.append(QPointF(t, c.steady ? kYMaxDeg : 0.0));
    lower.append(QPointF(t, 0.0));
    steady_points_ += c.steady;
  }
  yaw_->replace(yaw);
  pitch_->replace(pitch);
  steady_upper_->replace(upper);
  steady_lower_->replace(lower);
  if (!chart.empty()) x_->setRange(chart.front().t_s, std::max(chart.back().t_s, 1.0));
  SetThresholds(options_);
}

void SigmaPlot::Clear() { ShowChart({}); }

int SigmaPlot::Points() const { return yaw_->count(); }

void SigmaPlot::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWidget::changeEvent(event);
}

void SigmaPlot::Retranslate() {
  view_->chart()->setTitle(tr("Steady gaze: running standard deviations"));
  x_->setTitleText(tr("time (s)"));
  y_->setTitleText(tr("sigma (deg)"));
  yaw_->setName(tr("sigma yaw"));
  pitch_->setName(tr("sigma pitch"));
  // The thresholds are drawn in their series' colours; the legend keeps to the three curves.
  for (QLineSeries* limit : {yaw_limit_, pitch_limit_})
    for (QLegendMarker* m : view_->chart()->legend()->markers(limit)) m->setVisible(false);
  yaw_limit_->setName(tr("yaw threshold"));
  pitch_limit_->setName(tr("pitch threshold"));
  steady_->setName(tr("steady"));
}

}  // namespace ag
