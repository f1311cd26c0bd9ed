#include "core/pipeline/camera_session.h"

#include "core/geometry/camera_io.h"

namespace ag {

CameraSession::CameraSession(const OpenCvStereoSpec& spec, const std::string& calibration_path,
                             const EngineOptions& options)
    : camera_(calibration_path.empty() ? DefaultZoomCamera()
                                       : ReadZoomCameraYaml(calibration_path)) {
  source_ = std::make_unique<OpenCvCameraSource>(spec, &clock_, &motors_);
  engine_ = std::make_unique<Engine>(kinematics_, camera_, source_.get(), &motors_, &gaze_, &clock_,
                                     options);
}

CameraSession::~CameraSession() { engine_->Stop(); }

}  // namespace ag
