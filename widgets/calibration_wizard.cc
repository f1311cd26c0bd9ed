#include "widgets/calibration_wizard.h"

#include <QDir>
#include <QEvent>
#include <QFormLayout>
#include <QVBoxLayout>

#include <cmath>
#include <exception>
#include <filesystem>

#include "core/calibration/stereo_calibration.h"
#include "core/geometry/camera_io.h"
#include "core/geometry/kinematics_io.h"
#include "core/util/file_io.h"
#include "widgets/calibration_capture_page.h"
#include "widgets/calibration_results.h"

namespace ag {

QString CoverageAdvice(const calib::Coverage& coverage) {
  const std::string advice = coverage.Advice();
  if (advice.empty()) return QString();
  const int percent = static_cast<int>(
      std::lround(100 * (advice.rfind("tilt", 0) == 0                    ? coverage.skew
                         : advice.rfind("move the board nearer", 0) == 0 ? coverage.size
                         : advice.rfind("move the board left", 0) == 0   ? coverage.x
                                                                         : coverage.y)));
  if (advice.rfind("tilt", 0) == 0)
    return CalibrationWizard::tr("tilt the board: skew coverage %1 %").arg(percent);
  if (advice.rfind("move the board nearer", 0) == 0)
    return CalibrationWizard::tr("move the board nearer and farther: size coverage %1 %")
        .arg(percent);
  if (advice.rfind("move the board left", 0) == 0)
    return CalibrationWizard::tr("move the board left and right: x coverage %1 %").arg(percent);
  return CalibrationWizard::tr("move the board up and down: y coverage %1 %").arg(percent);
}

// ---- Board page ----

BoardPage::BoardPage(int station_count, const CalibrationWizardOptions& options, QWidget* parent)
    : QWizardPage(parent),
      station_count_(station_count),
      zoom_max_(options.zoom_max),
      board_(new QLineEdit(options.board, this)),
      zooms_(new QLineEdit(options.zooms.isEmpty()
                               ? QString::fromStdString(FormatZoomList(calib::PaperZoomFactors(10)))
                               : options.zooms,
                           this)),
      stations_(new QLineEdit(QStringLiteral("all"), this)),
      moves_(new QLineEdit(options.can_move ? options.move_stations : QStringLiteral("none"),
                           this)),
      sweep_(new QSpinBox(this)),
      source_(new QLabel(options.source, this)),
      board_label_(new QLabel(this)),
      zooms_label_(new QLabel(this)),
      stations_label_(new QLabel(this)),
      sweep_label_(new QLabel(this)),
      moves_label_(new QLabel(this)),
      source_label_(new QLabel(this)),
      help_(new QLabel(this)),
      error_(new QLabel(this)),
      summary_(new QLabel(this)) {
  board_->setObjectName("board_spec");
  sweep_->setRange(0, 100);
  sweep_->setValue(16);
  auto* form = new QFormLayout;
  form->addRow(source_label_, source_);
  form->addRow(board_label_, board_);
  form->addRow(zooms_label_, zooms_);
  form->addRow(stations_label_, stations_);
  form->addRow(sweep_label_, sweep_);
  form->addRow(moves_label_, moves_);
  moves_->setEnabled(options.can_move);
  help_->setWordWrap(true);
  error_->setWordWrap(true);
  error_->setStyleSheet(QStringLiteral("QLabel { color: #c62828; font-weight: bold; }"));
  summary_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(error_);
  layout->addWidget(summary_);
  layout->addWidget(help_);
  layout->addStretch(1);
  for (QLineEdit* e : {board_, zooms_, stations_, moves_})
    connect(e, &QLineEdit::textChanged, this, [this] { Validate(); });
  connect(sweep_, QOverload<int>::of(&QSpinBox::valueChanged), this, [this] { Validate(); });
  Retranslate();
}

bool BoardPage::isComplete() const { return valid_; }

void BoardPage::Validate() {
  QString error;
  WizardPlan plan;
  bool board_bad = false;
  try {
    plan.spec = calib::ParseBoardSpec(board_->text().trimmed().toStdString());
  } catch (const std::exception& e) {
    QString what = QString::fromStdString(e.what());
    if (what.startsWith(QLatin1String("--board ")))
      what = what.mid(8);  // the parser words its errors for the command line
    error = tr("Board: %1").arg(what);
    board_bad = true;
  }
  if (error.isEmpty()) try {
      plan.zooms = ParseZoomList(zooms_->text().toStdString());
      if (plan.zooms.back() > zoom_max_ + 1e-9)
        throw std::invalid_argument(
            tr("the source's zoom goes to %1x only").arg(zoom_max_, 0, 'g', 3).toStdString());
    } catch (const std::exception& e) {
      error = tr("Zooms: %1").arg(QString::fromStdString(e.what()));
    }
  if (error.isEmpty()) try {
      plan.stations = ParseStationList(stations_->text().toStdString(), station_count_);
    } catch (const std::exception& e) {
      error = tr("Stations: %1").arg(QString::fromStdString(e.what()));
    }
  if (error.isEmpty()) try {
      const std::string moves = moves_->text().trimmed().toStdString();
      if (!moves.empty() && moves != "none")
        plan.move_stations = ParseStationList(moves, station_count_);
    } catch (const std::exception& e) {
      error = tr("Head-motion stations: %1").arg(QString::fromStdString(e.what()));
    }
  if (error.isEmpty() && !plan.move_stations.empty())
    for (double z : calib::KinematicCheckZooms(plan.zooms))
      if (z > plan.zooms.front()) plan.check_zooms.push_back(z);
  if (error.isEmpty()) {
    plan.sweep_steps = sweep_->value();
    // The sweep needs the board still through all zooms: at the first station visited.
    plan.sweep_station =
        plan.sweep_steps >= 2 && plan.zooms.size() >= 2 ? plan.stations.front() : -1;
  }
  const bool valid = error.isEmpty();
  error_->setText(error);
  board_->setStyleSheet(board_bad ? QStringLiteral("QLineEdit { border: 2px solid #c62828; }")
                                  : QString());
  if (valid) {
    plan_ = plan;
    const int views = static_cast<int>(plan.stations.size() * plan.zooms.size());
    QString summary = tr("%1 (%2 corners): %3 stations x %4 zooms = %5 stereo views")
                          .arg(QString::fromStdString(plan.spec.ToString()))
                          .arg(plan.spec.NumCorners())
                          .arg(plan.stations.size())
                          .arg(plan.zooms.size())
                          .arg(views);
    if (plan.sweep_station >= 0)
      summary += ";\n" + tr("a zoom sweep of %1 steps at station %2")
                            .arg(plan.sweep_steps)
                            .arg(plan.sweep_station);
    if (!plan.move_stations.empty())
      summary += ";\n" + tr("the head moving through %1 joint states at each of %n station(s)", "",
                           static_cast<int>(plan.move_stations.size()))
                            .arg(plan.moves_per_station);
    if (!plan.check_zooms.empty())
      summary += ";\n" + tr("its check at %1 new joint states at %2x")
                            .arg(plan.checks_per_zoom)
                            .arg(QString::fromStdString(FormatZoomList(plan.check_zooms)));
    summary_->setText(summary + ".");
  } else {
    summary_->clear();
  }
  if (valid != valid_) {
    valid_ = valid;
    emit completeChanged();
  }
}

void BoardPage::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWizardPage::changeEvent(event);
}

void BoardPage::Retranslate() {
  setTitle(tr("Board"));
  setSubTitle(tr("The calibration board, the zooms to calibrate and the board's stations."));
  source_label_->setText(tr("Source"));
  board_label_->setText(tr("Board"));
  zooms_label_->setText(tr("Zooms"));
  stations_label_->setText(tr("Stations"));
  sweep_label_->setText(tr("Zoom sweep steps"));
  moves_label_->setText(tr("Head-motion stations"));
  moves_->setToolTip(
      tr("none, or the stations at which the board stands still while the head pans, tilts and "
         "verges through 45 joint states (the kinematic calibration)"));
  board_->setToolTip(
      tr("chessboard:COLSxROWS:SQUARE_M (inner corners) or "
         "charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT (squares)"));
  stations_->setToolTip(tr("all, or station numbers and ranges such as 0-9,12"));
  help_->setText(
      tr("At every station the board stands still while the head steps through the zooms and "
         "takes a stereo view at each; at the first station it also sweeps the zoom to find the "
         "zoom centre (0: no sweep). The source has %n station(s).",
         "", station_count_));
  Validate();
}

// ---- The wizard ----

CalibrationWizard::CalibrationWizard(calib::CalibrationCapture& capture,
                                     const CalibrationWizardOptions& options, QWidget* parent)
    : QWizard(parent),
      capture_(capture),
      options_(options),
      mailbox_(std::make_shared<ResultMailbox>(this)),
      cancel_(std::make_shared<std::atomic<bool>>(false)) {
  qRegisterMetaType<ZoomCameraModel>();
  setWizardStyle(QWizard::ClassicStyle);
  setOption(QWizard::NoBackButtonOnLastPage, false);
  board_page_ = new BoardPage(capture.StationCount(), options_, this);
  capture_page_ = new CalibrationCapturePage(this, this);
  centre_page_ = new ZoomCentrePage(this, this);
  results_page_ = new CalibrationResultsPage(this, this);
  setPage(kBoardPage, board_page_);
  setPage(kCapturePage, capture_page_);
  setPage(kCentrePage, centre_page_);
  setPage(kResultsPage, results_page_);
  setWindowTitle(tr("Calibrate cameras"));
  resize(1100, 820);
}

CalibrationWizard::~CalibrationWizard() {
  // A calibration still running finishes on its own and delivers nothing; the capture thread's
  // task in progress (one grab) is waited for before the pages it reports to go.
  *cancel_ = true;
  mailbox_->Disconnect();
  capture_thread_.Stop();
}

void CalibrationWizard::SetPlan(const WizardPlan& plan) {
  plan_ = plan;
  views_ = ViewCollection(plan.spec, plan.zooms);
  outcome_.reset();
  *cancel_ = true;  // a calibration of earlier views no longer counts
  running_ = false;
}

void CalibrationWizard::StartCalibration() {
  *cancel_ = true;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  outcome_.reset();
  saved_left_.clear();
  saved_right_.clear();
  running_ = true;
  auto views = std::make_shared<const calib::Captured>(views_.Views());
  auto moves = std::make_shared<const calib::KinematicSet>(views_.KinematicViews());
  const calib::BoardSpec spec = plan_.spec;
  std::shared_ptr<ResultMailbox> mailbox = mailbox_;
  std::shared_ptr<std::atomic<bool>> cancel = cancel_;
  RunDetached([this, views, moves, spec, mailbox, cancel] {
    auto outcome = std::make_shared<CalibrationOutcome>(RunCalibration(
        *views, *moves, spec, calib::MonoCalibrationOptions{}, *cancel, [&](CalibrationStage stage) {
          mailbox->Deliver([this, stage, cancel] {
            if (!*cancel) emit calibrationStageStarted(static_cast<int>(stage));
          });
        }));
    // `this` is only used on the GUI thread, by a delivery that runs while the wizard exists.
    mailbox->Deliver([this, outcome, cancel] {
      if (*cancel) return;  // views taken again since
      running_ = false;
      outcome_ = std::make_unique<const CalibrationOutcome>(std::move(*outcome));
      emit calibrationFinished(Problems().isEmpty());
    });
  });
}

QStringList CalibrationWizard::Problems() const {
  QStringList problems;
  if (!outcome_) return {tr("The cameras are not calibrated yet.")};
  for (int side = 0; side < 2; ++side) {
    const QString camera = side == 0 ? tr("Left camera") : tr("Right camera");
    if (!outcome_->cameras[side]) {
      problems << tr("%1: the calibration failed: %2")
                      .arg(camera, QString::fromStdString(outcome_->camera_error[side]));
      continue;
    }
    const calib::CameraCalibrationResult& c = *outcome_->cameras[side];
    for (std::size_t i = 0; i < c.zoom.levels.size(); ++i) {
      const calib::ZoomLevelResult& level = c.zoom.levels[i];
      const int views = static_cast<int>(level.fit.view_names.size());
      const QString where = tr("%1 at zoom %2x").arg(camera).arg(level.zoom, 0, 'g', 3);
      if (views < options_.min_views)
        problems << tr("%1: only %2 views (at least %3 are needed): take more views")
                        .arg(where)
                        .arg(views)
                        .arg(options_.min_views);
      if (level.fit.rms_px > options_.max_rms_px)
        problems << tr("%1: RMS %2 px is above %3 px (wrong board, or blurred views?)")
                        .arg(where)
                        .arg(level.fit.rms_px, 0, 'f', 3)
                        .arg(options_.max_rms_px);
      const double held = i < c.held_out_rms_px.size() ? c.held_out_rms_px[i] : std::nan("");
      if (std::isfinite(held) && held > 2 * options_.max_rms_px)
        problems << tr("%1: views left out of the fit reproject at %2 px: the views do not "
                       "constrain the camera (add varied views)")
                        .arg(where)
                        .arg(held, 0, 'f', 2);
    }
  }
  if (outcome_->cameras[0] && outcome_->cameras[1]) {
    if (!outcome_->stereo)
      problems << tr("Stereo: %1").arg(QString::fromStdString(outcome_->stereo_error));
    else if (outcome_->stereo->rms_px > options_.max_rms_px)
      problems << tr("Stereo: RMS %1 px is above %2 px (are the left and right views paired?)")
                      .arg(outcome_->stereo->rms_px, 0, 'f', 3)
                      .arg(options_.max_rms_px);
  }
  if (!plan_.move_stations.empty() && outcome_->cameras[0] && outcome_->cameras[1]) {
    const auto& k = outcome_->kinematics;
    if (!k && outcome_->kinematics_error.empty())
      problems << tr("Head kinematics: no joint state gave the board in both images");
    else if (!k)
      problems << tr("Head kinematics: %1").arg(QString::fromStdString(outcome_->kinematics_error));
    else if (k->result.rms_px > options_.max_rms_px)
      problems << tr("Head kinematics: RMS %1 px is above %2 px (did the board move while the "
                     "head moved?)")
                      .arg(k->result.rms_px, 0, 'f', 3)
                      .arg(options_.max_rms_px);
    else if (k->held_out_views == 0)
      problems << tr("Head kinematics: no joint states left to check the fit with");
    else if (!(k->held_out_rms_px <= 2 * options_.max_rms_px))
      problems << tr("Head kinematics: joint states left out of the fit reproject at %1 px: the "
                     "joint states do not constrain the head")
                      .arg(k->held_out_rms_px, 0, 'f', 2);
    if (k)
      for (const calib::ZoomCheckResult& z : k->zoom_checks)
        if (!calib::ZoomCheckPasses(z, outcome_->kinematics_zoom, options_.max_rms_px))
          problems << tr("Head kinematics at %1x: the epipolar error at new joint states is %2 "
                         "px, above %3 px (the zoom model and the kinematics disagree there)")
                          .arg(z.zoom, 0, 'g', 3)
                          .arg(z.check.epipolar_rms_px, 0, 'f', 2)
                          .arg(calib::ZoomCheckBoundPx(z.zoom, outcome_->kinematics_zoom,
                                                       options_.max_rms_px),
                               0, 'f', 2);
  }
  return problems;
}

bool CalibrationWizard::SaveTo(const QString& dir, bool ros, QString* error) {
  const QStringList problems = Problems();
  if (!problems.isEmpty()) {
    *error = tr("Not saved: %1").arg(problems.join("; "));
    return false;
  }
  try {
    const QDir d(dir);
    WriteZoomCameraYaml(d.filePath("left_camera.yml").toStdString(),
                        outcome_->cameras[0]->zoom.model);
    WriteZoomCameraYaml(d.filePath("right_camera.yml").toStdString(),
                        outcome_->cameras[1]->zoom.model);
    if (outcome_->kinematics)
      WriteHeadGeometryYaml(d.filePath("head_kinematics.yml").toStdString(),
                            outcome_->kinematics->result.geometry);
    if (ros)
      for (int side = 0; side < 2; ++side)
        for (const auto& level : outcome_->cameras[side]->zoom.levels) {
          const QString name = side == 0 ? "left" : "right";
          const QString file =
              QStringLiteral("%1_zoom%2.yaml").arg(name).arg(level.zoom, 0, 'f', 2);
          ReplaceTextFile(d.filePath(file).toStdString(),
                          calib::RosCameraInfoYaml(name.toStdString(), level.fit),
                          "ROS camera_info");
        }
  } catch (const std::exception& e) {
    *error = tr("Not saved: %1").arg(QString::fromStdString(e.what()));
    return false;
  }
  saved_left_ = QDir(dir).absoluteFilePath("left_camera.yml");
  saved_right_ = QDir(dir).absoluteFilePath("right_camera.yml");
  return true;
}

bool CalibrationWizard::Apply() {
  if (!outcome_ || !outcome_->cameras[0] || !outcome_->cameras[1] || !Problems().isEmpty())
    return false;
  emit cameraApplied(outcome_->cameras[0]->zoom.model, outcome_->cameras[1]->zoom.model);
  return true;
}

}  // namespace ag
