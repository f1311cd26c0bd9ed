// MainWindow: the engine's camera and head kinematics files (File > Engine camera file..., Head
// kinematics file..., Use the scenario's own camera and head; the wizard's Apply) and the status
// bar's "camera: ... · kinematics: ..." (docs/gui.md). A choice is read and checked against the
// session open before anything changes; a valid one restarts the scenario or replay on it.
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>

#include <exception>

#include "app/gui/main_window.h"
#include "core/util/logging.h"

namespace ag {

void MainWindow::BuildEngineFileActions() {
  engine_camera_ = new QAction(this);
  engine_camera_->setObjectName("engine_camera_action");
  engine_kinematics_ = new QAction(this);
  engine_kinematics_->setObjectName("engine_kinematics_action");
  scenario_calibration_ = new QAction(this);
  scenario_calibration_->setObjectName("scenario_calibration_action");
  connect(engine_camera_, &QAction::triggered, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Engine camera file"), resource_dir_ + "/cameras",
                                     tr("Camera models (*.yml *.yaml)"));
    if (!path.isEmpty()) ChooseEngineCamera(path);
  });
  connect(engine_kinematics_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Head kinematics file"), QString(),
                                                      tr("Head kinematics (*.yml *.yaml)"));
    if (!path.isEmpty()) ChooseEngineKinematics(path);
  });
  connect(scenario_calibration_, &QAction::triggered, this, [this] { UseScenarioCalibration(); });
}

void MainWindow::RetranslateEngineFiles() {
  engine_camera_->setText(tr("Engine camera file..."));
  engine_camera_->setToolTip(
      tr("The camera model the engine works with in scenarios and replays (the simulator keeps "
         "the scenario's camera)"));
  engine_kinematics_->setText(tr("Head kinematics file..."));
  engine_kinematics_->setToolTip(
      tr("The head geometry the engine works with in scenarios and replays (the simulator keeps "
         "the scenario's head)"));
  scenario_calibration_->setText(tr("Use the scenario's own camera and head"));
  UpdateCalibrationStatus();
}

bool MainWindow::ChooseEngineCamera(const QString& path) {
  EngineCalibration next = controller_.Calibration();
  try {
    const EngineCalibration read = EngineCalibration::Load(path.toStdString(), "");
    next.camera = read.camera;
    next.camera_origin = read.camera_origin;
    next.right_camera.reset();  // the file chosen serves both cameras
    next.right_camera_origin.clear();
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Engine camera file"),
                         tr("%1 cannot be used; nothing was changed:\n%2").arg(path, e.what()));
    return false;
  }
  return ChangeCalibration(next, tr("Engine camera file"));
}

bool MainWindow::ChooseEngineKinematics(const QString& path) {
  EngineCalibration next = controller_.Calibration();
  try {
    const EngineCalibration read = EngineCalibration::Load("", path.toStdString());
    next.geometry = read.geometry;
    next.geometry_origin = read.geometry_origin;
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Head kinematics file"),
                         tr("%1 cannot be used; nothing was changed:\n%2").arg(path, e.what()));
    return false;
  }
  return ChangeCalibration(next, tr("Head kinematics file"));
}

void MainWindow::UseScenarioCalibration() {
  ChangeCalibration(EngineCalibration(), tr("Use the scenario's own camera and head"));
}

void MainWindow::SetEngineCalibration(const EngineCalibration& calibration) {
  controller_.SetCalibration(calibration);
  AG_LOG(INFO) << "engine calibration: camera " << calibration.CameraName("scenario")
               << ", kinematics " << calibration.KinematicsName("scenario");
  UpdateCalibrationStatus();
}

bool MainWindow::ApplyCalibratedCamera(const StereoZoomCamera& cameras, const QString& saved_path,
                                       const QString& saved_right_path) {
  const ZoomCameraModel& camera = cameras.left;
  applied_camera_ = camera;
  AG_LOG(INFO) << "calibration wizard: camera applied (zoom centre " << camera.zoom_centre_x << ", "
               << camera.zoom_centre_y << " px, fx(z) = " << camera.fx_intercept_px << " + "
               << camera.fx_slope_px << " z px)";
  EngineCalibration next = controller_.Calibration();
  next.camera = camera;
  next.camera_origin = saved_path.toStdString();  // "" shows as the wizard's, unsaved
  next.right_camera.reset();
  next.right_camera_origin.clear();
  if (!cameras.Alike()) {
    next.right_camera = cameras.right;
    next.right_camera_origin = saved_right_path.toStdString();
  }
  if (!ChangeCalibration(next, tr("Calibrate cameras"))) return false;
  statusBar()->showMessage(tr("Calibrated camera applied"), 10000);
  return true;
}

void MainWindow::FollowWizard(CalibrationWizard* wizard) {
  connect(wizard, &CalibrationWizard::cameraApplied, this,
          [this, wizard](const ZoomCameraModel& left, const ZoomCameraModel& right) {
            ApplyCalibratedCamera(StereoZoomCamera(left, right), wizard->SavedLeftCameraPath(),
                                  wizard->SavedRightCameraPath());
          });
}

bool MainWindow::ChangeCalibration(const EngineCalibration& next, const QString& title) {
  // Checked against the session open (the resolution of its images, the models' ranges) before
  // anything changes, so that a file that does not fit leaves that session running.
  const Session* session = controller_.CurrentSession();
  if (session && !LiveSession()) {
    try {
      next.CamerasFor(session->Cameras());  // the engine's cameras have the images' resolution
      next.KinematicsFor(session->Kinematics());
    } catch (const std::exception& e) {
      QMessageBox::warning(
          this, title,
          tr("This does not fit the session open; nothing was changed:\n%1").arg(e.what()));
      return false;
    }
  }
  controller_.SetCalibration(next);
  AG_LOG(INFO) << "engine calibration: camera " << next.CameraName("scenario") << ", right camera "
               << next.RightCameraName("scenario") << ", kinematics "
               << next.KinematicsName("scenario");
  UpdateCalibrationStatus();
  if (!LiveSession()) RestartSession();
  return true;
}

void MainWindow::RestartSession() {
  const auto mode = controller_.Mode();
  const bool playing = mode && *mode == SessionRunner::Mode::kPlaying;
  if (controller_.Reopen()) play_when_loaded_ = playing;  // sessionOpened comes later, queued
}

bool MainWindow::LiveSession() const {
  const Session* session = controller_.CurrentSession();
  return session && !session->Stepped() && controller_.ScenarioPath().isEmpty() &&
         controller_.ReplayDir().isEmpty();
}

void MainWindow::UpdateCalibrationStatus() {
  QString camera, right_camera, kinematics, tip;
  if (LiveSession()) {
    camera = head_camera_file_.isEmpty() ? tr("default") : head_camera_file_;
    right_camera = head_right_camera_file_;
    kinematics = head_kinematics_file_.isEmpty() ? tr("default") : head_kinematics_file_;
    tip = tr("A live head works with the files its head file names");
  } else {
    const EngineCalibration& c = controller_.Calibration();
    const QString own = controller_.ReplayDir().isEmpty() ? tr("scenario") : tr("recording");
    camera = !c.camera                 ? own
             : c.camera_origin.empty() ? tr("calibration wizard (unsaved)")
                                       : QString::fromStdString(c.camera_origin);
    if (c.right_camera)
      right_camera = c.right_camera_origin.empty() ? tr("calibration wizard (unsaved)")
                                                   : QString::fromStdString(c.right_camera_origin);
    kinematics = !c.geometry                 ? own
                 : c.geometry_origin.empty() ? tr("given")
                                             : QString::fromStdString(c.geometry_origin);
    tip =
        tr("The camera model and head geometry the engine works with; the simulator keeps the "
           "scenario's own (File > Engine camera file..., Head kinematics file...)");
  }
  QString text = tr("camera: %1").arg(camera);
  if (!right_camera.isEmpty())
    text += QStringLiteral(" · ") + tr("right camera: %1").arg(right_camera);
  calibration_label_->setText(text + QStringLiteral(" · ") + tr("kinematics: %1").arg(kinematics));
  calibration_label_->setToolTip(tip);
}

QString MainWindow::CalibrationStatusText() const { return calibration_label_->text(); }

}  // namespace ag
