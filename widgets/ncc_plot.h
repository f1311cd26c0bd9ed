// The fovea NCC plots (Qt Charts): the zero-disparity filter's NCC at the fixation point against
// time, and the NCC of the current or last search against distance along the gaze line, with its
// maximum marked. Fed from the CoreBridge's history (~10 Hz). GUI thread only.
#pragma once

#include <QWidget>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "core/pipeline/snapshot.h"
#include "widgets/core_bridge.h"

namespace ag {

class NccPlot : public QWidget {
  Q_OBJECT

 public:
  explicit NccPlot(QWidget* parent = nullptr);

  // NCC against time from the chart samples; NCC against distance from the newest snapshot.
  void ShowChart(const std::deque<ChartSample>& chart, const std::shared_ptr<const Snapshot>& latest);
  void Clear();

  // For tests and the status line.
  int TimePoints() const;
  int DistancePoints() const;
  std::optional<QPointF> Maximum() const { return maximum_; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Retranslate();

  QT_CHARTS_NAMESPACE::QChartView* time_view_;
  QT_CHARTS_NAMESPACE::QChartView* distance_view_;
  QT_CHARTS_NAMESPACE::QLineSeries* ncc_time_;
  QT_CHARTS_NAMESPACE::QLineSeries* ncc_distance_;
  QT_CHARTS_NAMESPACE::QScatterSeries* max_marker_;
  QT_CHARTS_NAMESPACE::QValueAxis *time_x_, *time_y_, *dist_x_, *dist_y_;
  std::optional<QPointF> maximum_;
};

}  // namespace ag
