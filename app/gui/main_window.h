// The operator's main window: assembles the views and panels (widgets/) around one
// SessionController and CoreBridge, and owns the toolbar (start, pause, step, stop, the source
// picker, speed, the behaviour state) and the menus (file, run, view, language). Holds no logic of
// its own beyond wiring.
#pragma once

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QMainWindow>
#include <QProgressBar>
#include <QProgressDialog>
#include <QSettings>
#include <QTabWidget>
#include <QTimer>

#include <memory>
#include <optional>

#include "widgets/attention_plot.h"
#include "widgets/behaviour_panel.h"
#include "widgets/calibration_wizard.h"
#include "widgets/core_bridge.h"
#include "widgets/language.h"
#include "widgets/log_panel.h"
#include "widgets/motor_panel.h"
#include "widgets/ncc_plot.h"
#include "widgets/parameter_panel.h"
#include "widgets/scene_view.h"
#include "widgets/session_controller.h"
#include "widgets/sigma_plot.h"
#include "widgets/stereo_view.h"

namespace ag {

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  MainWindow(const QString& resource_dir, LanguageManager* languages, QSettings* settings);
  ~MainWindow() override;

  // Opens a scenario file; with `play` it starts as soon as it is loaded.
  void OpenScenario(const QString& path, bool play);
  void OpenRecording(const QString& dir, bool play);
  // A live session on a head file (its cameras, motors, zoom, calibration); with `play` it starts
  // as soon as it is open (from the menu the operator presses Start).
  void OpenHead(const QString& path, bool play);
  // The device dialog (modal): the ports and cameras found, and a test for each.
  void OpenDeviceDialog();
  // The camera calibration wizard (modal) on the simulated head of the calibration scenario.
  void OpenCalibrationWizard();
  // The wizard on the live head's own devices (its session closed meanwhile).
  void CalibrateLiveHead();
  QAction* CalibrateAction() { return calibrate_; }
  // The camera model the calibration wizard applied last (nullopt before any).
  const std::optional<ZoomCameraModel>& AppliedCamera() const { return applied_camera_; }
  // File > Engine camera file... and Head kinematics file...: reads the file at once. A valid
  // one becomes the engine's camera model (head geometry) for scenarios and replays, and the
  // scenario or replay open restarts on it (the simulator keeps the scenario's truth). A bad file,
  // or one that does not fit the session open, is shown in a message box naming the file and the
  // field, and nothing changes: false then.
  bool ChooseEngineCamera(const QString& path);
  bool ChooseEngineKinematics(const QString& path);
  // File > Use the scenario's own camera and head: clears both and restarts the session open.
  void UseScenarioCalibration();
  // At start-up (--camera, --kinematics, read and checked by main): no restart, no message.
  void SetEngineCalibration(const EngineCalibration& calibration);
  // The calibration wizard's Apply: `cameras` become the engine's (as ChooseEngineCamera), the
  // left saved as `saved_path` and the right as `saved_right_path` ("" when unsaved); false when
  // they do not fit the session open.
  bool ApplyCalibratedCamera(const StereoZoomCamera& cameras, const QString& saved_path,
                             const QString& saved_right_path = QString());
  // Routes `wizard`'s Apply to ApplyCalibratedCamera (OpenCalibrationWizard does this).
  void FollowWizard(CalibrationWizard* wizard);
  // The engine's files in the status bar: "camera: FILE · kinematics: scenario".
  QString CalibrationStatusText() const;
  QAction* EngineCameraAction() { return engine_camera_; }
  QAction* EngineKinematicsAction() { return engine_kinematics_; }
  QAction* ScenarioCalibrationAction() { return scenario_calibration_; }
  // The devices' state in the status bar: "motors: dynamixel:/dev/ttyUSB0 ok" and so on.
  QString DeviceStatusText() const;
  // Run > Record: records the session into `dir` (asks before replacing a recording when
  // `ask_overwrite`); false with a message box when it cannot.
  bool StartRecording(const QString& dir, bool ask_overwrite = true);
  QAction* RecordAction() { return record_; }
  void UpdateDeviceStatus();
  // Gaze from the images (the face tracker) instead of the simulated gaze sensor; reopens the
  // scenario that is loaded.
  void SetVisionGaze(bool vision);
  QAction* VisionGazeAction() { return vision_gaze_; }
  // Run > Publish on ROS 2: the bridge (docs/ros2.md) on the sessions opened from now on, with
  // these options (their `enabled` sets the action); reopens the scenario or replay that is open;
  // off, closes the bridge of a live head at once. The menu's switch is saved in the settings
  // (`save`); the command line's options are not.
  void SetRos2(const ros2::Ros2Options& options, bool save = true);
  QAction* Ros2Action() { return ros2_; }
  QString Ros2StatusText() const;
  // Polls the engine now and renders every view (before a screenshot).
  void RefreshAll();

  CoreBridge* Bridge() { return &bridge_; }
  SessionController* Controller() { return &controller_; }
  StereoView* Stereo() { return stereo_; }
  SceneView* Scene() { return scene_; }
  NccPlot* Ncc() { return ncc_; }
  SigmaPlot* Sigma() { return sigma_; }
  AttentionPlot* Attention() { return attention_; }
  QTabWidget* Plots() { return plots_; }
  BehaviourPanel* Behaviour() { return behaviour_; }
  MotorPanel* Motors() { return motors_; }
  QString StateText() const { return state_label_->text(); }

 protected:
  void changeEvent(QEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  void BuildActions();
  void BuildToolBar();
  void BuildMenus();
  void BuildDocks();
  void Wire();
  void Retranslate();
  void UpdateRunActions();
  void SourceChosen(int index);
  void ChooseCameras();
  void OpenFaceModelDialog();
  // main_window_engine_files.cc: the engine's camera and head files.
  void BuildEngineFileActions();
  void RetranslateEngineFiles();
  bool ChangeCalibration(const EngineCalibration& next, const QString& title);
  void RestartSession();  // the scenario or replay open, again, playing if it was
  bool LiveSession() const;
  void UpdateCalibrationStatus();

  QString resource_dir_;
  LanguageManager* languages_;
  QSettings* settings_;
  CoreBridge bridge_;
  SessionController controller_;
  bool play_when_loaded_ = false;

  StereoView* stereo_;
  SceneView* scene_;
  NccPlot* ncc_;
  SigmaPlot* sigma_;
  AttentionPlot* attention_;
  QTabWidget* plots_;
  BehaviourPanel* behaviour_;
  MotorPanel* motors_;
  ParameterPanel* parameters_;
  LogPanel* log_;
  QDockWidget *behaviour_dock_, *motors_dock_, *parameters_dock_, *log_dock_;

  QAction *start_, *pause_, *step_, *stop_, *open_scenario_, *open_recording_, *open_cameras_,
      *face_model_, *quit_, *reset_view_, *vision_gaze_, *ros2_, *open_head_, *devices_, *record_,
      *calibrate_, *engine_camera_, *engine_kinematics_, *scenario_calibration_;
  QMenu *file_menu_, *run_menu_, *view_menu_, *language_menu_;
  std::vector<QAction*> language_actions_;
  QComboBox* source_;
  QComboBox* speed_;
  QLabel* source_label_;
  QLabel* speed_label_;
  QLabel* state_label_;
  QLabel* status_label_;
  QLabel* device_label_;       // the session's devices and their state
  QLabel* calibration_label_;  // the engine's camera and kinematics files
  QLabel* ros2_label_;         // the ROS 2 bridge of the session, or why it did not start
  QTimer device_timer_;
  QStringList head_ports_;  // the serial ports of the head file last opened
  // The head file's calibration files, last opened ("" for the defaults; for cameras alone too).
  QString head_camera_file_, head_right_camera_file_, head_kinematics_file_;
  QProgressBar* run_progress_;  // simulated or replayed time of a stepped run
  QProgressDialog* progress_ = nullptr;
  QString loading_what_;
  std::optional<ZoomCameraModel> applied_camera_;
};

}  // namespace ag
