// The frame the plots share (Qt Charts): a chart with a value axis along the bottom and one on the
// left, the curves on both, and a chart view filling the owner widget. The time plots add a shaded
// green band for marked periods (drawn first, under the curves) and time (s) along the bottom.
// GUI thread only.
#pragma once

#include <QWidget>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <initializer_list>
#include <vector>

namespace ag {

struct ValueChart {
  QT_CHARTS_NAMESPACE::QChartView* view = nullptr;
  QT_CHARTS_NAMESPACE::QValueAxis *x = nullptr, *y = nullptr;
};

// Builds a chart into `owner` (a new layout holding the view); every series on both axes, in
// order (the first is drawn first, under the others).
ValueChart BuildValueChart(QWidget* owner, const char* x_label_format, const char* y_label_format,
                           const std::vector<QT_CHARTS_NAMESPACE::QAbstractSeries*>& curves);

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
