#include "widgets/ncc_plot.h"

#include <QEvent>
#include <QHBoxLayout>

#include <algorithm>

QT_CHARTS_USE_NAMESPACE

namespace ag {
namespace {

QChartView* MakeView(QWidget* parent, QValueAxis** x, QValueAxis** y) {
  auto* chart = new QChart;
  chart->legend()->hide();
  chart->setMargins(QMargins(2, 2, 2, 2));
  *x = new QValueAxis;
  *y = new QValueAxis;
  (*x)->setLabelFormat("%.1f");
  (*y)->setLabelFormat("%.1f");
  chart->addAxis(*x, Qt::AlignBottom);
  chart->addAxis(*y, Qt::AlignLeft);
  auto* view = new QChartView(chart, parent);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumSize(220, 160);
  return view;
}

}  // namespace

NccPlot::NccPlot(QWidget* parent) : QWidget(parent) {
  time_view_ = MakeView(this, &time_x_, &time_y_);
  distance_view_ = MakeView(this, &dist_x_, &dist_y_);
  ncc_time_ = new QLineSeries;
  ncc_distance_ = new QLineSeries;
  max_marker_ = new QScatterSeries;
  max_marker_->setMarkerSize(11.0);
  max_marker_->setColor(QColor(220, 30, 30));
  max_marker_->setPointLabelsVisible(true);
  max_marker_->setPointLabelsFormat("@xPoint m");
  time_view_->chart()->addSeries(ncc_time_);
  distance_view_->chart()->addSeries(ncc_distance_);
  distance_view_->chart()->addSeries(max_marker_);
  ncc_time_->attachAxis(time_x_);
  ncc_time_->attachAxis(time_y_);
  ncc_distance_->attachAxis(dist_x_);
  ncc_distance_->attachAxis(dist_y_);
  max_marker_->attachAxis(dist_x_);
  max_marker_->attachAxis(dist_y_);
  time_y_->setRange(-0.2, 1.0);
  dist_y_->setRange(-0.2, 1.0);
  time_x_->setRange(0, 10);
  dist_x_->setRange(0.0, 1.0);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(time_view_);
  layout->addWidget(distance_view_);
  Retranslate();
}

void NccPlot::ShowChart(const std::deque<ChartSample>& chart,
                        const std::shared_ptr<const Snapshot>& latest) {
  QVector<QPointF> points;
  points.reserve(static_cast<int>(chart.size()));
  for (const ChartSample& c : chart)
    if (c.zdf) points.append(QPointF(c.t_s, *c.zdf));
  ncc_time_->replace(points);
  if (!chart.empty()) time_x_->setRange(chart.front().t_s, std::max(chart.back().t_s, 1.0));
  QVector<QPointF> curve;
  maximum_.reset();
  if (latest) {
    for (const auto& [d, score] : latest->ncc_curve) {
      curve.append(QPointF(d, score));
      if (!maximum_ || score > maximum_->y()) maximum_ = QPointF(d, score);
    }
  }
  ncc_distance_->replace(curve);
  if (!curve.isEmpty()) dist_x_->setRange(curve.front().x(), curve.back().x());
  max_marker_->clear();
  if (maximum_) max_marker_->append(*maximum_);
}

void NccPlot::Clear() { ShowChart({}, nullptr); }

int NccPlot::TimePoints() const { return ncc_time_->count(); }
int NccPlot::DistancePoints() const { return ncc_distance_->count(); }

void NccPlot::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWidget::changeEvent(event);
}

void NccPlot::Retranslate() {
  time_view_->chart()->setTitle(tr("Fovea NCC over time"));
  distance_view_->chart()->setTitle(tr("NCC along the gaze line"));
  time_x_->setTitleText(tr("time (s)"));
  time_y_->setTitleText(tr("NCC"));
  dist_x_->setTitleText(tr("distance from the person (m)"));
  dist_y_->setTitleText(tr("NCC"));
}

}  // namespace ag
