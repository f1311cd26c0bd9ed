#include "widgets/calibration_results.h"

#include <QEvent>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QVBoxLayout>
#include <QtCharts/QLegendMarker>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/calibration/zoom_centre.h"
#include "widgets/calibration_wizard.h"

QT_CHARTS_USE_NAMESPACE

namespace ag {
namespace {

// Axis ranges that hold every point with a margin.
struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void ApplyTo(QValueAxis* axis, double min_span) const {
    if (!(hi >= lo)) {
      axis->setRange(0, 1);
      return;
    }
    const double span = std::max(hi - lo, min_span);
    const double mid = (hi + lo) / 2;
    axis->setRange(mid - 0.55 * span, mid + 0.55 * span);
    axis->applyNiceNumbers();
  }
};

QScatterSeries* Scatter(QColor colour, double size, QObject* parent) {
  auto* s = new QScatterSeries(parent);
  s->setColor(colour);
  s->setBorderColor(colour);
  s->setMarkerSize(size);
  return s;
}

QLineSeries* Line(QColor colour, Qt::PenStyle style, QObject* parent) {
  auto* s = new QLineSeries(parent);
  s->setPen(QPen(colour, 1.5, style));
  return s;
}

const calib::CameraCalibrationResult* CameraOf(CalibrationWizard* wizard, int side) {
  const CalibrationOutcome* o = wizard->Outcome();
  return o && o->cameras[side] ? &*o->cameras[side] : nullptr;
}

}  // namespace

// ---- Zoom-centre page ----

ZoomCentrePage::ZoomCentrePage(CalibrationWizard* wizard, QWidget* parent)
    : QWizardPage(parent),
      wizard_(wizard),
      camera_(new QComboBox(this)),
      status_(new QLabel(this)),
      orbits_host_(new QWidget(this)),
      residual_host_(new QWidget(this)) {
  camera_->addItems({QString(), QString()});
  points_ = Scatter(QColor(30, 90, 220), 5, this);
  lines_ = Line(QColor(120, 120, 120, 140), Qt::SolidLine, this);
  centre_ = Scatter(QColor(220, 30, 30), 14, this);
  centre_->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
  residuals_ = Scatter(QColor(230, 120, 20), 7, this);
  orbits_chart_ = BuildValueChart(orbits_host_, "%.0f", "%.0f", {lines_, points_, centre_});
  orbits_chart_.y->setReverse(true);  // image rows grow downwards
  residual_chart_ = BuildValueChart(residual_host_, "%.0f", "%.2f", {residuals_});
  orbits_host_->setMinimumSize(480, 380);
  residual_host_->setMinimumSize(300, 380);
  status_->setWordWrap(true);
  auto* charts = new QHBoxLayout;
  charts->addWidget(orbits_host_, 3);
  charts->addWidget(residual_host_, 2);
  auto* top = new QHBoxLayout;
  top->addWidget(camera_);
  top->addWidget(status_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addLayout(charts, 1);
  connect(camera_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { Show(); });
  connect(wizard_, &CalibrationWizard::calibrationFinished, this, [this] {
    Show();
    emit completeChanged();
  });
  connect(wizard_, &CalibrationWizard::calibrationStageStarted, this, [this] { Show(); });
  Retranslate();
}

void ZoomCentrePage::initializePage() { Show(); }

bool ZoomCentrePage::isComplete() const { return wizard_->Outcome() != nullptr; }

void ZoomCentrePage::Show() {
  const int side = std::max(0, camera_->currentIndex());
  const calib::Captured& views = wizard_->Views().Views();
  const calib::CameraViews& camera = side == 0 ? views.left : views.right;
  const std::vector<calib::ZoomOrbit> orbits = calib::OrbitsFromDetections(camera.sweep);
  const calib::CameraCalibrationResult* result = CameraOf(wizard_, side);
  const calib::ZoomCentreFit* fit = result && result->zoom.centre ? &*result->zoom.centre : nullptr;
  QVector<QPointF> points, lines, residuals;
  Range x, y, r;
  std::map<int, const calib::ZoomOrbit*> by_id;
  for (const auto& o : orbits) {
    by_id[o.id] = &o;
    for (const auto& p : o.points) {
      points.append(QPointF(p.x(), p.y()));
      x.Add(p.x());
      y.Add(p.y());
    }
  }
  if (fit) {
    const QPointF c(fit->centre_px.x(), fit->centre_px.y());
    x.Add(c.x());
    y.Add(c.y());
    for (std::size_t i = 0; i < fit->orbit_ids.size(); ++i) {
      residuals.append(QPointF(fit->orbit_ids[i], fit->orbit_residual_px[i]));
      r.Add(fit->orbit_residual_px[i]);
      const auto it = by_id.find(fit->orbit_ids[i]);
      if (it == by_id.end() || it->second->points.empty()) continue;
      // The orbit's line through the centre: from the centre to the orbit's farthest point.
      QPointF far = c;
      for (const auto& p : it->second->points)
        if (std::hypot(p.x() - c.x(), p.y() - c.y()) > std::hypot(far.x() - c.x(), far.y() - c.y()))
          far = QPointF(p.x(), p.y());
      lines << c << far << c;
    }
    centre_->replace(QVector<QPointF>{c});
  } else {
    centre_->clear();
  }
  points_->replace(points);
  lines_->replace(lines);
  residuals_->replace(residuals);
  x.ApplyTo(orbits_chart_.x, 10);
  y.ApplyTo(orbits_chart_.y, 10);
  Range ids;
  for (const auto& p : residuals) ids.Add(p.x());
  ids.ApplyTo(residual_chart_.x, 4);
  r.Add(0);
  r.ApplyTo(residual_chart_.y, 0.05);
  residual_chart_.y->setMin(0);  // distances
  const CalibrationOutcome* o = wizard_->Outcome();
  if (!o) {
    status_->setText(wizard_->CalibrationRunning()
                         ? tr("Calibrating the cameras... %n corner orbit(s) from the zoom sweep.",
                              "", static_cast<int>(orbits.size()))
                         : tr("Not calibrated yet."));
  } else if (fit) {
    status_->setText(tr("Zoom centre (%1, %2) px from %3 orbits, RMS %4 px; %5 orbits not used.")
                         .arg(fit->centre_px.x(), 0, 'f', 2)
                         .arg(fit->centre_px.y(), 0, 'f', 2)
                         .arg(fit->orbit_ids.size())
                         .arg(fit->rms_px, 0, 'f', 3)
                         .arg(fit->orbits_rejected));
  } else if (result) {
    status_->setText(tr("No zoom sweep: the principal point of the widest zoom's fit, (%1, %2) "
                        "px, is used at every zoom.")
                         .arg(result->zoom.model.zoom_centre_x, 0, 'f', 2)
                         .arg(result->zoom.model.zoom_centre_y, 0, 'f', 2));
  } else {
    status_->setText(tr("This camera was not calibrated: %1")
                         .arg(QString::fromStdString(o->camera_error[side])));
  }
}

void ZoomCentrePage::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWizardPage::changeEvent(event);
}

void ZoomCentrePage::Retranslate() {
  setTitle(tr("Zoom centre"));
  setSubTitle(
      tr("While the zoom sweeps, every board corner moves along a line through the zoom "
         "centre."));
  camera_->setItemText(0, tr("Left camera"));
  camera_->setItemText(1, tr("Right camera"));
  orbits_chart_.view->chart()->setTitle(tr("Corner orbits through the zoom sweep"));
  orbits_chart_.x->setTitleText(tr("x (px)"));
  orbits_chart_.y->setTitleText(tr("y (px)"));
  points_->setName(tr("corner positions"));
  lines_->setName(tr("lines through the centre"));
  centre_->setName(tr("zoom centre"));
  residual_chart_.view->chart()->setTitle(tr("Each orbit's distance to its line"));
  residual_chart_.x->setTitleText(tr("corner id"));
  residual_chart_.y->setTitleText(tr("RMS residual (px)"));
  residuals_->setName(tr("orbit residual"));
  Show();
}

// ---- Results page ----

CalibrationResultsPage::CalibrationResultsPage(CalibrationWizard* wizard, QWidget* parent)
    : QWizardPage(parent),
      wizard_(wizard),
      camera_(new QComboBox(this)),
      table_(new QTableWidget(this)),
      stereo_(new QLabel(this)),
      save_status_(new QLabel(this)),
      problems_label_(new QLabel(this)),
      problems_(new QListWidget(this)),
      save_(new QPushButton(this)),
      apply_(new QPushButton(this)),
      ros_(new QCheckBox(this)),
      focal_host_(new QWidget(this)),
      k1_host_(new QWidget(this)),
      residual_host_(new QWidget(this)) {
  camera_->addItems({QString(), QString()});
  fx_ = Scatter(QColor(30, 90, 220), 8, this);
  fy_ = Scatter(QColor(230, 120, 20), 8, this);
  fy_->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
  fx_line_ = Line(QColor(30, 90, 220), Qt::SolidLine, this);
  fy_line_ = Line(QColor(230, 120, 20), Qt::DashLine, this);
  k1_ = Scatter(QColor(40, 150, 60), 8, this);
  k1_line_ = Line(QColor(40, 150, 60), Qt::SolidLine, this);
  fx_residual_ = Scatter(QColor(30, 90, 220), 8, this);
  fy_residual_ = Scatter(QColor(230, 120, 20), 8, this);
  fy_residual_->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
  zero_line_ = Line(QColor(120, 120, 120), Qt::DotLine, this);
  focal_chart_ = BuildValueChart(focal_host_, "%.1f", "%.0f", {fx_line_, fy_line_, fx_, fy_});
  k1_chart_ = BuildValueChart(k1_host_, "%.1f", "%.3f", {k1_line_, k1_});
  residual_chart_ =
      BuildValueChart(residual_host_, "%.1f", "%.2f", {zero_line_, fx_residual_, fy_residual_});
  for (QWidget* w : {focal_host_, k1_host_, residual_host_}) w->setMinimumSize(300, 260);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  problems_->setMaximumHeight(90);
  problems_->setWordWrap(true);
  problems_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  table_->setMaximumHeight(180);
  stereo_->setWordWrap(true);
  save_status_->setWordWrap(true);
  auto* charts = new QHBoxLayout;
  charts->addWidget(focal_host_);
  charts->addWidget(k1_host_);
  charts->addWidget(residual_host_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(ros_);
  buttons->addStretch(1);
  buttons->addWidget(save_);
  buttons->addWidget(apply_);
  auto* lower = new QVBoxLayout;
  lower->addWidget(stereo_);
  lower->addWidget(problems_label_);
  lower->addWidget(problems_);
  lower->addLayout(buttons);
  lower->addWidget(save_status_);
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(table_, 3);
  bottom->addLayout(lower, 2);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(camera_, 0, Qt::AlignLeft);
  layout->addLayout(charts, 3);
  layout->addLayout(bottom, 1);
  connect(camera_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { Show(); });
  connect(wizard_, &CalibrationWizard::calibrationFinished, this, [this] { Show(); });
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Save the calibration into"));
    if (!dir.isEmpty()) SaveInto(dir);
  });
  connect(apply_, &QPushButton::clicked, this, [this] {
    save_status_->setText(wizard_->Apply()
                              ? tr("The left camera's model is applied to the session.")
                              : tr("Nothing to apply."));
  });
  Retranslate();
}

void CalibrationResultsPage::initializePage() {
  save_status_->clear();
  Show();
}

bool CalibrationResultsPage::SaveInto(const QString& dir) {
  QString error;
  const bool ok = wizard_->SaveTo(dir, ros_->isChecked(), &error);
  save_status_->setText(ok ? tr("Saved left_camera.yml and right_camera.yml into %1").arg(dir)
                           : error);
  return ok;
}

void CalibrationResultsPage::Show() {
  const int side = std::max(0, camera_->currentIndex());
  const calib::CameraCalibrationResult* c = CameraOf(wizard_, side);
  QVector<QPointF> fx, fy, k1, fx_line, fy_line, k1_line, fx_res, fy_res, zero;
  Range z, f, k, res;
  if (c) {
    const ZoomCameraModel& m = c->zoom.model;
    for (const auto& level : c->zoom.levels) {
      const CameraIntrinsics in = level.fit.Intrinsics();
      fx.append(QPointF(level.zoom, in.fx));
      fy.append(QPointF(level.zoom, in.fy));
      k1.append(QPointF(level.zoom, in.k1));
      fx_res.append(QPointF(level.zoom, level.fx_fit_residual_px));
      fy_res.append(QPointF(level.zoom, level.fy_fit_residual_px));
      z.Add(level.zoom);
      f.Add(in.fx);
      f.Add(in.fy);
      k.Add(in.k1);
      res.Add(level.fx_fit_residual_px);
      res.Add(level.fy_fit_residual_px);
    }
    if (!c->zoom.levels.empty()) {
      const double lo = c->zoom.levels.front().zoom, hi = c->zoom.levels.back().zoom;
      for (int i = 0; i <= 40; ++i) {
        const double zz = lo + (hi - lo) * i / 40.0;
        fx_line.append(QPointF(zz, m.fx_intercept_px + m.fx_slope_px * zz));
        fy_line.append(QPointF(zz, m.fy_intercept_px + m.fy_slope_px * zz));
        k1_line.append(QPointF(zz, m.K1AtZoom(zz)));
      }
      zero << QPointF(lo, 0) << QPointF(hi, 0);
    }
  }
  fx_->replace(fx);
  fy_->replace(fy);
  k1_->replace(k1);
  fx_line_->replace(fx_line);
  fy_line_->replace(fy_line);
  k1_line_->replace(k1_line);
  fx_residual_->replace(fx_res);
  fy_residual_->replace(fy_res);
  zero_line_->replace(zero);
  for (const ValueChart* chart : {&focal_chart_, &k1_chart_, &residual_chart_})
    z.ApplyTo(chart->x, 1);
  f.ApplyTo(focal_chart_.y, 10);
  k.Add(0);
  k.ApplyTo(k1_chart_.y, 0.02);
  res.Add(0);
  res.ApplyTo(residual_chart_.y, 0.5);

  // The RMS table: one row per zoom, both cameras.
  const CalibrationOutcome* o = wizard_->Outcome();
  std::vector<double> zooms = wizard_->Plan().zooms;
  table_->setRowCount(static_cast<int>(zooms.size()));
  for (int row = 0; row < static_cast<int>(zooms.size()); ++row) {
    table_->setItem(row, 0, new QTableWidgetItem(QString::number(zooms[row], 'g', 3)));
    for (int s = 0; s < 2; ++s) {
      const calib::CameraCalibrationResult* cam = CameraOf(wizard_, s);
      QString views = "-", rms = "-", held = "-";
      if (cam)
        for (std::size_t i = 0; i < cam->zoom.levels.size(); ++i)
          if (std::abs(cam->zoom.levels[i].zoom - zooms[row]) < 1e-9) {
            const auto& fit = cam->zoom.levels[i].fit;
            views = QString::number(fit.view_names.size());
            rms = QString::number(fit.rms_px, 'f', 3);
            if (i < cam->held_out_rms_px.size() && std::isfinite(cam->held_out_rms_px[i]))
              held = QString::number(cam->held_out_rms_px[i], 'f', 3);
          }
      table_->setItem(row, 1 + 3 * s, new QTableWidgetItem(views));
      table_->setItem(row, 2 + 3 * s, new QTableWidgetItem(rms));
      table_->setItem(row, 3 + 3 * s, new QTableWidgetItem(held));
    }
  }
  if (!o) {
    stereo_->setText(wizard_->CalibrationRunning() ? tr("Calibrating...")
                                                   : tr("Not calibrated yet."));
  } else if (o->stereo) {
    QString text =
        tr("Stereo at %1x: baseline %2 m, RMS %3 px over %n pair(s)", "", o->stereo->pairs)
            .arg(wizard_->Plan().zooms.empty() ? 1.0 : wizard_->Plan().zooms.front(), 0, 'g', 3)
            .arg(o->stereo->baseline_m, 0, 'f', 4)
            .arg(o->stereo->rms_px, 0, 'f', 3);
    if (o->stereo_check)
      text += "; " + tr("epipolar error %1 px, triangulated square sides within %2 mm")
                         .arg(o->stereo_check->epipolar_rms_px, 0, 'f', 3)
                         .arg(o->stereo_check->triangulation_rms_m * 1000, 0, 'f', 2);
    if (o->kinematics) {
      const calib::KinematicFit& k = *o->kinematics;
      text += "\n" + tr("Head kinematics at %1x: %2 views, RMS %3 px (joint states left out: %4 "
                        "px, epipolar %5 px), baseline %6 m")
                         .arg(o->kinematics_zoom, 0, 'g', 3)
                         .arg(k.result.views_used.size())
                         .arg(k.result.rms_px, 0, 'f', 3)
                         .arg(k.held_out_rms_px, 0, 'f', 3)
                         .arg(k.check.epipolar_rms_px, 0, 'f', 3)
                         .arg(k.result.geometry.baseline_m, 0, 'f', 4);
      QStringList checks;
      for (const calib::ZoomCheckResult& z : k.zoom_checks)
        checks << (z.check.pairs ? tr("%1x: %2 px (%n pair(s))", "", z.check.pairs)
                                       .arg(z.zoom, 0, 'g', 3)
                                       .arg(z.check.epipolar_rms_px, 0, 'f', 3)
                                 : tr("%1x: no pair").arg(z.zoom, 0, 'g', 3));
      if (!checks.isEmpty())
        text += "\n" + tr("Epipolar error at new joint states and zooms: %1").arg(checks.join(", "));
    }
    stereo_->setText(text);
  } else {
    stereo_->setText(tr("No stereo calibration."));
  }
  problems_->clear();
  const QStringList problems = o ? wizard_->Problems() : QStringList();
  for (const QString& p : problems) problems_->addItem(p);
  if (o) {
    const calib::CameraCalibrationResult* left = CameraOf(wizard_, 0);
    if (left && !left->coverage.Enough())
      problems_->addItem(tr("Note: the widest zoom's views could cover more: %1")
                             .arg(CoverageAdvice(left->coverage)));
  }
  problems_label_->setText(!o ? QString()
                           : problems.isEmpty()
                               ? tr("Every check passed: the calibration can be saved.")
                               : tr("Not saved until these are fixed:"));
  problems_label_->setStyleSheet(problems.isEmpty() ? QString()
                                                    : QStringLiteral("QLabel { color: #c62828; }"));
  save_->setEnabled(o && problems.isEmpty());
  apply_->setEnabled(o && problems.isEmpty() && wizard_->Options().can_apply);
}

void CalibrationResultsPage::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWizardPage::changeEvent(event);
}

void CalibrationResultsPage::Retranslate() {
  setTitle(tr("Results"));
  setSubTitle(tr("The zoom model of each camera and the stereo baseline."));
  camera_->setItemText(0, tr("Left camera"));
  camera_->setItemText(1, tr("Right camera"));
  focal_chart_.view->chart()->setTitle(tr("Focal length f(z)"));
  focal_chart_.x->setTitleText(tr("zoom"));
  focal_chart_.y->setTitleText(tr("px"));
  fx_->setName(tr("fx"));
  fy_->setName(tr("fy"));
  fx_line_->setName(tr("fx(z) fit"));
  fy_line_->setName(tr("fy(z) fit"));
  k1_chart_.view->chart()->setTitle(tr("Radial distortion k1(z)"));
  k1_chart_.x->setTitleText(tr("zoom"));
  k1_chart_.y->setTitleText(tr("k1"));
  k1_->setName(tr("k1"));
  k1_line_->setName(tr("k1(z) model"));
  residual_chart_.view->chart()->setTitle(tr("Residuals of the f(z) fit"));
  residual_chart_.x->setTitleText(tr("zoom"));
  residual_chart_.y->setTitleText(tr("px"));
  fx_residual_->setName(tr("fx residual"));
  fy_residual_->setName(tr("fy residual"));
  for (QLegendMarker* m : residual_chart_.view->chart()->legend()->markers(zero_line_))
    m->setVisible(false);
  table_->setColumnCount(7);
  // Two-line headers: the camera, then the figure.
  QStringList headers{tr("zoom")};
  for (const QString& camera : {tr("left"), tr("right")})
    headers << camera + "\n" + tr("views") << camera + "\n" + tr("RMS (px)")
            << camera + "\n" + tr("held-out (px)");
  table_->setHorizontalHeaderLabels(headers);
  ros_->setText(tr("ROS camera_info files too"));
  save_->setText(tr("Save..."));
  save_->setToolTip(
      tr("left_camera.yml and right_camera.yml (ActiveGaze camera YAML) into a "
         "folder"));
  apply_->setText(tr("Apply"));
  apply_->setToolTip(wizard_->Options().can_apply
                         ? tr("Use the left camera's model in the running session")
                         : tr("A live head takes its camera file from its head file: save, then "
                              "name the file as calibration.camera there"));
  Show();
}

}  // namespace ag
