// The calibration wizard's last two pages. The zoom-centre page: the zoom sweep's corner orbits
// (each corner's positions as the zoom runs, and its line through the fitted centre), the centre,
// and each orbit's residual (Qt Charts). The results page: fx(z), fy(z) and k1(z) per zoom with
// the fitted model and the focal fit's residuals, the RMS per camera and zoom, the stereo
// baseline, the refusals in words, Save (camera YAML per camera, ROS files optionally) and Apply.
// Both wait for the calibration's result (CalibrationWizard::calibrationFinished).
// GUI thread only.
#pragma once

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTableWidget>
#include <QWizardPage>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include "widgets/time_chart.h"

namespace ag {

class CalibrationWizard;

class ZoomCentrePage : public QWizardPage {
  Q_OBJECT

 public:
  ZoomCentrePage(CalibrationWizard* wizard, QWidget* parent = nullptr);
  void initializePage() override;
  bool isComplete() const override;

  QComboBox* CameraBox() { return camera_; }
  int OrbitPoints() const { return points_->count(); }
  int ResidualPoints() const { return residuals_->count(); }
  bool CentreShown() const { return centre_->count() == 1; }
  QString StatusText() const { return status_->text(); }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Show();
  void Retranslate();

  CalibrationWizard* wizard_;
  QComboBox* camera_;
  QLabel* status_;
  ValueChart orbits_chart_, residual_chart_;
  QWidget *orbits_host_, *residual_host_;
  QT_CHARTS_NAMESPACE::QScatterSeries *points_, *centre_, *residuals_;
  QT_CHARTS_NAMESPACE::QLineSeries* lines_;
};

class CalibrationResultsPage : public QWizardPage {
  Q_OBJECT

 public:
  CalibrationResultsPage(CalibrationWizard* wizard, QWidget* parent = nullptr);
  void initializePage() override;

  QComboBox* CameraBox() { return camera_; }
  QTableWidget* RmsTable() { return table_; }
  QListWidget* ProblemList() { return problems_; }
  QPushButton* SaveButton() { return save_; }
  QPushButton* ApplyButton() { return apply_; }
  QCheckBox* RosBox() { return ros_; }
  QString StereoText() const { return stereo_->text(); }
  QString SaveStatus() const { return save_status_->text(); }
  int FocalPoints() const { return fx_->count() + fy_->count(); }
  int K1Points() const { return k1_->count(); }
  int ResidualPoints() const { return fx_residual_->count() + fy_residual_->count(); }
  // Saves into `dir` (the Save button asks for it) and says how it went on the page.
  bool SaveInto(const QString& dir);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Show();
  void Retranslate();

  CalibrationWizard* wizard_;
  QComboBox* camera_;
  QTableWidget* table_;
  QLabel *stereo_, *save_status_, *problems_label_;
  QListWidget* problems_;
  QPushButton *save_, *apply_;
  QCheckBox* ros_;
  QWidget *focal_host_, *k1_host_, *residual_host_;
  ValueChart focal_chart_, k1_chart_, residual_chart_;
  QT_CHARTS_NAMESPACE::QScatterSeries *fx_, *fy_, *k1_, *fx_residual_, *fy_residual_;
  QT_CHARTS_NAMESPACE::QLineSeries *fx_line_, *fy_line_, *k1_line_, *zero_line_;
};

}  // namespace ag
