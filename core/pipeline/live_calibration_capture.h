// A real head as a calibration capture (core/calibration/procedure.h): real cameras (devices, video
// files or image sequences), the zoom lens and the motors, with an operator who places the board.
// At each station the head returns to where it stood when the capture began (its home) and the
// operator is asked to place the board and hold it still; each zoom is waited for until the lens
// reads it, each joint move until the encoders stand still; frames exposed before (a camera
// device's buffered frames) are dropped. Every wait has a timeout that names the device. No
// engine runs: the capture alone commands the head, through the safety layer. Not thread-safe.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/calibration/procedure.h"
#include "core/control/motor_driver.h"
#include "core/control/safety.h"
#include "core/pipeline/live_head.h"
#include "core/sensors/camera_source.h"
#include "core/util/clock.h"

namespace ag {

struct LiveCaptureOptions {
  int stations = 10;                   // board placements, 1-1000
  int flush_frames = -1;               // frames dropped after a move; -1: 4 for devices, 0 for files
  double zoom_tolerance_rel = 0.01;    // the lens reads the zoom within this fraction
  double zoom_timeout_s = 20.0;        // a VISCA lens runs end to end in about 3 s
  double joint_still_rad = 0.002;      // encoders within this (about one Dynamixel count) ...
  double still_s = 0.25;               // ... for this long: the head stands still
  double move_timeout_s = 15.0;
  double poll_s = 0.02;                // how often the encoders and the lens are read
  bool Check() const;
};

// Called at each station before its views: tells the operator what to do and returns when the
// board is in place (the CLI waits for Enter; a test returns at once). `station` counts from 0.
using BoardPlacer = std::function<void(int station, int count)>;

class LiveCalibrationCapture : public calib::CalibrationCapture {
 public:
  // `cameras` and `clock` must outlive this; `motors` and `zoom` may be null (a fixed head, a
  // fixed lens at 1x). `live_cameras`: camera devices (their buffered frames are flushed).
  // Throws std::invalid_argument on bad options.
  LiveCalibrationCapture(CameraSource* cameras, Clock* clock, MotorDriver* motors, ZoomDriver* zoom,
                         BoardPlacer placer, const LiveCaptureOptions& options, bool live_cameras);

  int StationCount() const override { return options_.stations; }
  // Homes the head (when it has motors), asks the operator to place the board.
  void GoToStation(int station) override;
  // Without a zoom driver only 1x is possible (std::invalid_argument otherwise). Throws
  // std::runtime_error when the lens does not read the zoom in time.
  void SetZoom(double zoom) override;
  // Throws std::runtime_error when the cameras deliver no frame (the source's error).
  std::array<cv::Mat, 2> Grab() override;
  // Moves and waits until the encoders stand still; throws std::runtime_error on a motor fault or
  // a timeout (after stopping the motors). nullopt without motors.
  std::optional<JointState> MoveJoints(const JointState& target) override;
  // Where the head stood when the capture began, for every station; nullopt without motors.
  std::optional<JointState> HomeJoints(int station) const override;

  // Another pass with its own number of stations (the kinematic placements after the views).
  void SetStationCount(int stations);
  int FramesGrabbed() const { return frames_; }
  int FramesDropped() const { return dropped_; }

 private:
  void Sleep();
  CameraSource* cameras_;
  Clock* clock_;
  MotorDriver* motors_;
  ZoomDriver* zoom_;
  BoardPlacer placer_;
  LiveCaptureOptions options_;
  int flush_frames_ = 0;
  bool flush_ = false;  // a move or a station since the last grab
  std::optional<JointState> home_;
  JointState at_;  // the last reading after a move
  int frames_ = 0, dropped_ = 0;
};

// A head's devices opened for calibration, without an engine: the cameras (frames as delivered),
// the Dynamixel motors behind the safety layer and the VISCA zoom of a live head plan (either may
// be absent). The real-time clock starts at construction. Throws as CameraSession does, naming
// the device that does not answer.
class LiveCalibrationHead {
 public:
  // `zoom_max`: the largest zoom the calibration asks for (the lens range commands are clamped
  // to); `kinematics`: the head whose joint limits the safety layer keeps; `emulator_joints`:
  // where in-process emulated servos (motors port "emulated") start.
  LiveCalibrationHead(const OpenCvStereoSpec& cameras, const LiveDevices& devices,
                      const HeadKinematics& kinematics, double zoom_max,
                      const JointState& emulator_joints = JointState());
  ~LiveCalibrationHead();

  CameraSource& Cameras();
  MotorDriver* Motors();  // null: a fixed head
  ZoomDriver* Zoom();     // null: a fixed lens
  Clock& GetClock() { return clock_; }
  bool LiveCameras() const;
  std::string Describe() const;

 private:
  struct Devices;
  RealTimeClock clock_;
  std::unique_ptr<Devices> d_;
};

}  // namespace ag
