// The two cameras of a stereo head, each with its own zoom model. A calibrated pair differs by a
// few pixels of zoom centre and tenths of a percent of focal length, and the kinematic
// calibration fits the right camera's mount with the right camera's own model: projecting or
// triangulating the right image with the left camera's model puts that difference into every
// disparity. Built from one model, both cameras share it (a head whose cameras are taken as
// alike, the simulator's default). Plain values; thread-safe to share.
#pragma once

#include <string>

#include "core/geometry/camera_model.h"
#include "core/geometry/head_kinematics.h"

namespace ag {

struct StereoZoomCamera {
  ZoomCameraModel left, right;

  StereoZoomCamera() = default;
  // Both cameras alike. Implicit: a single model is a stereo camera of two alike cameras.
  StereoZoomCamera(const ZoomCameraModel& both) : left(both), right(both) {}  // NOLINT
  StereoZoomCamera(const ZoomCameraModel& l, const ZoomCameraModel& r) : left(l), right(r) {}

  const ZoomCameraModel& Of(Eye eye) const { return eye == Eye::kLeft ? left : right; }
  // Each camera's intrinsics at `zoom`, clamped to that camera's calibrated range.
  CameraIntrinsics AtZoom(Eye eye, double zoom) const;
  // True when the two models are the same (written once, shown once).
  bool Alike() const;
  // What keeps the two from serving one head ("" when nothing): another image size, or another
  // zoom range (both lenses take the same zoom command, so each model must cover every zoom the
  // head is driven to).
  std::string Mismatch() const;
};

}  // namespace ag
