// The Engine: capture -> vision/behaviour -> control, in two modes that run the same components.
//  - Stepped (deterministic): RunStepped advances a VirtualClock through two merged schedules,
//    control ticks at the control rate and frames at the camera's frame rate; the behaviour runs on
//    each frame, the controller on every tick. As fast as the CPU allows; same inputs, same
//    results.
//  - Threaded (real time): Start() runs a capture worker (frames into a one-slot drop-oldest
//  queue),
//    a vision worker (behaviour) and a control worker at a fixed rate on a real clock.
// Any worker's exception stops the motors, records an "error" event and ends the run.
#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/control/encoder_history.h"
#include "core/control/head_controller.h"
#include "core/pipeline/behaviour.h"
#include "core/pipeline/gaze_source.h"
#include "core/pipeline/snapshot.h"
#include "core/sensors/camera_source.h"
#include "core/sensors/recording.h"
#include "core/util/clock.h"
#include "core/util/latest_value.h"
#include "core/util/queues.h"
#include "core/util/worker.h"

namespace ag {

struct EngineOptions {
  BehaviourOptions behaviour;
  HeadControllerOptions control;
  SafetyOptions safety;
  double control_rate_hz = 100.0;  // the control loop's fixed rate (100-200 Hz)
  // Snapshots kept: 3 s at 30 Hz, ~40 MB of 320x240 images. The GUI polls it at 10 Hz and keeps
  // its own long chart series (widgets/core_bridge.h).
  std::size_t history = 90;
  bool Check() const;
};

class Engine {
 public:
  // `motors` is wrapped in the safety layer; nothing reaches it that the layer has not checked.
  Engine(const HeadKinematics& kinematics, const StereoZoomCamera& cameras, CameraSource* source,
         MotorDriver* motors, GazeSource* gaze, Clock* clock, const EngineOptions& options);
  ~Engine();

  // Stepped mode: every tick and frame in [now, until_s), then the clock stands at until_s; or
  // until the source ends, or stop_when() says so (checked after every frame). Calls resume where
  // the previous one stopped. Frames come at the source's fixed rate, or at the times its
  // NextFrameTime() gives (a recording's, each frame at its own time).
  void RunStepped(VirtualClock* clock, double until_s, const std::function<bool()>& stop_when = {});
  // Ends a RunStepped call in progress at its next tick or frame, and every later one at once:
  // for a front end closing a run, so that closing never waits for the rest of a long step.
  // Thread-safe; cannot be undone (the run stops part-way through a step).
  void InterruptStepped() { interrupted_ = true; }

  // The camera model and head kinematics the engine estimates with (what the session believes,
  // which with a calibration is not the simulator's truth). Fixed at construction; thread-safe.
  const StereoZoomCamera& Cameras() const { return cameras_; }
  const ZoomCameraModel& Camera() const { return cameras_.left; }
  const HeadKinematics& Kinematics() const { return kinematics_; }

  // Threaded real-time mode.
  void Start();
  void Stop();  // stops the workers, then the motors
  bool Running() const { return running_.load(); }
  // True once the source has delivered its last frame (stepped mode).
  bool SourceEnded() const { return source_ended_.load(); }

  // Manual mode (the operator jogs the head): while a manual target is set the behaviour is
  // suspended and the controller pursues that target instead, through the same safety layer and
  // watchdog. nullopt hands the head back to the behaviour. Thread-safe.
  // `owner` says who holds the head ("operator": the GUI, the CLI, a reconnect or torque-on;
  // "ros2": the ROS 2 bridge), so a remote command never releases a hold it did not make.
  // Thread-safe.
  void SetManualTarget(std::optional<JointState> target, const std::string& owner = "operator");
  bool Manual() const;
  std::optional<JointState> ManualTarget() const;
  // Who holds the head in manual mode ("" when the behaviour has it).
  std::string ManualOwner() const;
  // Stops the motors at once (the operator's stop button) and holds the head there in manual mode.
  // The hold is `owner`'s, unless the operator already held the head (then it stays theirs).
  void EmergencyStop(const std::string& owner = "operator");

  // The lens zoom the behaviour asks for goes here (not owned; none: the zoom is left alone).
  void SetZoomDriver(ZoomDriver* zoom) { zoom_ = zoom; }
  const EngineOptions& Options() const { return options_; }
  // The encoder readings of the real-time control loop (every tick), for the joint angles at a
  // frame's exposure. Empty in stepped mode. Thread-safe.
  const EncoderHistory& Encoders() const { return encoders_; }

  // Every frame and the gaze samples it used are written here (not owned; nullptr: stop). May be
  // called while the engine runs (the GUI's Record): it waits for a frame in progress, so a
  // recording holds whole frames and the writer is no longer used once this returns.
  void SetRecorder(RecordingWriter* recorder) {
    std::lock_guard<std::mutex> lock(recorder_mutex_);
    recorder_ = recorder;
  }
  // Called on the vision thread after each frame.
  void SetFrameCallback(std::function<void(const StereoFrame&, const Snapshot&)> callback) {
    frame_callback_ = std::move(callback);
  }

  // Also called on the vision thread after each frame, in the order added: the session's own
  // bookkeeping, a bridge to other processes (bridge/). The frame callback stays free for the
  // session's user. Add before the run starts (not thread-safe).
  void AddSnapshotObserver(std::function<void(const Snapshot&)> observer) {
    snapshot_observers_.push_back(std::move(observer));
  }
  // Called on the control thread after every control tick, in the order added, with the tick's
  // time (the engine's clock) and the encoders read then: nullptr while the motors are not OK
  // (in real time the reading is the one the engine keeps anyway; in stepped mode the motors are
  // read for the observers only). An observer may command the engine (SetManualTarget,
  // EmergencyStop): no lock is held. Add before the run starts (not thread-safe).
  void AddTickObserver(std::function<void(double t_s, const EncoderReading*)> observer) {
    tick_observers_.push_back(std::move(observer));
  }
  // An event from outside the behaviour (a bridge's command, a front end's action), logged with
  // the behaviour's own: in Events(), the report and the GUI's log. Thread-safe.
  void LogEvent(const std::string& name, const std::string& detail = "");

  std::shared_ptr<const Snapshot> Latest() const { return latest_.Get(); }
  std::vector<std::shared_ptr<const Snapshot>> History() const;
  std::vector<EngineEvent> Events() const;
  // The events from the `first`-th on (a follower's copy of only what is new). Thread-safe.
  std::vector<EngineEvent> EventsSince(std::size_t first) const;
  std::vector<SearchRecord> Searches() const;
  std::uint64_t Frames() const { return frames_.load(); }
  std::uint64_t ControlTicks() const { return control_ticks_.load(); }  // thread-safe
  const HeadController& Controller() const { return controller_; }
  const SafeMotorDriver& Safety() const { return safe_; }
  // Connects the motors again after a fault (logged as an event); true when they are back. The
  // controller then starts from where the head stands.
  bool ReconnectMotors();
  // Torque off: the joints go limp (the operator can move the head by hand) and the controller
  // sends nothing; on: the head holds where it then stands, in manual mode, until the operator
  // hands it back. Logged as torque_off / torque_on, or torque_failed with the driver's message.
  // False when the motors have no torque to switch or refused. Thread-safe.
  bool SetTorque(bool on);
  bool TorqueOn() const { return torque_on_.load(); }

 private:
  class CaptureWorker;
  class VisionWorker;
  class ControlWorker;
  std::optional<StereoFrame> TimedGrab();
  void ProcessFrame(const StereoFrame& frame);
  void ControlTick(double t_s);
  void Fail(const std::string& message);
  // The source gave no frame: the run's frames end. A live camera's end is a fault, logged as
  // cameras_lost with the source's error; the control loop goes on and its watchdog holds the head.
  void SourceStopped();
  void RecordingFailed(const std::string& why);  // with recorder_mutex_ held

  HeadKinematics kinematics_;
  StereoZoomCamera cameras_;
  CameraSource* source_;
  GazeSource* gaze_;
  Clock* clock_;
  EngineOptions options_;
  DriverStatus motor_status_ = DriverStatus::kOk;
  EncoderHistory encoders_;  // as last seen by the control loop
  SafeMotorDriver safe_;
  HeadController controller_;
  mutable std::mutex behaviour_mutex_;  // guards behaviour_ reads from other threads
  Behaviour behaviour_;
  LatestValue<Snapshot> latest_;
  mutable std::mutex history_mutex_;
  std::deque<std::shared_ptr<const Snapshot>> history_;
  std::function<void(const StereoFrame&, const Snapshot&)> frame_callback_;
  std::vector<std::function<void(const Snapshot&)>> snapshot_observers_;
  std::vector<std::function<void(double, const EncoderReading*)>> tick_observers_;
  std::mutex recorder_mutex_;  // held through each frame that may be recorded
  RecordingWriter* recorder_ = nullptr;
  ZoomDriver* zoom_ = nullptr;
  std::atomic<std::uint64_t> frames_{0};
  std::atomic<std::uint64_t> control_ticks_{0};
  std::atomic<bool> running_{false};
  std::atomic<bool> torque_on_{true};
  double last_tick_s_ = -1.0;
  long next_tick_ = -1;  // stepped mode: the next control tick and frame to run
  long next_frame_ = 0;
  std::optional<double> last_frame_s_;  // stepped mode: the last timed frame (NextFrameTime)
  mutable std::mutex manual_mutex_;
  std::optional<JointState> manual_target_;  // stepped mode: the next tick to run
  std::string manual_owner_;                 // who set manual_target_ ("" when none)
  std::atomic<bool> source_ended_{false};
  std::atomic<bool> interrupted_{false};
  OneSlotQueue<StereoFrame> frame_queue_;
  std::unique_ptr<CaptureWorker> capture_;
  std::unique_ptr<VisionWorker> vision_;
  std::unique_ptr<ControlWorker> control_;
};

}  // namespace ag
