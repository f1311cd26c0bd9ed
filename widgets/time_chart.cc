#include "widgets/time_chart.h"

#include <QVBoxLayout>

QT_CHARTS_USE_NAMESPACE

namespace ag {

ValueChart BuildValueChart(QWidget* owner, const char* x_label_format, const char* y_label_format,
                           const std::vector<QAbstractSeries*>& curves) {
  ValueChart c;
  auto* chart = new QChart;
  chart->setMargins(QMargins(2, 2, 2, 2));
  chart->legend()->setAlignment(Qt::AlignBottom);
  c.x = new QValueAxis;
  c.y = new QValueAxis;
  c.x->setLabelFormat(x_label_format);
  c.y->setLabelFormat(y_label_format);
  chart->addAxis(c.x, Qt::AlignBottom);
  chart->addAxis(c.y, Qt::AlignLeft);
  for (QAbstractSeries* s : curves) {
    chart->addSeries(s);
    s->attachAxis(c.x);
    s->attachAxis(c.y);
  }
  c.view = new QChartView(chart, owner);
  c.view->setRenderHint(QPainter::Antialiasing);
  c.view->setMinimumSize(260, 160);
  auto* layout = new QVBoxLayout(owner);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(c.view);
  return c;
}

TimeChart BuildTimeChart(QWidget* owner, double y_max, const char* y_label_format,
                         std::initializer_list<QAbstractSeries*> curves) {
  TimeChart c;
  c.band_upper = new QLineSeries(owner);
  c.band_lower = new QLineSeries(owner);
  c.band = new QAreaSeries(c.band_upper, c.band_lower);
  c.band->setColor(QColor(60, 200, 60, 70));
  c.band->setBorderColor(QColor(60, 200, 60, 0));
  std::vector<QAbstractSeries*> all{c.band};
  all.insert(all.end(), curves.begin(), curves.end());
  const ValueChart v = BuildValueChart(owner, "%.1f", y_label_format, all);
  c.view = v.view;
  c.x = v.x;
  c.y = v.y;
  c.y->setRange(0, y_max);
  c.x->setRange(0, 10);
  return c;
}

}  // namespace ag
