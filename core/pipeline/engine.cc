#include "core/pipeline/engine.h"

#include <chrono>
#include <cmath>

#include "core/util/check.h"
#include "core/util/logging.h"

namespace ag {
namespace {

HeadControllerOptions WithVelocityLimits(HeadControllerOptions o, const SafeMotorDriver& safe) {
  std::array<JointLimit, kNumJoints> limits;
  for (int j = 0; j < kNumJoints; ++j) limits[j] = safe.SafeRange(static_cast<Joint>(j));
  o.velocity_limits = limits;
  return o;
}

}  // namespace

bool EngineOptions::Check() const {
  return behaviour.Check() && control.Check() && safety.Check() && control_rate_hz >= 10 &&
         control_rate_hz <= 2000 && history > 0;
}

// Threaded mode workers. Each loop is wrapped by Worker: an exception ends up in Fail().
class Engine::CaptureWorker : public Worker {
 public:
  explicit CaptureWorker(Engine* e) : Worker("capture"), e_(e) {}
  ~CaptureWorker() override {
    Stop();
    Wait();
  }

 protected:
  void Run() override {
    const double period = 1.0 / e_->source_->FrameRateHz();
    double next = e_->clock_->NowSeconds();
    while (!IsStopped()) {
      BlockIfPaused();
      e_->clock_->SleepUntil(next);
      next += period;
      auto frame = e_->TimedGrab();
      if (!frame) {
        e_->SourceStopped();
        e_->frame_queue_.Close();
        return;
      }
      e_->frame_queue_.Push(std::move(*frame));
    }
  }

 private:
  Engine* e_;
};

class Engine::VisionWorker : public Worker {
 public:
  explicit VisionWorker(Engine* e) : Worker("vision"), e_(e) {}
  ~VisionWorker() override {
    Stop();
    Wait();
  }

 protected:
  void Run() override {
    while (!IsStopped()) {
      auto frame = e_->frame_queue_.Pop();
      if (!frame) return;  // the source ended
      e_->ProcessFrame(*frame);
    }
  }

 private:
  Engine* e_;
};

class Engine::ControlWorker : public Worker {
 public:
  explicit ControlWorker(Engine* e) : Worker("control"), e_(e) {}
  ~ControlWorker() override {
    Stop();
    Wait();
  }

 protected:
  void Run() override {
    const double period = 1.0 / e_->options_.control_rate_hz;
    double next = e_->clock_->NowSeconds();
    while (!IsStopped()) {
      e_->clock_->SleepUntil(next);
      next += period;
      const double t_s = e_->clock_->NowSeconds();
      e_->ControlTick(t_s);
      // In real time the encoders are read every tick and kept, so a camera frame can be given
      // the joint angles at its exposure (EncoderHistory), not at its grab.
      std::optional<EncoderReading> reading;
      if (e_->safe_.Status() == DriverStatus::kOk) {
        reading = e_->safe_.Read();
        e_->encoders_.Add(*reading);
      }
      for (const auto& observer : e_->tick_observers_) observer(t_s, reading ? &*reading : nullptr);
    }
  }

 private:
  Engine* e_;
};

Engine::Engine(const HeadKinematics& kinematics, const StereoZoomCamera& cameras,
               CameraSource* source, MotorDriver* motors, GazeSource* gaze, Clock* clock,
               const EngineOptions& options)
    : kinematics_(kinematics),
      cameras_(cameras),
      source_(source),
      gaze_(gaze),
      clock_(clock),
      options_(options),
      safe_(motors, kinematics, options.safety),
      controller_(&safe_, WithVelocityLimits(options.control, safe_)),
      behaviour_(kinematics, cameras, options.behaviour) {
  THROW_CHECK_MSG(options_.Check(), "invalid engine options");
  THROW_CHECK_MSG(source_ && gaze_ && clock_,
                  "the engine needs a camera source, a gaze source and a clock");
}

Engine::~Engine() { Stop(); }

void Engine::RecordingFailed(const std::string& why) {
  // A full disk or a removed folder ends the recording, not the run (recorder_mutex_ is held).
  AG_LOG(ERROR) << "recording stopped: " << why;
  recorder_ = nullptr;
  std::lock_guard<std::mutex> lock(behaviour_mutex_);
  behaviour_.AddEvent(clock_->NowSeconds(), "recording_failed", why);
}

void Engine::SourceStopped() {
  if (source_->Live()) {
    const std::string why = source_->Error().value_or(source_->Describe() + ": no more frames");
    AG_LOG(ERROR) << "cameras lost: " << why << "; the head holds where it is";
    std::lock_guard<std::mutex> lock(behaviour_mutex_);
    behaviour_.AddEvent(clock_->NowSeconds(), "cameras_lost", why);
  }
  source_ended_ = true;
}

void Engine::Fail(const std::string& message) {
  AG_LOG(ERROR) << "engine error: " << message << "; stopping the motors";
  safe_.Stop();
  std::lock_guard<std::mutex> lock(behaviour_mutex_);
  behaviour_.AddEvent(clock_->NowSeconds(), "error", message);
}

void Engine::ProcessFrame(const StereoFrame& frame) {
  const std::lock_guard<std::mutex> recording(recorder_mutex_);
  const auto start = std::chrono::steady_clock::now();
  auto snap = std::make_shared<Snapshot>();
  std::optional<JointTarget> target;
  std::optional<JointState> manual;
  std::string record_error;
  {
    std::lock_guard<std::mutex> lock(manual_mutex_);
    manual = manual_target_;
  }
  {
    std::lock_guard<std::mutex> lock(behaviour_mutex_);
    gaze_->OnFrame(frame);
    snap->face = gaze_->Face();
    const std::vector<GazeSample> gaze = gaze_->SamplesUntil(frame.t_s);
    const auto behaviour_start = std::chrono::steady_clock::now();
    if (manual) {
      target = JointTarget{*manual, frame.t_s};
    } else {
      target = behaviour_.OnFrame(frame, gaze);
    }
    snap->behaviour_ms = std::chrono::duration<double, std::milli>(
                             std::chrono::steady_clock::now() - behaviour_start)
                             .count();
    if (recorder_) {
      try {
        recorder_->WriteGaze(gaze);
      } catch (const std::exception& e) {
        record_error = e.what();  // reported below, outside behaviour_mutex_
      }
    }
    if (!gaze.empty()) snap->gaze = gaze.back();
    snap->state = behaviour_.State();
    snap->sigma = behaviour_.Sigma();
    snap->zdf = behaviour_.LastZdf();
    snap->search_line = behaviour_.SearchLine();
    snap->fixation_target_m = behaviour_.FixationTarget();
    if (!behaviour_.Searches().empty()) {
      snap->ncc_curve = behaviour_.Searches().back().ncc_curve;
      snap->last_line = behaviour_.Searches().back().line;
    }
    if (const auto face = behaviour_.Face()) snap->face_m = *face;
    for (const auto& s : behaviour_.Searches())
      if (s.completed) snap->found_points_m.push_back(s.found_point_m);
    if (const PersonTrack* p = behaviour_.Person()) snap->person = *p;
  }
  if (!record_error.empty()) RecordingFailed(record_error);
  if (target && !manual) {
    // The operator may have taken the head (stop, torque on, a reconnect) while this frame ran:
    // the manual target then stands, not this frame's behaviour target.
    std::lock_guard<std::mutex> lock(manual_mutex_);
    if (manual_target_) target.reset();
  }
  if (target) {
    target->t_s = frame.t_s;
    if (target->zoom && zoom_ && std::isfinite(*target->zoom)) zoom_->CommandZoom(*target->zoom);
    controller_.SetTarget(*target);
  }
  snap->frame = frame.index;
  snap->t_s = frame.t_s;
  snap->left = frame.left;  // frames are never written again after capture
  snap->right = frame.right;
  snap->joints = frame.joints;
  snap->zoom = frame.zoom;
  snap->grab_ms = frame.grab_ms;
  snap->vision_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::shared_ptr<const Snapshot> published = snap;
  latest_.Set(published);
  {
    std::lock_guard<std::mutex> lock(history_mutex_);
    history_.push_back(published);
    while (history_.size() > options_.history) history_.pop_front();
  }
  ++frames_;
  if (recorder_) {
    TelemetryExtras extras{BehaviourStateName(published->state),
                           published->sigma.sigma_yaw_deg,
                           published->sigma.sigma_pitch_deg,
                           published->sigma.steady,
                           published->zdf,
                           std::nullopt};
    if (const auto& p = published->person) {
      TelemetryExtras::Attention a;
      a.p_o_left = p->left.p_o;
      a.p_o_right = p->right.p_o;
      a.left_x_px = p->left.centroid_px.x();
      a.left_y_px = p->left.centroid_px.y();
      a.right_x_px = p->right.centroid_px.x();
      a.right_y_px = p->right.centroid_px.y();
      if (p->filtered_m)
        a.person_m = {{p->filtered_m->x(), p->filtered_m->y(), p->filtered_m->z()}};
      extras.attention = a;
    }
    try {
      recorder_->WriteFrame(frame, extras);
    } catch (const std::exception& e) {
      RecordingFailed(e.what());
    }
  }
  for (const auto& observer : snapshot_observers_) observer(*published);
  if (frame_callback_) frame_callback_(frame, *published);
}

void Engine::SetManualTarget(std::optional<JointState> target, const std::string& owner) {
  THROW_CHECK_MSG(!target || target->AllFinite(), "a manual target must be finite");
  bool changed = false;
  {
    std::lock_guard<std::mutex> lock(manual_mutex_);
    changed = manual_target_.has_value() != target.has_value();
    manual_target_ = target;
    manual_owner_ = target ? owner : std::string();
  }
  if (target) controller_.SetTarget({*target, clock_->NowSeconds()});
  if (changed) {
    std::lock_guard<std::mutex> lock(behaviour_mutex_);
    behaviour_.AddEvent(clock_->NowSeconds(), target ? "manual_on" : "manual_off",
                        owner == "operator" ? "" : owner);
  }
}

std::string Engine::ManualOwner() const {
  std::lock_guard<std::mutex> lock(manual_mutex_);
  return manual_owner_;
}

void Engine::LogEvent(const std::string& name, const std::string& detail) {
  std::lock_guard<std::mutex> lock(behaviour_mutex_);
  behaviour_.AddEvent(clock_->NowSeconds(), name, detail);
}

std::optional<JointState> Engine::ManualTarget() const {
  std::lock_guard<std::mutex> lock(manual_mutex_);
  return manual_target_;
}

bool Engine::Manual() const {
  std::lock_guard<std::mutex> lock(manual_mutex_);
  return manual_target_.has_value();
}

void Engine::EmergencyStop(const std::string& owner) {
  safe_.Stop();
  {
    std::lock_guard<std::mutex> lock(behaviour_mutex_);
    behaviour_.AddEvent(clock_->NowSeconds(), "emergency_stop",
                        owner == "operator" ? "stopped by the operator" : "stopped by " + owner);
  }
  // Hold where the head stopped, in manual mode, until the operator hands it back.
  const std::string holder = ManualOwner() == "operator" ? "operator" : owner;
  const JointState here = safe_.Read().position;
  if (here.AllFinite()) SetManualTarget(here, holder);
}

bool Engine::ReconnectMotors() {
  controller_.Restart();  // from where the head stands, not from the setpoint before the fault
  const bool ok = safe_.Reconnect();
  if (ok) {
    torque_on_ = true;  // connecting torques the servos on, each goal where it stands
    // Hold there, in manual mode, until the operator (or an unattended front end) hands the head
    // back: the fault may have left it anywhere, and the operator may have had the torque off.
    const JointState here = safe_.Read().position;
    if (here.AllFinite()) SetManualTarget(here);
  }
  std::lock_guard<std::mutex> lock(behaviour_mutex_);
  behaviour_.AddEvent(clock_->NowSeconds(), ok ? "motors_reconnected" : "motors_reconnect_failed",
                      ok ? "holding where the head stands (manual)" : safe_.StatusMessage());
  return ok;
}

bool Engine::SetTorque(bool on) {
  if (!on) torque_on_ = false;  // the control loop stops commanding before the joints go limp
  const bool ok = safe_.SetTorque(on);
  if (ok && on) {
    const JointState here = safe_.Read().position;
    controller_.Restart();
    if (here.AllFinite()) SetManualTarget(here);
    torque_on_ = true;
  }
  if (!ok && !on && safe_.Status() == DriverStatus::kOk) torque_on_ = true;  // nothing switched
  std::lock_guard<std::mutex> lock(behaviour_mutex_);
  if (ok)
    behaviour_.AddEvent(clock_->NowSeconds(), on ? "torque_on" : "torque_off",
                        on ? "holding where the head stands (manual)" : "the joints are free");
  else
    behaviour_.AddEvent(clock_->NowSeconds(), "torque_failed",
                        std::string(on ? "torque on: " : "torque off: ") +
                            (safe_.StatusMessage().empty() ? "these motors have no torque switch"
                                                           : safe_.StatusMessage()));
  return ok;
}

void Engine::ControlTick(double t) {
  const double dt = last_tick_s_ < 0 ? 0.0 : t - last_tick_s_;
  last_tick_s_ = t;
  const int before = controller_.WatchdogEvents();
  const DriverStatus status = safe_.Status();
  if (status != motor_status_) {
    // A motor fault: say which device and why, once per change; the driver itself sends nothing
    // more to a bus that is gone, and the servos that still answer hold their last goal.
    std::lock_guard<std::mutex> lock(behaviour_mutex_);
    behaviour_.AddEvent(t,
                        status == DriverStatus::kOk      ? "motors_ok"
                        : status == DriverStatus::kFault ? "motors_fault"
                                                         : "motors_disconnected",
                        safe_.StatusMessage());
    // Leaving OK: stop what still listens (a servo in velocity mode keeps no limits of its own).
    if (status != DriverStatus::kOk && motor_status_ == DriverStatus::kOk) safe_.Stop();
    // Back to OK (reconnected, or answering again): start from the encoders, not the old setpoint.
    if (status == DriverStatus::kOk) controller_.Restart();
    motor_status_ = status;
  }
  if (status == DriverStatus::kOk && torque_on_.load()) controller_.Tick(t, dt);
  ++control_ticks_;
  if (controller_.WatchdogEvents() != before && t > options_.control.watchdog_s) {
    std::lock_guard<std::mutex> lock(behaviour_mutex_);
    behaviour_.AddEvent(t, "watchdog_hold", "no fresh target");
  }
}

void Engine::RunStepped(VirtualClock* clock, double until_s,
                        const std::function<bool()>& stop_when) {
  THROW_CHECK_MSG(clock == clock_, "RunStepped needs the engine's own virtual clock");
  const double tick = 1.0 / options_.control_rate_hz;
  const double frame_period = 1.0 / source_->FrameRateHz();
  // Two exact schedules, merged: control ticks at n / rate and frames at k / frame rate (integer
  // counts, so neither drifts over long runs), or at the times the source gives (a recording of a
  // live session, whose frames came irregularly); on a tie the frame goes first. A call resumes
  // where the previous one stopped, so a run advanced in pieces (the GUI's play, pause and step)
  // is the same as one call. Events run in [now, until_s); the clock ends at until_s.
  if (next_tick_ < 0) {
    next_tick_ = static_cast<long>(std::ceil(clock->NowSeconds() / tick - 1e-9));
    next_frame_ = static_cast<long>(std::ceil(clock->NowSeconds() / frame_period - 1e-9));
  }
  long& n = next_tick_;
  long& k = next_frame_;
  try {
    while (!interrupted_.load()) {
      const std::optional<double> timed = source_->NextFrameTime();
      const double t_tick = n * tick, t_frame = timed ? *timed : k * frame_period;
      if (timed) {
        // The clock never runs back: a source's times must increase, and a first call must not
        // start after its first frame (a microsecond of slack: the clock rounds until_s to ns).
        THROW_CHECK_MSG(std::isfinite(t_frame) && (!last_frame_s_ || t_frame > *last_frame_s_) &&
                            t_frame >= clock->NowSeconds() - 1e-6,
                        source_->Describe() << ": a frame at " << t_frame
                                            << " s, not after the previous frame and the clock ("
                                            << clock->NowSeconds() << " s)");
      }
      if (std::min(t_tick, t_frame) >= until_s - 1e-9) {  // [now, until): until is the next call's
        if (std::isfinite(until_s)) clock->AdvanceTo(std::max(clock->NowSeconds(), until_s));
        break;
      }
      if (t_frame <= t_tick + 1e-12) {
        clock->AdvanceTo(t_frame);
        ++k;
        if (timed) last_frame_s_ = t_frame;
        auto frame = TimedGrab();
        if (!frame) {
          SourceStopped();
          break;
        }
        ProcessFrame(*frame);
        if (stop_when && stop_when()) break;
      } else {
        clock->AdvanceTo(t_tick);
        ++n;
        ControlTick(t_tick);
        if (!tick_observers_.empty()) {
          std::optional<EncoderReading> reading;
          if (safe_.Status() == DriverStatus::kOk) reading = safe_.Read();
          for (const auto& observer : tick_observers_)
            observer(t_tick, reading ? &*reading : nullptr);
        }
      }
    }
  } catch (const std::exception& e) {
    Fail(e.what());
    throw;
  }
}

std::optional<StereoFrame> Engine::TimedGrab() {
  const auto start = std::chrono::steady_clock::now();
  auto frame = source_->Grab();
  if (frame)
    frame->grab_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return frame;
}

void Engine::Start() {
  THROW_CHECK_MSG(!running_.load(), "the engine is already running");
  running_ = true;
  capture_ = std::make_unique<CaptureWorker>(this);
  vision_ = std::make_unique<VisionWorker>(this);
  control_ = std::make_unique<ControlWorker>(this);
  for (Worker* w : {static_cast<Worker*>(capture_.get()), static_cast<Worker*>(vision_.get()),
                    static_cast<Worker*>(control_.get())}) {
    w->SetErrorCallback([this](const std::string& message) { Fail(message); });
    w->Start();
  }
}

void Engine::Stop() {
  if (!running_.exchange(false)) return;
  frame_queue_.Close();
  capture_.reset();
  vision_.reset();
  control_.reset();
  safe_.Stop();
}

std::vector<std::shared_ptr<const Snapshot>> Engine::History() const {
  std::lock_guard<std::mutex> lock(history_mutex_);
  return {history_.begin(), history_.end()};
}

std::vector<EngineEvent> Engine::Events() const {
  std::lock_guard<std::mutex> lock(behaviour_mutex_);
  return behaviour_.Events();
}

std::vector<EngineEvent> Engine::EventsSince(std::size_t first) const {
  std::lock_guard<std::mutex> lock(behaviour_mutex_);
  const std::vector<EngineEvent>& all = behaviour_.Events();
  if (first >= all.size()) return {};
  return std::vector<EngineEvent>(all.begin() + static_cast<std::ptrdiff_t>(first), all.end());
}

std::vector<SearchRecord> Engine::Searches() const {
  std::lock_guard<std::mutex> lock(behaviour_mutex_);
  return behaviour_.Searches();
}

}  // namespace ag
