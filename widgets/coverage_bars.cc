#include "widgets/coverage_bars.h"

#include <QEvent>
#include <QGridLayout>

#include <algorithm>
#include <cmath>

namespace ag {

namespace {
constexpr double kEnough = 0.6;  // Coverage::Enough's default fraction
}

CoverageBars::CoverageBars(QWidget* parent) : QWidget(parent), views_(new QLabel(this)) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  for (int i = 0; i < 4; ++i) {
    labels_[i] = new QLabel(this);
    bars_[i] = new QProgressBar(this);
    bars_[i]->setRange(0, 100);
    bars_[i]->setTextVisible(true);
    grid->addWidget(labels_[i], i, 0);
    grid->addWidget(bars_[i], i, 1);
  }
  grid->addWidget(views_, 4, 0, 1, 2);
  grid->setColumnStretch(1, 1);
  Retranslate();
  SetCoverage({});
}

void CoverageBars::SetCoverage(const calib::Coverage& coverage) {
  coverage_ = coverage;
  const double values[4] = {coverage.x, coverage.y, coverage.size, coverage.skew};
  for (int i = 0; i < 4; ++i) {
    const double v = std::isfinite(values[i]) ? std::clamp(values[i], 0.0, 1.0) : 0.0;
    bars_[i]->setValue(static_cast<int>(std::lround(v * 100)));
    bars_[i]->setStyleSheet(
        QStringLiteral("QProgressBar { border: 1px solid #9e9e9e; border-radius: 2px; "
                       "text-align: center; } QProgressBar::chunk { background: %1; }")
            .arg(v >= kEnough ? "#66bb6a" : "#ffa726"));
  }
  views_->setText(tr("%n view(s)", "", coverage.views));
}

void CoverageBars::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWidget::changeEvent(event);
}

void CoverageBars::Retranslate() {
  labels_[0]->setText(tr("X"));
  labels_[1]->setText(tr("Y"));
  labels_[2]->setText(tr("Size"));
  labels_[3]->setText(tr("Skew"));
  views_->setText(tr("%n view(s)", "", coverage_.views));
}

}  // namespace ag
