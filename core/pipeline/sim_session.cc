#include "core/pipeline/sim_session.h"

#include <chrono>
#include <filesystem>
#include <thread>

#include "core/sim/stereo_rig.h"
#include "core/util/check.h"

namespace ag {

SimSession::SimSession(sim::Scenario scenario, const std::string& face_photo_path,
                       const SimRunOptions& options)
    : world_(std::move(scenario), face_photo_path),
      options_(options),
      kinematics_(sim::ScenarioKinematics(world_.GetScenario())),
      cameras_(sim::ScenarioCameras(world_.GetScenario())),
      engine_kinematics_(options.calibration.KinematicsFor(kinematics_)),
      engine_cameras_(options.calibration.CamerasFor(cameras_)) {
  // Who gets the truth (kinematics_, cameras_) and who the engine's belief (engine_kinematics_,
  // engine_cameras_, which differ only with a calibration):
  //  - truth: the initial joints (where the scenario puts the head), the simulated motors and the
  //    Dynamixel head (the physical joints and their limits), the zoom drivers (the lens's
  //    range), the camera source (the simulator renders what the real head would see), the
  //    attention and face scoring (ground truth), the simulated gaze sensor (it measures the
  //    person, not the head).
  //  - belief: the Engine (its behaviour, IK, triangulation, searches and safety limits), the
  //    vision gaze source (face tracker and eye gaze), and Kinematics() / Cameras() (the GUI's
  //    drawing of estimates).
  UseShippedSkinChart(&options_.engine.behaviour, face_photo_path);
  if (options_.realtime) {
    clock_ = std::make_unique<RealTimeClock>();
  } else {
    clock_ = std::make_unique<VirtualClock>();
  }
  initial_ = sim::InitialJoints(world_, kinematics_);
  if (options_.motors.driver == "dynamixel") {
    THROW_CHECK_MSG(options_.motors.Emulated() || options_.realtime,
                    "motors dynamixel:" << options_.motors.port
                                        << " drive a device in real time: run in real time, or "
                                           "use dynamixel:emulated");
    dynamixel_ = std::make_unique<DynamixelHead>(options_.motors, kinematics_, clock_.get(),
                                                 initial_, options_.dynamixel);
    motors_ = &dynamixel_->Driver();
    if (!options_.motors.Emulated()) initial_ = motors_->Read().position;  // where it stands
    pan_limits_ = {options_.dynamixel.max_velocity_rad_s[0],
                   dxl::ServoPhysics().max_acceleration_rad_s2};
  } else {
    simulated_motors_ =
        std::make_unique<SimulatedMotorDriver>(kinematics_, MotorLimits(), clock_.get(), initial_);
    motors_ = simulated_motors_.get();
    pan_limits_ = {MotorLimits().max_velocity_rad_s[0], MotorLimits().max_acceleration_rad_s2[0]};
  }
  if (options_.zoom.driver == "visca") {
    THROW_CHECK_MSG(options_.realtime,
                    "a VISCA zoom (its driver answers on wall-clock time) "
                    "needs a real-time session");
    visca_ = std::make_unique<ViscaZoomHead>(options_.zoom, clock_.get(), cameras_.left.zoom_min,
                                             cameras_.left.zoom_max,
                                             world_.GetScenario().head.initial_zoom);
    zoom_ = &visca_->Driver();
  } else {
    simulated_zoom_ =
        std::make_unique<SimulatedZoomDriver>(cameras_.left.zoom_min, cameras_.left.zoom_max,
                                              clock_.get(), world_.GetScenario().head.initial_zoom);
    zoom_ = simulated_zoom_.get();
  }
  source_ = std::make_unique<sim::SimCameraSource>(world_, kinematics_, cameras_, motors_, zoom_,
                                                   clock_.get());
  THROW_CHECK_MSG(
      options_.gaze_source == "simulated" || options_.gaze_source == "vision",
      "gaze source must be 'simulated' or 'vision', got '" << options_.gaze_source << "'");
  if (options_.gaze_source == "vision") {
    if (options_.engine.behaviour.face_zoom_eye_px <= 0)
      options_.engine.behaviour.face_zoom_eye_px = 60.0;
    faces_ = std::make_unique<FaceAccumulator>(world_);
    auto vision =
        std::make_unique<VisionGazeSource>(engine_kinematics_, engine_cameras_, options_.vision);
    vision->SetObserver([this](const FaceObservation& o) {
      std::lock_guard<std::mutex> lock(attention_mutex_);
      faces_->Add(o);
    });
    gaze_ = std::move(vision);
  } else {
    gaze_ = std::make_unique<SimulatedGazeSource>(world_);
  }
  attention_ = std::make_unique<AttentionAccumulator>(world_, kinematics_, cameras_);
  engine_ = std::make_unique<Engine>(engine_kinematics_, engine_cameras_, source_.get(), motors_,
                                     gaze_.get(), clock_.get(), options_.engine);
  engine_->SetZoomDriver(zoom_);
  engine_->AddSnapshotObserver([this](const Snapshot& s) {
    if (auto a = AttentionSampleOf(s)) {
      std::lock_guard<std::mutex> lock(attention_mutex_);
      attention_->Add(*a);
    }
  });
}

SimSession::~SimSession() { engine_->Stop(); }

RunReport SimSession::Run() {
  const sim::Scenario& s = world_.GetScenario();
  const double until =
      options_.until_s > 0 ? std::min(options_.until_s, s.duration_s) : s.duration_s;
  auto done = [&] {
    if (!options_.stop_after_searches || options_.expected_searches <= 0) return false;
    const auto searches = engine_->Searches();
    int completed = 0;
    for (const auto& r : searches) completed += r.completed;
    return completed >= options_.expected_searches;
  };
  const auto start = std::chrono::steady_clock::now();
  if (options_.realtime) {
    engine_->Start();
    while (clock_->NowSeconds() < until && !done())
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    engine_->Stop();
  } else {
    engine_->RunStepped(static_cast<VirtualClock*>(clock_.get()), until, done);
  }
  wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Report();
}

std::string SimSession::Describe() const { return "scenario " + world_.GetScenario().name; }

double SimSession::DurationSeconds() const {
  const double d = world_.GetScenario().duration_s;
  return options_.until_s > 0 ? std::min(options_.until_s, d) : d;
}

double SimSession::FrameRateHz() const { return source_->FrameRateHz(); }

bool SimSession::Advance(double dt_s) {
  THROW_CHECK_MSG(!options_.realtime, "Advance needs a stepped session");
  const double until = DurationSeconds();
  const double now = clock_->NowSeconds();
  if (now >= until - 1e-9 || engine_->SourceEnded()) return false;
  const auto start = std::chrono::steady_clock::now();
  engine_->RunStepped(static_cast<VirtualClock*>(clock_.get()), std::min(until, now + dt_s));
  wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return clock_->NowSeconds() < until - 1e-9 && !engine_->SourceEnded();
}

void SimSession::StartLive() {
  THROW_CHECK_MSG(options_.realtime, "StartLive needs a real-time session");
  engine_->Start();
}

void SimSession::StopLive() { engine_->Stop(); }

RunReport SimSession::Report() const {
  const sim::Scenario& s = world_.GetScenario();
  RunReport report;
  report.wall_s = wall_s_;
  report.sim_s = clock_->NowSeconds();
  report.scenario = s.name;
  report.search = SearchMethodName(options_.engine.behaviour.search);
  report.gaze_source = gaze_->Name();
  report.mode = options_.realtime ? "realtime" : "stepped";
  report.engine_camera = options_.calibration.CameraName("scenario");
  report.engine_right_camera = options_.calibration.RightCameraName("scenario");
  report.engine_kinematics = options_.calibration.KinematicsName("scenario");
  report.frames = engine_->Frames();
  report.events = engine_->Events();
  report.watchdog_holds = 0;
  for (const auto& e : report.events) report.watchdog_holds += e.name == "watchdog_hold";
  report.safety_clamps = engine_->Safety().ClampedCommands();
  Summarise(world_, engine_->Searches(), &report);
  for (const DeviceState& d : Devices()) {
    if (d.role == "motors") report.motors = d.name, report.motor_status = d.status;
    if (d.role == "zoom") report.zoom = d.name, report.zoom_status = d.status;
    if (d.role == "cameras") report.cameras = d.name, report.camera_status = d.status;
  }
  std::lock_guard<std::mutex> lock(attention_mutex_);
  report.attention = attention_->Report(report.events, pan_limits_);
  if (faces_) report.face = faces_->Report();
  return report;
}

std::vector<DeviceState> SimSession::Devices() const {
  std::vector<DeviceState> d;
  if (dynamixel_)
    d.push_back(
        {"motors", "dynamixel:" + options_.motors.port,
         DriverStatusText(dynamixel_->Driver().Status(), dynamixel_->Driver().StatusMessage())});
  else
    d.push_back({"motors", "simulated", "ok"});
  if (visca_)
    d.push_back({"zoom", "visca:" + options_.zoom.port,
                 DriverStatusText(visca_->Driver().Status(), visca_->Driver().StatusMessage())});
  else
    d.push_back({"zoom", "simulated", "ok"});
  d.push_back({"cameras", "simulator", "ok"});
  return d;
}

}  // namespace ag
