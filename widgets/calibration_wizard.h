// The camera and zoom calibration wizard (Tools > Calibrate cameras...), ROS camera_calibration's
// procedure for a zoom stereo head: a board page (the board spec, validated as it is typed; the
// zooms; the board stations; the zoom sweep), a capture page (the live pair with the corners found,
// coverage bars per zoom, views taken automatically while the head steps the zoom itself), a
// zoom-centre page (the sweep's corner orbits and the fitted centre) and a results page (f(z),
// k1(z), the RMS per camera and zoom, the baseline, the head kinematics when the head moved, what
// refuses a save; Save and Apply).
// It works on any calib::CalibrationCapture (the simulator's today), which only its capture
// thread touches; the calibration runs on a detached job (widgets/background_job.h) and its result
// arrives queued, so closing the wizard at any time neither waits for it nor receives it.
// GUI thread only.
#pragma once

#include <QLabel>
#include <QLineEdit>
#include <QMetaType>
#include <QSpinBox>
#include <QWizard>
#include <QWizardPage>

#include <atomic>
#include <memory>

#include "core/calibration/procedure.h"
#include "core/geometry/camera_model.h"
#include "widgets/background_job.h"
#include "widgets/calibration_job.h"
#include "widgets/calibration_steps.h"

namespace ag {

class CalibrationCapturePage;
class ZoomCentrePage;
class CalibrationResultsPage;

struct CalibrationWizardOptions {
  QString board = "chessboard:9x6:0.025";  // the board spec shown first
  QString source;                          // what the capture is, for the board page
  bool automatic = false;   // step the board stations without waiting for the operator
  bool can_apply = true;    // Apply hands the camera to the running session (not a live head's)
  bool can_move = false;    // the capture moves the head: the kinematic calibration is offered
  QString move_stations = "none";  // the head-motion stations shown first
  QString zooms;            // the zooms shown first ("": the paper's ten)
  double zoom_max = 100.0;  // the largest zoom the capture can set (a fixed lens: 1)
  int min_views = 8;        // fewer usable views at a zoom refuse a save (the held-out check)
  double max_rms_px = 1.0;  // a larger reprojection RMS refuses a save
};

class BoardPage : public QWizardPage {
  Q_OBJECT

 public:
  BoardPage(int station_count, const CalibrationWizardOptions& options, QWidget* parent = nullptr);
  bool isComplete() const override;
  // The plan typed in; valid when isComplete().
  WizardPlan Plan() const { return plan_; }
  QLineEdit* BoardEdit() { return board_; }
  QLineEdit* ZoomsEdit() { return zooms_; }
  QLineEdit* StationsEdit() { return stations_; }
  QLineEdit* MovesEdit() { return moves_; }
  QSpinBox* SweepStepsBox() { return sweep_; }
  QString ErrorText() const { return error_->text(); }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void Validate();
  void Retranslate();

  int station_count_;
  double zoom_max_;
  WizardPlan plan_;
  bool valid_ = false;
  QLineEdit *board_, *zooms_, *stations_, *moves_;
  QSpinBox* sweep_;
  QLabel *source_, *board_label_, *zooms_label_, *stations_label_, *sweep_label_, *moves_label_,
      *source_label_;
  QLabel *help_, *error_, *summary_;
  QString source_text_;
};

class CalibrationWizard : public QWizard {
  Q_OBJECT

 public:
  enum Page { kBoardPage, kCapturePage, kCentrePage, kResultsPage };

  // `capture` must outlive the wizard.
  CalibrationWizard(calib::CalibrationCapture& capture, const CalibrationWizardOptions& options,
                    QWidget* parent = nullptr);
  ~CalibrationWizard() override;  // waits for a capture task (short), never for the calibration

  BoardPage* Board() { return board_page_; }
  CalibrationCapturePage* Capture() { return capture_page_; }
  ZoomCentrePage* Centre() { return centre_page_; }
  CalibrationResultsPage* Results() { return results_page_; }
  const CalibrationWizardOptions& Options() const { return options_; }
  TaskThread& CaptureThread() { return capture_thread_; }
  calib::CalibrationCapture& Source() { return capture_; }

  // The views gathered on the capture page; their calibration, once it has arrived.
  ViewCollection& Views() { return views_; }
  const WizardPlan& Plan() const { return plan_; }
  void SetPlan(const WizardPlan& plan);
  // Starts the calibration of the views gathered (the capture page does, when it is done).
  void StartCalibration();
  bool CalibrationRunning() const { return running_; }
  const CalibrationOutcome* Outcome() const { return outcome_.get(); }
  // The refusals of the outcome, in words (empty: it may be saved).
  QStringList Problems() const;
  // Writes left_camera.yml and right_camera.yml (ActiveGaze camera YAML), head_kinematics.yml
  // when the head moved (the kinematic calibration) and, with `ros`, a ROS camera_info file per
  // camera and zoom into `dir`, each whole or not at all. False with `error`
  // when the outcome has problems or a file cannot be written.
  bool SaveTo(const QString& dir, bool ros, QString* error);
  // The left camera file SaveTo wrote for the outcome shown ("" before a save, and once a new
  // calibration starts): what Apply's model was saved as.
  QString SavedLeftCameraPath() const { return saved_left_; }
  QString SavedRightCameraPath() const { return saved_right_; }
  // Emits cameraApplied with the two cameras' models.
  bool Apply();

 signals:
  void calibrationStageStarted(int stage);  // CalibrationStage
  void calibrationFinished(bool ok);
  void cameraApplied(const ag::ZoomCameraModel& left, const ag::ZoomCameraModel& right);

 private:
  calib::CalibrationCapture& capture_;
  CalibrationWizardOptions options_;
  WizardPlan plan_;
  ViewCollection views_;
  std::unique_ptr<const CalibrationOutcome> outcome_;
  bool running_ = false;
  QString saved_left_, saved_right_;
  std::shared_ptr<ResultMailbox> mailbox_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  BoardPage* board_page_;
  CalibrationCapturePage* capture_page_;
  ZoomCentrePage* centre_page_;
  CalibrationResultsPage* results_page_;
  TaskThread capture_thread_;  // last: stopped first, while the pages it reports to exist
};

// Coverage::Advice in the user's language ("tilt the board: skew coverage 10 %"); "" when enough.
QString CoverageAdvice(const calib::Coverage& coverage);

}  // namespace ag

Q_DECLARE_METATYPE(ag::ZoomCameraModel)
