// Camera sources: where stereo frames come from (the simulator, OpenCV cameras and video files,
// recordings). Every frame carries the joint angles and zoom read at exposure time, so geometry
// computed from it matches what the cameras saw.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "core/geometry/head_kinematics.h"

namespace ag {

struct StereoFrame {
  std::uint64_t index = 0;
  double t_s = 0.0;     // exposure time on the engine's clock
  cv::Mat left, right;  // BGR 8-bit
  JointState joints;    // at exposure
  double zoom = 1.0;    // at exposure
  double grab_ms = 0.0;  // wall time the source took to deliver it (set by the engine)
};

// Not required to be thread-safe: one capture thread calls Grab.
class CameraSource {
 public:
  virtual ~CameraSource() = default;
  // The next frame: in stepped mode, the frame at the clock's present; in real time, blocks until
  // one is available. nullopt when the source has ended or failed (Error() says why).
  virtual std::optional<StereoFrame> Grab() = 0;
  virtual double FrameRateHz() const = 0;
  // When the next frame was exposed, on the engine's clock, for a source that knows it before
  // grabbing (a recording of a live session, whose frames came at irregular times); nullopt: the
  // stepped engine takes frames at k / FrameRateHz(). A source that gives times gives them for
  // every frame and strictly increasing, and after its last frame the time its end is noticed.
  virtual std::optional<double> NextFrameTime() const { return std::nullopt; }
  virtual std::string Describe() const = 0;
  virtual std::optional<std::string> Error() const { return std::nullopt; }
  // A camera device (not a file, a recording or the simulator): its end is a fault (unplugged or
  // failed), which the engine logs as cameras_lost.
  virtual bool Live() const { return false; }
};

}  // namespace ag
