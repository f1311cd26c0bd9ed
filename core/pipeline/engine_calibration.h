// What the engine believes about its cameras and its head when a calibration says otherwise than
// the session's own model: `run --camera/--kinematics`, a head file's calibration.camera and
// calibration.kinematics, `replay --camera/--kinematics`. The simulator renders, the motors move
// and the scoring measures with the truth; only the estimators (the Engine, its behaviour, the
// vision gaze source and face tracker) take these. Plain data, thread-safe to copy.
#pragma once

#include <optional>
#include <string>

#include "core/geometry/head_kinematics.h"
#include "core/geometry/stereo_zoom_camera.h"

namespace ag {

struct EngineCalibration {
  std::optional<ZoomCameraModel> camera;  // nullopt: the session's own camera (the truth)
  std::string camera_origin;              // the file `camera` was read from ("" when given in code)
  // The right camera's model: nullopt is `camera` when that is given (a head whose cameras are
  // taken as alike), else the session's own right camera.
  std::optional<ZoomCameraModel> right_camera;
  std::string right_camera_origin;
  std::optional<HeadGeometry> geometry;   // nullopt: the session's own head geometry
  std::string geometry_origin;            // the file `geometry` was read from

  // Reads the camera (ReadZoomCameraYaml) and head kinematics (ReadHeadGeometryYaml) files; an
  // empty path leaves that one to the session. Throws CheckError naming the file and the field.
  static EngineCalibration Load(const std::string& camera_path, const std::string& kinematics_path,
                                const std::string& right_camera_path = "");

  // The engine's cameras: `camera` (left) and `right_camera` as above, each of which must have
  // the resolution of the truth's camera (the images the source delivers), or the truth's.
  // Throws CheckError naming the file otherwise.
  StereoZoomCamera CamerasFor(const StereoZoomCamera& truth) const;
  // The engine's kinematics: `geometry` with the head where `truth` stands (its world_from_base),
  // or `truth` itself.
  HeadKinematics KinematicsFor(const HeadKinematics& truth) const;

  // For the run report: the file the engine's model came from, `fallback` when it is the
  // session's own, "given" when it was set in code.
  std::string CameraName(const std::string& fallback) const;
  // The right camera's: its file, else CameraName's (the left's file serves both), else fallback.
  std::string RightCameraName(const std::string& fallback) const;
  std::string KinematicsName(const std::string& fallback) const;
};

}  // namespace ag
