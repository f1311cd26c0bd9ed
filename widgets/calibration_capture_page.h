// The calibration wizard's capture page: the live stereo pair with the board's corners drawn
// (grabbed and detected on the wizard's capture thread, one frame at a time), the coverage of the
// views at the present zoom, what to do next, and a progress bar over the whole plan. At each
// board station the head steps the zoom through the plan itself and takes a view at each zoom as
// soon as the board, found in both images, stands in a pose not yet seen at that zoom (or when
// the operator presses Capture); at the sweep station it then sweeps the zoom. Between stations
// it waits for the operator to move the board (Next station), or, stepping automatically, moves
// to the next station itself (the simulator's board). At the head-motion stations that follow,
// the board stands still while the head moves through the kinematic joint plan, one stereo view
// at each joint state with the encoders' reading. GUI thread only.
#pragma once

#include <QCheckBox>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QWizardPage>

#include <array>
#include <functional>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "widgets/calibration_steps.h"
#include "widgets/coverage_bars.h"
#include "widgets/image_view.h"

namespace ag {

class CalibrationWizard;

// One stereo frame grabbed and searched for the board on the capture thread.
struct CalibrationFrame {
  int generation = 0;  // the capture step it was grabbed for
  std::array<cv::Mat, 2> images;
  std::array<calib::BoardDetection, 2> detections;
  double detect_ms = 0.0;  // both images' DetectBoard
  bool moved = false;      // grabbed after a head-motion step's move
  std::string error;       // the capture failed (the camera, the lens or the motors): why
  std::optional<JointState> reading;  // the encoders after that move (nullopt: cannot move)
};

class CalibrationCapturePage : public QWizardPage {
  Q_OBJECT

 public:
  CalibrationCapturePage(CalibrationWizard* wizard, QWidget* parent = nullptr);
  void initializePage() override;
  void cleanupPage() override;
  bool isComplete() const override { return done_; }

  ImageView* LeftView() { return views_[0]; }
  ImageView* RightView() { return views_[1]; }
  CoverageBars* Bars() { return bars_; }
  QPushButton* CaptureButton() { return capture_; }
  QPushButton* SkipButton() { return skip_; }
  QPushButton* NextStationButton() { return next_station_; }
  QCheckBox* AutomaticBox() { return automatic_; }
  QProgressBar* Progress() { return progress_; }
  QString InstructionText() const { return instruction_->text(); }
  bool Done() const { return done_; }
  bool WaitingForBoard() const { return waiting_for_board_; }
  int StepIndex() const { return step_; }
  int StepCount() const { return static_cast<int>(steps_.size()); }
  double LastDetectMs() const { return last_detect_ms_; }

 signals:
  void frameShown();  // a live frame was drawn
  void viewTaken(int zoom_index);
  void captureDone();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void BeginStep();
  void MoveBoard();
  void RequestFrame();
  void OnFrame(const CalibrationFrame& frame);
  void TakeView(bool manual);
  void Advance(const QString& note);
  void Finish();
  // A capture task failed: the capture stops, saying why (Back starts it again).
  void Fail(const QString& why);
  // Runs `task` on the capture thread; an exception from it is a Fail.
  void PostOrFail(std::function<void(calib::CalibrationCapture&)> task);
  void ShowState();
  void Retranslate();

  CalibrationWizard* wizard_;
  std::vector<CaptureStep> steps_;
  int step_ = 0;
  int generation_ = 0;
  int moved_generation_ = -1;  // the head-motion step whose move was asked for
  int station_ = -1;  // where the capture's board is
  double zoom_ = -1;  // the zoom set last
  int idle_frames_ = 0;
  int bars_zoom_ = 0;  // the zoom whose coverage the bars show
  bool in_flight_ = false;
  bool waiting_for_board_ = false;
  bool done_ = false;
  QString failed_;  // why the capture stopped ("" while it runs)
  bool active_ = false;
  double last_detect_ms_ = 0.0;
  CalibrationFrame latest_;
  QString hint_;  // why the present frame gives no view
  QTimer timer_;
  std::array<ImageView*, 2> views_;
  CoverageBars* bars_;
  QLabel *step_label_, *coverage_label_, *instruction_, *timing_;
  QPushButton *capture_, *skip_, *next_station_;
  QCheckBox* automatic_;
  QProgressBar* progress_;
  QListWidget* log_;
};

}  // namespace ag
