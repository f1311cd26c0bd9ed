// The coverage of a camera's calibration views as four bars (x, y, size and skew of the board
// in the image, as ROS camera_calibration shows them), each green once it reaches the fraction
// Coverage::Enough asks for, and the number of views. GUI thread only.
#pragma once

#include <QLabel>
#include <QProgressBar>
#include <QWidget>

#include <array>

#include "core/calibration/mono_calibration.h"

namespace ag {

class CoverageBars : public QWidget {
  Q_OBJECT

 public:
  explicit CoverageBars(QWidget* parent = nullptr);

  void SetCoverage(const calib::Coverage& coverage);
  const calib::Coverage& Shown() const { return coverage_; }
  // The bar's value, 0-100 (0 x, 1 y, 2 size, 3 skew).
  int BarValue(int index) const { return bars_[index]->value(); }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Retranslate();

  calib::Coverage coverage_;
  std::array<QLabel*, 4> labels_;
  std::array<QProgressBar*, 4> bars_;
  QLabel* views_;
};

}  // namespace ag
