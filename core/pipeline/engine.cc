#include "core/pipeline/engine.h"

#include <chrono>
#include <cmath>

#include "core/util/check.h"
#include "core/util/logging.h"

namespace ag {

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
      auto frame = e_->source_->Grab();
      if (!frame) {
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
      e_->ControlTick(e_->clock_->NowSeconds());
    }
  }

 private:
  Engine* e_;
};

Engine::Engine(const HeadKinematics& kinematics, const ZoomCameraModel& camera,
               CameraSource* source, MotorDriver* motors, GazeSource* gaze, Clock* clock,
               const EngineOptions& options)
    : kinematics_(kinematics),
      camera_(camera),
      source_(source),
      gaze_(gaze),
      clock_(clock),
      options_(options),
      safe_(motors, kinematics, options.safety),
      controller_(&safe_, options.control),
      behaviour_(kinematics, camera, options.behaviour) {
  THROW_CHECK_MSG(options_.Check(), "invalid engine options");
  THROW_CHECK_MSG(source_ && gaze_ && clock_,
                  "the engine needs a camera source, a gaze source and a clock");
}

Engine::~Engine() { Stop(); }

void Engine::Fail(const std::string& message) {
  AG_LOG(ERROR) << "engine error: " << message << "; stopping the motors";
  safe_.Stop();
  std::lock_guard<std::mutex> lock(behaviour_mutex_);
  behaviour_.AddEvent(clock_->NowSeconds(), "error", message);
}

void Engine::ProcessFrame(const StereoFrame& frame) {
  const auto start = std::chrono::steady_clock::now();
  auto snap = std::make_shared<Snapshot>();
  std::optional<JointState> target;
  {
    std::lock_guard<std::mutex> lock(behaviour_mutex_);
    const std::vector<GazeSample> gaze = gaze_->SamplesUntil(frame.t_s);
    target = behaviour_.OnFrame(frame, gaze);
    if (recorder_) recorder_->WriteGaze(gaze);
    if (!gaze.empty()) snap->gaze = gaze.back();
    snap->state = behaviour_.State();
    snap->sigma = behaviour_.Sigma();
    snap->zdf = behaviour_.LastZdf();
    snap->search_line = behaviour_.SearchLine();
    snap->fixation_target_m = behaviour_.FixationTarget();
    if (!behaviour_.Searches().empty()) snap->ncc_curve = behaviour_.Searches().back().ncc_curve;
    for (const auto& s : behaviour_.Searches())
      if (s.completed) snap->found_points_m.push_back(s.found_point_m);
  }
  if (target) controller_.SetTarget({*target, frame.t_s});
  snap->frame = frame.index;
  snap->t_s = frame.t_s;
  snap->left = frame.left;  // frames are never written again after capture
  snap->right = frame.right;
  snap->joints = frame.joints;
  snap->zoom = frame.zoom;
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
    recorder_->WriteFrame(
        frame, {BehaviourStateName(published->state), published->sigma.sigma_yaw_deg,
                published->sigma.sigma_pitch_deg, published->sigma.steady, published->zdf});
  }
  if (frame_callback_) frame_callback_(frame, *published);
}

void Engine::ControlTick(double t) {
  const double dt = last_tick_s_ < 0 ? 0.0 : t - last_tick_s_;
  last_tick_s_ = t;
  const int before = controller_.WatchdogEvents();
  controller_.Tick(t, dt);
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
  // Integer tick counting keeps the frame schedule exact over long runs.
  const long frame_every_ticks = std::max(1L, std::lround(frame_period / tick));
  long n = std::lround(clock->NowSeconds() / tick);
  try {
    for (;; ++n) {
      const double t = n * tick;
      if (t > until_s + 1e-9) break;
      clock->AdvanceTo(t);
      if (n % frame_every_ticks == 0) {
        auto frame = source_->Grab();
        if (!frame) break;
        ProcessFrame(*frame);
        if (stop_when && stop_when()) break;
      }
      ControlTick(t);
    }
  } catch (const std::exception& e) {
    Fail(e.what());
    throw;
  }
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

std::vector<SearchRecord> Engine::Searches() const {
  std::lock_guard<std::mutex> lock(behaviour_mutex_);
  return behaviour_.Searches();
}

}  // namespace ag
