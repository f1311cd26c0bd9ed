// The frame the time plots share (Qt Charts): a chart with time (s) along the bottom, a value
// axis from 0 to y_max on the left, a shaded green band for marked periods (drawn first, under
// the curves), the curves, and a chart view filling the owner widget. GUI thread only.
#pragma once

#include <QWidget>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <initializer_list>

namespace ag {

struct TimeChart {
  QT_CHARTS_NAMESPACE::QChartView* view = nullptr;
  QT_CHARTS_NAMESPACE::QValueAxis *x = nullptr, *y = nullptr;
  QT_CHARTS_NAMESPACE::QLineSeries *band_upper = nullptr, *band_lower = nullptr;
  QT_CHARTS_NAMESPACE::QAreaSeries* band = nullptr;
};

// Builds the chart into `owner` (a new layout holding the view); every series on both axes.
TimeChart BuildTimeChart(QWidget* owner, double y_max, const char* y_label_format,
                         std::initializer_list<QT_CHARTS_NAMESPACE::QAbstractSeries*> curves);

}  // namespace ag
