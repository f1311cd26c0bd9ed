// The attention plot (Qt Charts): p_o of the left and right particle filters against time (eq 10's
// mean weight), the presence threshold, and the periods the head tracked a person shaded. Fed from
// the CoreBridge's history (~10 Hz). GUI thread only.
#pragma once

#include <QWidget>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <deque>

#include "widgets/core_bridge.h"

namespace ag {

class AttentionPlot : public QWidget {
  Q_OBJECT

 public:
  explicit AttentionPlot(QWidget* parent = nullptr);

  void SetThreshold(double presence_threshold);
  void ShowChart(const std::deque<ChartSample>& chart);
  void Clear();

  int Points() const;  // p_o samples shown (left)
  int TrackingPoints() const { return tracking_points_; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Retranslate();

  QT_CHARTS_NAMESPACE::QChartView* view_;
  QT_CHARTS_NAMESPACE::QLineSeries *left_, *right_, *threshold_;
  QT_CHARTS_NAMESPACE::QLineSeries *tracking_upper_, *tracking_lower_;
  QT_CHARTS_NAMESPACE::QAreaSeries* tracking_;
  QT_CHARTS_NAMESPACE::QValueAxis *x_, *y_;
  double threshold_value_ = 0.1;
  int tracking_points_ = 0;
};

}  // namespace ag
