#include "core/pipeline/camera_session.h"

#include "core/geometry/camera_io.h"
#include "core/geometry/kinematics_io.h"
#include "core/util/check.h"

namespace ag {

CameraSession::CameraSession(const OpenCvStereoSpec& spec, const std::string& calibration_path,
                             const EngineOptions& options, const LiveDevices& devices,
                             const std::string& kinematics_path,
                             const std::string& right_calibration_path)
    : kinematics_(kinematics_path.empty() ? HeadGeometry::Default()
                                          : ReadHeadGeometryYaml(kinematics_path)),
      cameras_(calibration_path.empty() ? DefaultZoomCamera()
                                        : ReadZoomCameraYaml(calibration_path)),
      camera_path_(calibration_path),
      right_camera_path_(right_calibration_path),
      kinematics_path_(kinematics_path),
      devices_(devices) {
  if (!right_calibration_path.empty()) {
    cameras_.right = ReadZoomCameraYaml(right_calibration_path);
    // One frame size for both cameras (the source resizes both to it), one zoom range.
    const std::string mismatch = cameras_.Mismatch();
    THROW_CHECK_MSG(mismatch.empty(), right_calibration_path << ": " << mismatch);
  }
  THROW_CHECK_MSG(devices.gaze_source == "vision" || devices.gaze_source == "none",
                  "gaze source must be 'vision' or 'none', got '" << devices.gaze_source << "'");
  if (devices.motors.driver == "dynamixel") {
    dynamixel_ = std::make_unique<DynamixelHead>(devices.motors, kinematics_, &clock_, JointState(),
                                                 devices.dynamixel);
    motors_ = &dynamixel_->Driver();
  }
  ZoomDriver* zoom = nullptr;
  if (devices.zoom.driver == "visca") {
    visca_ = std::make_unique<ViscaZoomHead>(devices.zoom, &clock_, cameras_.left.zoom_min,
                                             cameras_.left.zoom_max, cameras_.left.zoom_min);
    zoom = &visca_->Driver();
  }
  EngineOptions o = options;
  if (devices.gaze_source == "vision") {
    if (o.behaviour.face_zoom_eye_px <= 0 && zoom) o.behaviour.face_zoom_eye_px = 60.0;
    gaze_ = std::make_unique<VisionGazeSource>(kinematics_, cameras_, devices.vision);
  } else {
    gaze_ = std::make_unique<NoGazeSource>();
  }
  exposure_latency_s_ = spec.exposure_latency_s;
  OpenCvStereoSpec s = spec;
  s.output_width = cameras_.left.width;
  s.output_height = cameras_.left.height;
  source_ = std::make_unique<OpenCvCameraSource>(s, &clock_, motors_, zoom, JointState(),
                                                 cameras_.left.zoom_min);
  engine_ = std::make_unique<Engine>(kinematics_, cameras_, source_.get(), motors_, gaze_.get(),
                                     &clock_, o);
  if (dynamixel_) source_->SetJointsAt([this](double t) { return engine_->Encoders().At(t); });
  if (zoom) engine_->SetZoomDriver(zoom);
}

CameraSession::~CameraSession() { engine_->Stop(); }

void CameraSession::StartLive() {
  // A frame's time is its grab's less the latency; a grab in the clock's first latency_s (a
  // session that opens its devices quickly) would be stamped before 0.
  clock_.SleepUntil(exposure_latency_s_);
  engine_->Start();
}

RunReport CameraSession::Report() const {
  RunReport report;
  report.scenario = source_->Describe();
  report.search = SearchMethodName(engine_->Options().behaviour.search);
  report.gaze_source = gaze_->Name();
  report.mode = "live";
  report.engine_camera = camera_path_.empty() ? "default" : camera_path_;
  report.engine_right_camera =
      !right_camera_path_.empty() ? right_camera_path_ : report.engine_camera;
  report.engine_kinematics = kinematics_path_.empty() ? "default" : kinematics_path_;
  report.frames = engine_->Frames();
  report.sim_s = clock_.NowSeconds();
  report.wall_s = clock_.NowSeconds();
  report.events = engine_->Events();
  report.scored = false;
  for (const auto& e : report.events) report.watchdog_holds += e.name == "watchdog_hold";
  report.safety_clamps = engine_->Safety().ClampedCommands();
  for (const auto& r : engine_->Searches()) {
    SearchEvaluation e;
    e.record = r;
    if (r.completed) e.t_search_s = r.t_found_s - r.t_steady_s;
    report.searches.push_back(e);
  }
  for (const DeviceState& d : Devices()) {
    if (d.role == "motors") report.motors = d.name, report.motor_status = d.status;
    if (d.role == "zoom") report.zoom = d.name, report.zoom_status = d.status;
    if (d.role == "cameras") report.cameras = d.name, report.camera_status = d.status;
  }
  return report;
}

std::vector<DeviceState> CameraSession::Devices() const {
  std::vector<DeviceState> d;
  if (dynamixel_)
    d.push_back(
        {"motors", "dynamixel:" + devices_.motors.port,
         DriverStatusText(dynamixel_->Driver().Status(), dynamixel_->Driver().StatusMessage())});
  else
    d.push_back({"motors", "none", "ok"});
  if (visca_)
    d.push_back({"zoom", "visca:" + devices_.zoom.port,
                 DriverStatusText(visca_->Driver().Status(), visca_->Driver().StatusMessage())});
  else
    d.push_back({"zoom", "none", "ok"});
  const auto error = source_->Error();
  d.push_back({"cameras", source_->Describe(),
               !error            ? "ok"
               : source_->Live() ? "disconnected: " + *error
                                 : "ended: " + *error});
  return d;
}

}  // namespace ag
