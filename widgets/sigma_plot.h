// The steady-gaze plot (Qt Charts): the running standard deviations sigma_yaw and sigma_pitch of
// eq 6 against time, their thresholds, and the periods the gaze was steady shaded. Fed from the
// CoreBridge's history (~10 Hz). GUI thread only.
#pragma once

#include <QWidget>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <deque>
#include <memory>
#include <vector>

#include "core/estimation/steady_gaze.h"
#include "core/pipeline/snapshot.h"
#include "widgets/core_bridge.h"

namespace ag {

class SigmaPlot : public QWidget {
  Q_OBJECT

 public:
  explicit SigmaPlot(QWidget* parent = nullptr);

  void SetThresholds(const SteadyGazeOptions& options);
  void ShowChart(const std::deque<ChartSample>& chart);
  void Clear();

  int Points() const;
  int SteadyPoints() const { return steady_points_; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Retranslate();

  QT_CHARTS_NAMESPACE::QChartView* view_;
  QT_CHARTS_NAMESPACE::QLineSeries *yaw_, *pitch_, *yaw_limit_, *pitch_limit_;
  QT_CHARTS_NAMESPACE::QLineSeries *steady_upper_, *steady_lower_;
  QT_CHARTS_NAMESPACE::QAreaSeries* steady_;
  QT_CHARTS_NAMESPACE::QValueAxis *x_, *y_;
  SteadyGazeOptions options_;
  int steady_points_ = 0;
};

}  // namespace ag
