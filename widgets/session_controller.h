// Owns the run the GUI shows: opens a session (a scenario, a recording, cameras) off the GUI
// thread with progress feedback, drives it with a SessionRunner (play, pause, step, stop), hands
// its engine to the CoreBridge, and carries out the motor panel's requests (manual control, jog,
// home, stop). GUI thread only; nothing here waits on a worker except closing a run.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>

#include <functional>
#include <memory>
#include <optional>
#include <thread>

#include "bridge/ros2_bridge.h"
#include "core/pipeline/engine_calibration.h"
#include "core/pipeline/session.h"
#include "core/pipeline/session_runner.h"
#include "core/sensors/opencv_camera_source.h"
#include "widgets/core_bridge.h"

namespace ag {

class SessionController : public QObject {
  Q_OBJECT

 public:
  using Factory = std::function<std::unique_ptr<Session>()>;

  SessionController(CoreBridge* bridge, QObject* parent = nullptr);
  ~SessionController() override;

  void SetOptions(const EngineOptions& options) { options_ = options; }
  void SetFacePhotoPath(const std::string& path) { face_photo_ = path; }
  // Where a simulated run's gaze comes from: "simulated" (the gaze sensor) or "vision" (the face
  // tracker and eye gaze on the images, with the face zoom). Applies to the next scenario opened.
  void SetGazeSource(const std::string& source) { gaze_source_ = source; }
  const std::string& GazeSource() const { return gaze_source_; }
  void SetSpeed(double factor);
  // What the engine believes in the scenarios and replays opened from now on (the camera model
  // and head geometry of `run --camera/--kinematics`); empty: the scenario's or the recording's
  // own. The simulator and the scoring keep the truth. A live head takes its files from its head
  // file and ignores this.
  void SetCalibration(const EngineCalibration& calibration) { calibration_ = calibration; }
  // The ROS 2 bridge (docs/ros2.md) on every session opened from now on; not enabled: none.
  // Switched off, the open session's bridge closes at once (a live head is not reopened).
  void SetRos2(const ros2::Ros2Options& options);
  const ros2::Ros2Options& Ros2() const { return ros2_options_; }
  // The open session's bridge ("ROS 2 domain 0 ..."), why it could not start, or "" (none).
  QString Ros2Status() const { return ros2_status_; }
  bool Ros2Ok() const { return ros2_ != nullptr; }
  const EngineCalibration& Calibration() const { return calibration_; }

  // Each builds the session on a worker thread; sessionOpened or openFailed follows.
  void OpenScenario(const QString& path);
  void OpenRecording(const QString& dir);
  void OpenCameras(const OpenCvStereoSpec& spec, const QString& calibration_path);
  // A live session on a head file (docs/devices.md): its cameras, motors, zoom and calibration,
  // with gaze from the images.
  void OpenHead(const QString& head_path);
  void Open(const QString& description, Factory factory);
  void Close();
  // Opens the scenario or the recording of the current session again (with the options, gaze
  // source and calibration set now); false, doing nothing, when no scenario or recording is open
  // or loading.
  bool Reopen();
  // The scenario file or the recording of the session open or loading ("" for other sessions).
  QString ScenarioPath() const { return scenario_path_; }
  QString ReplayDir() const { return replay_dir_; }
  // The head file of the live head session open or loading ("" for other sessions).
  QString HeadPath() const { return head_path_; }

  void Play();
  void Pause();
  void Step();
  void Stop();  // stops the motors and pauses

  void SetManual(bool manual);
  void Jog(Joint joint, double delta_rad);
  void Home();
  // Torque on or off (off frees the joints; on holds them where they stand, in manual control).
  void SetTorque(bool on);
  // After a motor fault: connect again; false when they are not back (the event log says why).
  bool ReconnectMotors();

  // Records the running session into `dir` from the next frame (frames, telemetry, gaze; a
  // scenario's truth, or a live session's camera model) until StopRecording or the session
  // closes. A folder holding a recording is refused unless `overwrite`. Empty on success, else why.
  QString StartRecording(const QString& dir, bool overwrite);
  // Ends the recording after the frame in progress; returns the frames it holds.
  std::uint64_t StopRecording();
  bool Recording() const { return recorder_ != nullptr; }
  QString RecordingDir() const { return recording_dir_; }

  Session* CurrentSession() const { return session_.get(); }
  bool Loading() const { return loading_; }
  std::optional<SessionRunner::Mode> Mode() const;
  // True when no frame is in progress and none will start until Play or Step (or the run ended).
  bool Idle() const { return runner_ && runner_->Idle(); }
  bool Stepped() const { return session_ && session_->Stepped(); }

 signals:
  void loadingStarted(const QString& what);
  void sessionOpened(ag::Session* session);
  void openFailed(const QString& message);
  void sessionClosing();
  void modeChanged(int mode);  // SessionRunner::Mode
  void runFailed(const QString& message);
  void manualChanged(bool manual);
  void torqueChanged(bool on);
  void recordingChanged(bool recording);
  // The bridge of the session just opened started (ok) or could not (the status says why).
  void ros2Changed(const QString& status, bool ok);

 private:
  void PollMode();
  void StartRos2();                   // the bridge on the session just opened, when enabled
  EngineOptions LiveOptions() const;  // the options with the skin chart for a live session

  CoreBridge* bridge_;
  EngineOptions options_;
  std::string face_photo_;
  std::string gaze_source_ = "simulated";
  double speed_ = 1.0;
  std::shared_ptr<Session> session_;  // shared only to cross from the loading thread
  std::unique_ptr<SessionRunner> runner_;
  ros2::Ros2Options ros2_options_;
  std::unique_ptr<ros2::Ros2Bridge> ros2_;  // on session_'s engine
  QString ros2_status_;
  std::optional<JointState> manual_target_;
  QTimer mode_timer_;
  int last_mode_ = -1;
  bool loading_ = false;
  int generation_ = 0;  // drops the result of a load that was superseded
  std::thread load_thread_;
  QString scenario_path_;  // the scenario file of the session (empty: not a scenario)
  QString replay_dir_;     // the recording replayed (empty: not a replay)
  QString head_path_;      // the head file of a live head session (empty: not one)
  EngineCalibration calibration_;
  std::unique_ptr<RecordingWriter> recorder_;
  QString recording_dir_;
  std::uint64_t recording_from_frame_ = 0;
};

}  // namespace ag
