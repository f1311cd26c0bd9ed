#include "widgets/sigma_plot.h"

#include <QEvent>
#include <QVBoxLayout>
#include <QtCharts/QLegendMarker>

#include <algorithm>

QT_CHARTS_USE_NAMESPACE

namespace ag {

constexpr double kYMaxDeg = 20.0;

SigmaPlot::SigmaPlot(QWidget* parent) : QWidget(parent) {
  auto* chart = new QChart;
  chart->setMargins(QMargins(2, 2, 2, 2));
  chart->legend()->setAlignment(Qt::AlignBottom);
  x_ = new QValueAxis;
  y_ = new QValueAxis;
  x_->setLabelFormat("%.1f");
  y_->setLabelFormat("%.0f");
  y_->setRange(0, kYMaxDeg);
  x_->setRange(0, 10);
  chart->addAxis(x_, Qt::AlignBottom);
  chart->addAxis(y_, Qt::AlignLeft);
  steady_upper_ = new QLineSeries(this);
  steady_lower_ = new QLineSeries(this);
  steady_ = new QAreaSeries(steady_upper_, steady_lower_);
  steady_->setColor(QColor(60, 200, 60, 70));
  steady_->setBorderColor(QColor(60, 200, 60, 0));
  yaw_ = new QLineSeries;
  pitch_ = new QLineSeries;
  yaw_limit_ = new QLineSeries;
  pitch_limit_ = new QLineSeries;
  yaw_->setColor(QColor(30, 90, 220));
  pitch_->setColor(QColor(230, 120, 20));
  yaw_limit_->setPen(QPen(QColor(30, 90, 220), 1.0, Qt::DashLine));
  pitch_limit_->setPen(QPen(QColor(230, 120, 20), 1.0, Qt::DotLine));
  for (QAbstractSeries* s : std::initializer_list<QAbstractSeries*>{steady_, yaw_, pitch_,
                                                                    yaw_limit_, pitch_limit_}) {
    chart->addSeries(s);
    s->attachAxis(x_);
    s->attachAxis(y_);
  }
  view_ = new QChartView(chart, this);
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setMinimumSize(260, 160);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_);
  SetThresholds(options_);
  Retranslate();
}

void SigmaPlot::SetThresholds(const SteadyGazeOptions& options) {
  options_ = options;
  const double t0 = x_->min(), t1 = x_->max();
  yaw_limit_->replace(QVector<QPointF>{{t0, options.yaw_threshold_deg}, {t1, options.yaw_threshold_deg}});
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
