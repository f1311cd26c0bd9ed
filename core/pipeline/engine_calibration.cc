#include "core/pipeline/engine_calibration.h"

#include "core/geometry/camera_io.h"
#include "core/geometry/kinematics_io.h"
#include "core/util/check.h"

namespace ag {

EngineCalibration EngineCalibration::Load(const std::string& camera_path,
                                          const std::string& kinematics_path,
                                          const std::string& right_camera_path) {
  EngineCalibration c;
  if (!camera_path.empty()) {
    c.camera = ReadZoomCameraYaml(camera_path);
    c.camera_origin = camera_path;
  }
  if (!right_camera_path.empty()) {
    c.right_camera = ReadZoomCameraYaml(right_camera_path);
    c.right_camera_origin = right_camera_path;
  }
  if (!kinematics_path.empty()) {
    c.geometry = ReadHeadGeometryYaml(kinematics_path);
    c.geometry_origin = kinematics_path;
  }
  return c;
}

namespace {

// `model`, checked against the images the truth's camera delivers.
ZoomCameraModel Checked(const ZoomCameraModel& model, const std::string& origin,
                        const ZoomCameraModel& truth) {
  // The engine projects into the images the cameras deliver: a model of another size would
  // place every pixel wrong (a live session resizes frames to the model; a simulator or a
  // recording cannot).
  THROW_CHECK_MSG(model.width == truth.width && model.height == truth.height,
                  origin << ": the camera model is " << model.width << "x" << model.height
                         << " px, but the images are " << truth.width << "x" << truth.height
                         << " px");
  THROW_CHECK_MSG(model.Check(), origin << ": the camera model is out of range");
  return model;
}

}  // namespace

StereoZoomCamera EngineCalibration::CamerasFor(const StereoZoomCamera& truth) const {
  StereoZoomCamera out = truth;
  if (camera)
    out.left = out.right = Checked(
        *camera, camera_origin.empty() ? "the engine's camera model" : camera_origin, truth.left);
  const std::string right_origin =
      right_camera_origin.empty() ? "the engine's right camera model" : right_camera_origin;
  if (right_camera) out.right = Checked(*right_camera, right_origin, truth.right);
  const std::string mismatch = out.Mismatch();
  THROW_CHECK_MSG(mismatch.empty(), (right_camera ? right_origin
                                                  : std::string("the engine's "
                                                                "cameras"))
                                        << ": " << mismatch);
  return out;
}

HeadKinematics EngineCalibration::KinematicsFor(const HeadKinematics& truth) const {
  if (!geometry) return truth;
  THROW_CHECK_MSG(geometry->Check(),
                  (geometry_origin.empty() ? "the engine's head geometry" : geometry_origin)
                      << ": the head geometry is out of range");
  return HeadKinematics(*geometry, truth.WorldFromBase());
}

std::string EngineCalibration::CameraName(const std::string& fallback) const {
  if (!camera) return fallback;
  return camera_origin.empty() ? "given" : camera_origin;
}

std::string EngineCalibration::RightCameraName(const std::string& fallback) const {
  if (!right_camera) return CameraName(fallback);
  return right_camera_origin.empty() ? "given" : right_camera_origin;
}

std::string EngineCalibration::KinematicsName(const std::string& fallback) const {
  if (!geometry) return fallback;
  return geometry_origin.empty() ? "given" : geometry_origin;
}

}  // namespace ag
