#include "widgets/session_controller.h"

#include <QMetaObject>
#include <QPointer>

#include <filesystem>

#include "core/pipeline/camera_session.h"
#include "core/pipeline/live_head.h"
#include "core/pipeline/replay_session.h"
#include "core/pipeline/sim_session.h"
#include "core/geometry/camera_io.h"
#include "core/geometry/kinematics_io.h"
#include "core/sim/scenario.h"
#include "core/sim/world.h"
#include "core/util/bounded_text.h"
#include "core/util/logging.h"

namespace ag {

SessionController::SessionController(CoreBridge* bridge, QObject* parent)
    : QObject(parent), bridge_(bridge) {
  connect(&mode_timer_, &QTimer::timeout, this, [this] { PollMode(); });
  mode_timer_.start(100);
}

SessionController::~SessionController() {
  ++generation_;
  if (load_thread_.joinable()) load_thread_.join();
  Close();
}

void SessionController::SetSpeed(double factor) {
  speed_ = factor;
  if (runner_) runner_->SetSpeed(factor);
}

void SessionController::OpenScenario(const QString& path) {
  const std::string p = path.toStdString(), face = face_photo_, gaze = gaze_source_;
  const EngineOptions options = options_;
  const EngineCalibration calibration = calibration_;
  Open(tr("scenario %1").arg(path), [p, face, options, gaze, calibration] {
    SimRunOptions run;
    run.engine = options;
    run.gaze_source = gaze;
    run.calibration = calibration;
    return std::make_unique<SimSession>(sim::LoadScenario(p), face, run);
  });
  scenario_path_ = path;
}

void SessionController::OpenRecording(const QString& dir) {
  const std::string d = dir.toStdString(), face = face_photo_;
  const EngineOptions options = options_;
  const EngineCalibration calibration = calibration_;
  Open(tr("recording %1").arg(dir), [d, face, options, calibration] {
    return std::make_unique<ReplaySession>(d, face, options, calibration);
  });
  replay_dir_ = dir;
}

bool SessionController::Reopen() {
  if (!session_ && !loading_) return false;
  if (!scenario_path_.isEmpty()) {
    OpenScenario(QString(scenario_path_));  // a copy: Open clears the member
    return true;
  }
  if (!replay_dir_.isEmpty()) {
    OpenRecording(QString(replay_dir_));
    return true;
  }
  return false;
}

EngineOptions SessionController::LiveOptions() const {
  // Attention on live images needs the shipped skin chart (resources/skin/, beside the faces), as
  // the simulator finds it.
  EngineOptions o = options_;
  UseShippedSkinChart(&o.behaviour, face_photo_);
  return o;
}

void SessionController::OpenCameras(const OpenCvStereoSpec& spec, const QString& calibration) {
  const std::string c = calibration.toStdString();
  const EngineOptions options = LiveOptions();
  Open(tr("cameras"),
       [spec, c, options] { return std::make_unique<CameraSession>(spec, c, options); });
}

void SessionController::OpenHead(const QString& head_path) {
  const std::string p = head_path.toStdString();
  const EngineOptions options = LiveOptions();
  Open(tr("head %1").arg(head_path),
       [p, options] { return OpenLiveHead(PlanLiveHead(p, "vision"), options); });
  head_path_ = head_path;
}

void SessionController::Open(const QString& description, Factory factory) {
  Close();
  scenario_path_.clear();  // OpenScenario (OpenRecording, OpenHead) sets it (replay_dir_,
  replay_dir_.clear();     // head_path_) after this
  head_path_.clear();
  loading_ = true;
  const int generation = ++generation_;
  emit loadingStarted(description);
  QPointer<SessionController> self(this);
  // Building a session loads the face photo, the scenario and the first renders (or opens
  // devices): off the GUI thread, so the window stays live and shows progress.
  if (load_thread_.joinable()) load_thread_.join();
  load_thread_ = std::thread([self, generation, factory = std::move(factory)] {
    std::shared_ptr<Session> made;
    QString error;
    try {
      made = factory();
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    QObject* target = self.data();
    if (!target) return;
    QMetaObject::invokeMethod(
        target,
        [self, generation, made, error]() mutable {
          if (!self || generation != self->generation_) return;  // superseded or gone
          self->loading_ = false;
          if (!made) {
            AG_LOG(ERROR) << "cannot open: " << error.toStdString();
            emit self->openFailed(error);
            return;
          }
          self->session_ = std::move(made);
          self->StartRos2();  // before the runner: the bridge watches the engine from its start
          self->runner_ = std::make_unique<SessionRunner>(self->session_.get(), self->speed_);
          self->bridge_->SetFeed(SnapshotFeed::FromEngine(&self->session_->GetEngine()));
          self->last_mode_ = -1;
          AG_LOG(INFO) << "opened " << self->session_->Describe();
          emit self->sessionOpened(self->session_.get());
          emit self->manualChanged(false);
          emit self->torqueChanged(self->session_->GetEngine().TorqueOn());
        },
        Qt::QueuedConnection);
  });
}

void SessionController::Close() {
  if (!session_) return;
  StopRecording();
  emit sessionClosing();
  bridge_->SetFeed(SnapshotFeed());
  runner_.reset();  // joins the runner thread (and stops a live session)
  session_.reset();
  ros2_.reset();  // after the engine: nothing calls it any more
  ros2_status_.clear();
  manual_target_.reset();
  last_mode_ = -1;
}

void SessionController::SetRos2(const ros2::Ros2Options& options) {
  ros2_options_ = options;
  if (!options.enabled && ros2_) {
    ros2_.reset();
    ros2_status_.clear();
    AG_LOG(INFO) << "ROS 2 bridge closed";
  }
}

void SessionController::StartRos2() {
  ros2_.reset();
  ros2_status_.clear();
  if (!ros2_options_.enabled) return;
  try {
    ros2_ = std::make_unique<ros2::Ros2Bridge>(ros2_options_, session_.get());
    ros2_status_ = QString::fromStdString(ros2_->Describe());
    AG_LOG(INFO) << ros2_->Describe();
  } catch (const std::exception& e) {
    // The session runs on without the bridge; the status bar and the log say why.
    ros2_status_ = QString::fromStdString(e.what());
    AG_LOG(ERROR) << "ROS 2 bridge not started: " << e.what();
  }
  emit ros2Changed(ros2_status_, ros2_ != nullptr);
}

void SessionController::Play() {
  if (runner_) runner_->Play();
}
void SessionController::Pause() {
  if (runner_) runner_->Pause();
}
void SessionController::Step() {
  if (runner_) runner_->Step();
}

void SessionController::Stop() {
  if (!session_) return;
  if (runner_) runner_->Pause();
  session_->GetEngine().EmergencyStop();
  manual_target_ = session_->GetEngine().Controller().Setpoint();
  emit manualChanged(true);
}

void SessionController::SetManual(bool manual) {
  if (!session_) return;
  Engine& engine = session_->GetEngine();
  if (manual) {
    const auto latest = engine.Latest();
    manual_target_ = latest ? latest->joints : session_->HomeJoints();
    engine.SetManualTarget(manual_target_);
  } else {
    manual_target_.reset();
    engine.SetManualTarget(std::nullopt);
  }
  emit manualChanged(manual);
}

void SessionController::Jog(Joint joint, double delta_rad) {
  if (!session_ || !manual_target_) return;
  JointState target = *manual_target_;
  const JointLimit& limit = session_->Kinematics().Geometry().limits[static_cast<int>(joint)];
  target[joint] = std::clamp(target[joint] + delta_rad, limit.min_rad, limit.max_rad);
  manual_target_ = target;
  session_->GetEngine().SetManualTarget(target);
}

void SessionController::Home() {
  if (!session_ || !manual_target_) return;
  manual_target_ = session_->HomeJoints();
  session_->GetEngine().SetManualTarget(manual_target_);
}

void SessionController::SetTorque(bool on) {
  if (!session_) return;
  Engine& engine = session_->GetEngine();
  engine.SetTorque(on);
  if (on && engine.TorqueOn() && engine.Manual()) {
    manual_target_ = engine.ManualTarget();  // where the head stood when the torque came on
    emit manualChanged(true);
  }
  emit torqueChanged(engine.TorqueOn());
}

bool SessionController::ReconnectMotors() {
  if (!session_) return false;
  const bool ok = session_->GetEngine().ReconnectMotors();
  emit torqueChanged(session_->GetEngine().TorqueOn());
  return ok;
}

QString SessionController::StartRecording(const QString& dir, bool overwrite) {
  if (!session_) return tr("no session is open");
  if (recorder_) return tr("already recording into %1").arg(recording_dir_);
  if (dynamic_cast<ReplaySession*>(session_.get()))
    return tr("a replay is already a recording; record the scenario or the head itself");
  try {
    // Inputs first: the folder's old recording is removed when the writer is made, and the
    // scenario must not be one of its files.
    const sim::World* world = session_->GroundTruth();
    std::string scenario_text;
    if (world && !scenario_path_.isEmpty()) {
      std::error_code ec;
      if (std::filesystem::equivalent(scenario_path_.toStdString(),
                                      dir.toStdString() + "/scenario.json", ec))
        return tr("%1 is the scenario of this run; record into another folder").arg(scenario_path_);
      scenario_text = ReadBoundedText(scenario_path_.toStdString(), "scenario file");
    }
    auto writer = std::make_unique<RecordingWriter>(dir.toStdString(), overwrite);
    const ZoomCameraModel& camera = session_->Camera();
    if (!scenario_text.empty()) {
      // The truth the replay scores against: the scenario file this run was opened from.
      writer->WriteScenario(scenario_text, world->GetScenario().seed, camera.width, camera.height);
    } else {
      writer->WriteCameraModel(ZoomCameraToYamlString(camera), camera.width, camera.height);
      if (!session_->Cameras().Alike())
        writer->WriteRightCameraModel(ZoomCameraToYamlString(session_->Cameras().right));
      writer->WriteHeadKinematics(HeadGeometryToYamlString(session_->Kinematics().Geometry()));
    }
    recording_from_frame_ = session_->GetEngine().Frames();
    session_->GetEngine().SetRecorder(writer.get());
    recorder_ = std::move(writer);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  recording_dir_ = dir;
  AG_LOG(INFO) << "recording into " << dir.toStdString();
  emit recordingChanged(true);
  return QString();
}

std::uint64_t SessionController::StopRecording() {
  if (!recorder_) return 0;
  session_->GetEngine().SetRecorder(nullptr);  // waits for a frame being written
  const std::uint64_t frames = session_->GetEngine().Frames() - recording_from_frame_;
  recorder_.reset();
  AG_LOG(INFO) << "recorded " << frames << " frames into " << recording_dir_.toStdString();
  emit recordingChanged(false);
  return frames;
}

std::optional<SessionRunner::Mode> SessionController::Mode() const {
  if (!runner_) return std::nullopt;
  return runner_->GetMode();
}

void SessionController::PollMode() {
  if (!runner_) return;
  // The head may have changed hands outside this controller (a ROS 2 look_at, stop or resume;
  // an unattended reconnect): the panels follow the engine.
  if (session_) {
    Engine& engine = session_->GetEngine();
    const std::optional<JointState> held = engine.ManualTarget();
    if (held.has_value() != manual_target_.has_value()) {
      manual_target_ = held;
      emit manualChanged(held.has_value());
    } else if (held) {
      manual_target_ = held;  // a ROS look_at moved the hold: jog from there
    }
  }
  const int mode = static_cast<int>(runner_->GetMode());
  if (mode == last_mode_) return;
  last_mode_ = mode;
  emit modeChanged(mode);
  if (mode == static_cast<int>(SessionRunner::Mode::kFailed))
    emit runFailed(QString::fromStdString(runner_->Error()));
}

}  // namespace ag
