// A whole simulated run, assembled: the world of a scenario, its head and camera, simulated
// motors, zoom and gaze sensor, the simulator camera source and the engine, on a virtual clock
// (stepped) or the real clock (threaded). The CLI's `run`, the GUI and the scenario tests use it.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "core/control/simulated_motor_driver.h"
#include "core/pipeline/attention_report.h"
#include "core/pipeline/engine_calibration.h"
#include "core/pipeline/dynamixel_head.h"
#include "core/pipeline/engine.h"
#include "core/pipeline/face_report.h"
#include "core/pipeline/report.h"
#include "core/pipeline/session.h"
#include "core/pipeline/visca_zoom_head.h"
#include "core/pipeline/vision_gaze_source.h"
#include "core/sim/sim_camera_source.h"

namespace ag {

struct SimRunOptions {
  EngineOptions engine;
  bool realtime = false;             // threaded real-time mode instead of stepped
  double until_s = -1.0;             // stop here (-1: the scenario's duration)
  bool stop_after_searches = false;  // end once every planned search has had time to finish
  int expected_searches = 0;  // with stop_after_searches: end after this many completed searches
  // "simulated": the simulated gaze sensor; "vision": gaze from the images (face tracker and eye
  // gaze), with the face zoom on (BehaviourOptions::face_zoom_eye_px, 60 px if unset).
  std::string gaze_source = "simulated";
  VisionGazeOptions vision;
  // The motors: the simulated driver, or Dynamixel servos through the real driver and protocol
  // (port "emulated": the servo emulator in this process; a device path needs `realtime`).
  MotorSpec motors;
  DynamixelHeadOptions dynamixel;  // the servos' directions, offsets, limits (a head file)
  // The zoom: simulated, or a VISCA camera (needs `realtime`; "emulated": the FCB emulator).
  ZoomSpec zoom;
  // What the engine believes (`run --camera/--kinematics`, a head file's calibration): empty, the
  // scenario's true camera and head. The simulator, the motors and the scoring keep the truth.
  // The camera's resolution must be the scenario's.
  EngineCalibration calibration;
};

class SimSession : public Session {
 public:
  SimSession(sim::Scenario scenario, const std::string& face_photo_path,
             const SimRunOptions& options);
  ~SimSession() override;

  // Runs to the end and returns the scored report.
  RunReport Run();
  // The report of the run so far (after Advance calls).
  RunReport Report() const;
  std::vector<DeviceState> Devices() const override;

  Engine& GetEngine() override { return *engine_; }
  std::string Describe() const override;
  bool Stepped() const override { return !options_.realtime; }
  bool Advance(double dt_s) override;
  void StartLive() override;
  void StopLive() override;
  double NowSeconds() const override { return clock_->NowSeconds(); }
  double DurationSeconds() const override;
  double FrameRateHz() const override;
  // What the engine works with (the GUI draws the engine's estimates with these): the
  // calibration's camera and head when SimRunOptions::calibration gives them, else the truth.
  const HeadKinematics& Kinematics() const override { return engine_kinematics_; }
  const StereoZoomCamera& Cameras() const override { return engine_cameras_; }
  // The scenario's true head and camera: what the simulator renders with and the scoring uses.
  const HeadKinematics& TrueKinematics() const { return kinematics_; }
  const ZoomCameraModel& TrueCamera() const { return cameras_.left; }
  const StereoZoomCamera& TrueCameras() const { return cameras_; }
  JointState HomeJoints() const override { return initial_; }
  const sim::World* GroundTruth() const override { return &world_; }

  const sim::World& World() const { return world_; }
  MotorDriver& Motors() { return *motors_; }
  // The Dynamixel head with `--motors dynamixel:...` (null with the simulated motors).
  DynamixelHead* Dynamixel() { return dynamixel_.get(); }
  ViscaZoomHead* Visca() { return visca_.get(); }
  void SetFrameCallback(std::function<void(const StereoFrame&, const Snapshot&)> callback) {
    engine_->SetFrameCallback(std::move(callback));
  }

 private:
  sim::World world_;
  SimRunOptions options_;
  HeadKinematics kinematics_;  // the truth
  StereoZoomCamera cameras_;   // the truth
  HeadKinematics engine_kinematics_;
  StereoZoomCamera engine_cameras_;
  JointState initial_;
  double wall_s_ = 0.0;
  std::unique_ptr<Clock> clock_;
  std::unique_ptr<SimulatedMotorDriver> simulated_motors_;
  std::unique_ptr<DynamixelHead> dynamixel_;
  MotorDriver* motors_ = nullptr;  // one of the two
  PanLimits pan_limits_;
  std::unique_ptr<SimulatedZoomDriver> simulated_zoom_;
  std::unique_ptr<ViscaZoomHead> visca_;
  ZoomDriver* zoom_ = nullptr;  // one of the two
  std::unique_ptr<sim::SimCameraSource> source_;
  std::unique_ptr<GazeSource> gaze_;
  std::unique_ptr<Engine> engine_;
  // The report's per-frame scores, accumulated in constant memory (an hour-long run keeps no
  // per-frame list); fed from the engine's thread, read by Report().
  mutable std::mutex attention_mutex_;
  std::unique_ptr<AttentionAccumulator> attention_;
  std::unique_ptr<FaceAccumulator> faces_;  // with vision gaze
};

}  // namespace ag
