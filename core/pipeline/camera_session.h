// Real cameras (or video files) through OpenCV, live: the engine's threaded real-time workers, a
// camera calibration (OpenCV YAML, or the default 320x240 model), and without motors attached a
// fixed head. Until vision gaze lands (the face tracker) the gaze source is empty, so the behaviour
// stays in Idle and the operator can watch the cameras and jog nothing; a head with motors plugs
// its MotorDriver in here.
#pragma once

#include <memory>
#include <string>

#include "core/control/held_motor_driver.h"
#include "core/pipeline/gaze_source.h"
#include "core/pipeline/session.h"
#include "core/sensors/opencv_camera_source.h"
#include "core/util/clock.h"

namespace ag {

// No gaze measurements at all.
class NoGazeSource : public GazeSource {
 public:
  std::vector<GazeSample> SamplesUntil(double) override { return {}; }
  std::string Name() const override { return "none"; }
};

class CameraSession : public Session {
 public:
  // Throws CheckError naming the device or file that cannot be opened, or the calibration file.
  // `calibration_path` empty: the default camera model.
  CameraSession(const OpenCvStereoSpec& spec, const std::string& calibration_path,
                const EngineOptions& options);
  ~CameraSession() override;

  Engine& GetEngine() override { return *engine_; }
  std::string Describe() const override { return source_->Describe(); }
  bool Stepped() const override { return false; }
  bool Advance(double) override { return false; }
  void StartLive() override { engine_->Start(); }
  void StopLive() override { engine_->Stop(); }
  double NowSeconds() const override { return clock_.NowSeconds(); }
  double FrameRateHz() const override { return source_->FrameRateHz(); }
  const HeadKinematics& Kinematics() const override { return kinematics_; }
  const ZoomCameraModel& Camera() const override { return camera_; }

 private:
  HeadKinematics kinematics_;
  ZoomCameraModel camera_;
  RealTimeClock clock_;
  HeldMotorDriver motors_;
  NoGazeSource gaze_;
  std::unique_ptr<OpenCvCameraSource> source_;
  std::unique_ptr<Engine> engine_;
};

}  // namespace ag
