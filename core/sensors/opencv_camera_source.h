// Real cameras and video files through OpenCV: two device indices, two video files, or one
// side-by-side stream (left half, right half). Frames are timestamped on the engine's clock; the
// joint state and zoom come from the motor and zoom drivers when attached, else they are the fixed
// head state given at construction. A device or file that cannot be opened is a CheckError naming
// it; a stream that ends or fails ends the source (Error() says why).
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/control/motor_driver.h"
#include "core/sensors/camera_source.h"
#include "core/util/clock.h"

namespace ag {

// What to ask a camera device for (a head file's cameras.left/right); 0 / negative: leave it.
// Not applied to video files. The device may deliver something else: a warning names both.
struct CaptureSettings {
  int width = 0, height = 0;  // px
  double fps = 0;             // frames per second
  double exposure = -1;       // the driver's exposure value (manual exposure); -1: automatic
};

struct OpenCvStereoSpec {
  enum class Kind { kTwoDevices, kTwoFiles, kSideBySide };
  Kind kind = Kind::kTwoDevices;
  int left_device = 0, right_device = 1;
  std::string left_file,
      right_file;               // kTwoFiles; kSideBySide uses left_file (a file or a device "N")
  double frame_rate_hz = 30.0;  // used when the stream does not report one
  // The camera model's image size: frames of another size with the same aspect ratio (within
  // 1 %) are resized to it (a calibration at 320x240 on a camera delivering 640x480); another
  // aspect ratio is an error naming both sizes. 0: frames as delivered.
  int output_width = 0, output_height = 0;
  // From the exposure to the frame's grab: the frame's time is the grab's less this, and its joint
  // angles are looked up at that time (SetJointsAt). USB cameras: about one frame period.
  double exposure_latency_s = 0.0;
  CaptureSettings left_capture, right_capture;  // for camera devices (right: kTwoDevices/Files)
};

// The cameras as one text, as the GUI's Cameras... dialog and `calibrate --cameras` take them:
// two device numbers "0,1", two video files or image sequences "left.avi,right.avi" (an image
// sequence is a printf pattern, "left_%04d.png", numbered from 0 or 1 without gaps), or one
// side-by-side stream (a file or a device number). Throws std::invalid_argument when empty or
// with more than two parts.
OpenCvStereoSpec ParseCameraSpec(const std::string& text);

class OpenCvCameraSource : public CameraSource {
 public:
  OpenCvCameraSource(const OpenCvStereoSpec& spec, Clock* clock, MotorDriver* motors = nullptr,
                     ZoomDriver* zoom = nullptr, const JointState& fixed_joints = JointState(),
                     double fixed_zoom = 1.0);
  std::optional<StereoFrame> Grab() override;
  double FrameRateHz() const override { return frame_rate_hz_; }
  std::string Describe() const override { return description_; }
  std::optional<std::string> Error() const override;  // thread-safe
  bool Live() const override { return live_; }
  // The joint angles at a time (the engine's EncoderHistory); when it has none, the motors are
  // read at the grab. Set before the first Grab.
  void SetJointsAt(std::function<std::optional<JointState>(double)> joints_at) {
    joints_at_ = std::move(joints_at);
  }

 private:
  std::function<std::optional<JointState>(double)> joints_at_;
  OpenCvStereoSpec spec_;
  Clock* clock_;
  MotorDriver* motors_;
  ZoomDriver* zoom_;
  JointState fixed_joints_;
  double fixed_zoom_;
  cv::VideoCapture left_, right_;
  double frame_rate_hz_ = 30.0;
  bool live_ = false;  // camera devices (an index or a device node), not video files
  std::string description_;
  void SetError(const std::string& message);
  mutable std::mutex error_mutex_;
  std::optional<std::string> error_;
  std::uint64_t next_index_ = 0;
};

}  // namespace ag
