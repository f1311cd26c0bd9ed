// Real cameras (or video files) through OpenCV, live: the engine's threaded real-time workers, a
// camera calibration (OpenCV YAML, or the default 320x240 model), and the head's devices: the
// Dynamixel motors and VISCA zoom of a head file (docs/devices.md), or without them a fixed head.
// The gaze comes from the images (the face tracker and eye gaze, as `--gaze-source vision` in the
// simulator) unless `gaze_source` is "none"; attention needs the skin chart in the engine options.
// Frames are resized to the calibration's size when only the resolution differs.
#pragma once

#include <memory>
#include <string>

#include "core/control/held_motor_driver.h"
#include "core/pipeline/dynamixel_head.h"
#include "core/pipeline/gaze_source.h"
#include "core/pipeline/report.h"
#include "core/pipeline/session.h"
#include "core/pipeline/visca_zoom_head.h"
#include "core/pipeline/vision_gaze_source.h"
#include "core/sensors/opencv_camera_source.h"
#include "core/util/clock.h"

namespace ag {

// No gaze measurements at all.
class NoGazeSource : public GazeSource {
 public:
  std::vector<GazeSample> SamplesUntil(double) override { return {}; }
  std::string Name() const override { return "none"; }
};

// The devices of a live session (all simulated-free: "simulated" here means none attached).
struct LiveDevices {
  MotorSpec motors;                    // "simulated": no motors, a fixed head
  DynamixelHeadOptions dynamixel;      // with motors "dynamixel"
  ZoomSpec zoom;                       // "simulated": a fixed zoom of 1
  std::string gaze_source = "vision";  // "vision" or "none"
  VisionGazeOptions vision;
};

class CameraSession : public Session {
 public:
  // Throws CheckError naming the device or file that cannot be opened, or the calibration file;
  // std::runtime_error / LinkError naming the servo or camera port that does not answer.
  // `calibration_path` empty: the default camera model; `right_calibration_path` the right
  // camera's when it differs (empty: `calibration_path`'s serves both). `kinematics_path` (a
  // head kinematics file, docs/file_formats.md) empty: the default head geometry; the motors'
  // configured limits (LiveDevices::dynamixel) narrow its joint limits and must lie within them.
  CameraSession(const OpenCvStereoSpec& spec, const std::string& calibration_path,
                const EngineOptions& options, const LiveDevices& devices = {},
                const std::string& kinematics_path = "",
                const std::string& right_calibration_path = "");
  ~CameraSession() override;

  Engine& GetEngine() override { return *engine_; }
  std::string Describe() const override { return source_->Describe(); }
  bool Stepped() const override { return false; }
  bool Advance(double) override { return false; }
  // Starts the engine once the clock has passed the cameras' latency, so that no frame is stamped
  // before 0 (a recording's times are 0 to 1e7 s; its replay's clock starts at 0).
  void StartLive() override;
  void StopLive() override { engine_->Stop(); }
  double NowSeconds() const override { return clock_.NowSeconds(); }
  double FrameRateHz() const override { return source_->FrameRateHz(); }
  const HeadKinematics& Kinematics() const override { return kinematics_; }
  const StereoZoomCamera& Cameras() const override { return cameras_; }
  // The report so far: unscored (no ground truth), with the devices' status.
  RunReport Report() const;
  std::vector<DeviceState> Devices() const override;
  std::optional<std::string> SourceError() const { return source_->Error(); }

 private:
  HeadKinematics kinematics_;
  StereoZoomCamera cameras_;
  std::string camera_path_, right_camera_path_, kinematics_path_;  // "" for the defaults
  RealTimeClock clock_;
  LiveDevices devices_;
  HeldMotorDriver held_;
  std::unique_ptr<DynamixelHead> dynamixel_;
  std::unique_ptr<ViscaZoomHead> visca_;
  MotorDriver* motors_ = &held_;
  double exposure_latency_s_ = 0.0;
  std::unique_ptr<GazeSource> gaze_;
  std::unique_ptr<OpenCvCameraSource> source_;
  std::unique_ptr<Engine> engine_;
};

}  // namespace ag
