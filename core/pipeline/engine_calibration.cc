#include "core/pipeline/engine_calibration.h"

#include "core/geometry/camera_io.h"
#include "core/geometry/kinematics_io.h"
#include "core/util/check.h"

namespace ag {

EngineCalibration EngineCalibration::Load(const std::string& camera_path,
                                          const std::string& kinematics_path) {
  EngineCalibration c;
  if (!camera_path.empty()) {
    c.camera = ReadZoomCameraYaml(camera_path);
    c.camera_origin = camera_path;
  }
  if (!kinematics_path.empty()) {
    c.geometry = ReadHeadGeometryYaml(kinematics_path);
    c.geometry_origin = kinematics_path;
  }
  return c;
}

ZoomCameraModel EngineCalibration::CameraFor(const ZoomCameraModel& truth) const {
  if (!camera) return truth;
  const std::string origin = camera_origin.empty() ? "the engine's camera model" : camera_origin;
  // The engine projects into the images the cameras deliver: a model of another size would
  // place every pixel wrong (a live session resizes frames to the model; a simulator or a
  // recording cannot).
  THROW_CHECK_MSG(camera->width == truth.width && camera->height == truth.height,
                  origin << ": the camera model is " << camera->width << "x" << camera->height
                         << " px, but the images are " << truth.width << "x" << truth.height
                         << " px");
  THROW_CHECK_MSG(camera->Check(), origin << ": the camera model is out of range");
  return *camera;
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

std::string EngineCalibration::KinematicsName(const std::string& fallback) const {
  if (!geometry) return fallback;
  return geometry_origin.empty() ? "given" : geometry_origin;
}

}  // namespace ag
