#include "core/pipeline/live_calibration_capture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/pipeline/dynamixel_head.h"
#include "core/pipeline/visca_zoom_head.h"
#include "core/sensors/opencv_camera_source.h"

namespace ag {
namespace {

std::string Degrees(const JointState& j) {
  char text[128];
  std::snprintf(text, sizeof text, "pan %.2f, tilt %.2f, vergence %.2f/%.2f deg",
                j.pan_rad * 180 / M_PI, j.tilt_rad * 180 / M_PI, j.left_vergence_rad * 180 / M_PI,
                j.right_vergence_rad * 180 / M_PI);
  return text;
}

double MaxDifference(const JointState& a, const JointState& b) {
  return (a.AsVector() - b.AsVector()).cwiseAbs().maxCoeff();
}

}  // namespace

bool LiveCaptureOptions::Check() const {
  return stations >= 1 && stations <= 1000 && flush_frames >= -1 && flush_frames <= 100 &&
         zoom_tolerance_rel > 0 && zoom_tolerance_rel < 0.5 && zoom_timeout_s > 0 &&
         zoom_timeout_s <= 600 && joint_still_rad > 0 && joint_still_rad < 0.1 && still_s >= 0 &&
         still_s <= 10 && move_timeout_s > 0 && move_timeout_s <= 600 && poll_s > 0 &&
         poll_s <= 1;
}

LiveCalibrationCapture::LiveCalibrationCapture(CameraSource* cameras, Clock* clock,
                                               MotorDriver* motors, ZoomDriver* zoom,
                                               BoardPlacer placer,
                                               const LiveCaptureOptions& options, bool live_cameras)
    : cameras_(cameras),
      clock_(clock),
      motors_(motors),
      zoom_(zoom),
      placer_(std::move(placer)),
      options_(options) {
  if (!cameras_ || !clock_) throw std::invalid_argument("live calibration: needs cameras and a clock");
  if (!options_.Check()) throw std::invalid_argument("live calibration: invalid capture options");
  flush_frames_ = options_.flush_frames >= 0 ? options_.flush_frames : live_cameras ? 4 : 0;
  if (motors_) {
    if (motors_->Status() != DriverStatus::kOk)
      throw std::runtime_error("live calibration: the motors are not ready: " +
                               motors_->StatusMessage());
    home_ = at_ = motors_->Read().position;
  }
}

void LiveCalibrationCapture::SetStationCount(int stations) {
  if (stations < 1 || stations > 1000)
    throw std::invalid_argument("live calibration: 1-1000 stations");
  options_.stations = stations;
}

void LiveCalibrationCapture::Sleep() { clock_->SleepUntil(clock_->NowSeconds() + options_.poll_s); }

void LiveCalibrationCapture::GoToStation(int station) {
  if (station < 0 || station >= options_.stations)
    throw std::invalid_argument("live calibration: no station " + std::to_string(station));
  if (home_ && MaxDifference(at_, *home_) > options_.joint_still_rad) MoveJoints(*home_);
  if (placer_) placer_(station, options_.stations);
  flush_ = true;
}

void LiveCalibrationCapture::SetZoom(double zoom) {
  if (!std::isfinite(zoom) || zoom < 1.0)
    throw std::invalid_argument("live calibration: zoom " + std::to_string(zoom));
  if (!zoom_) {
    if (std::abs(zoom - 1.0) > 1e-9)
      throw std::invalid_argument("live calibration: the head has no zoom driver, so only 1x "
                                  "can be calibrated (give --zooms 1, or a head file with a zoom)");
    return;
  }
  zoom_->CommandZoom(zoom);
  const double start = clock_->NowSeconds();
  double still_since = -1;
  for (;;) {
    if (zoom_->Status() != DriverStatus::kOk)
      throw std::runtime_error("live calibration: the zoom lens " +
                               std::string(zoom_->Status() == DriverStatus::kFault
                                               ? "reports a fault: "
                                               : "stopped answering: ") +
                               zoom_->StatusMessage());
    const double now = clock_->NowSeconds(), read = zoom_->Read().zoom;
    if (std::abs(read / zoom - 1.0) <= options_.zoom_tolerance_rel) {
      if (still_since < 0) still_since = now;
      // Held for two reading periods: a lens that only passes through the zoom is not there yet.
      if (now - still_since >= std::min(options_.still_s, 0.1)) break;
    } else {
      still_since = -1;
    }
    if (now - start > options_.zoom_timeout_s) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "live calibration: the zoom lens did not reach %.3gx within %.0f s (it reads "
                    "%.3gx)",
                    zoom, options_.zoom_timeout_s, read);
      const std::string status = zoom_->StatusMessage();
      throw std::runtime_error(std::string(text) + (status.empty() ? "" : ": " + status));
    }
    Sleep();
  }
  flush_ = true;
}

std::array<cv::Mat, 2> LiveCalibrationCapture::Grab() {
  const auto grab = [&]() {
    std::optional<StereoFrame> f = cameras_->Grab();
    if (!f) {
      const auto error = cameras_->Error();
      throw std::runtime_error("live calibration: " +
                               (error ? *error : cameras_->Describe() + ": no more frames") +
                               " (after " + std::to_string(frames_) + " views)");
    }
    return *f;
  };
  if (flush_)
    for (int i = 0; i < flush_frames_; ++i, ++dropped_) grab();
  flush_ = false;
  StereoFrame f = grab();
  ++frames_;
  return {f.left, f.right};
}

std::optional<JointState> LiveCalibrationCapture::MoveJoints(const JointState& target) {
  if (!motors_) return std::nullopt;
  if (!target.AllFinite()) throw std::invalid_argument("live calibration: a non-finite joint target");
  const JointState from = motors_->Read().position;
  motors_->CommandPosition(target);
  const double start = clock_->NowSeconds();
  JointState last = from;
  double still_since = start;
  for (;;) {
    Sleep();
    if (motors_->Status() != DriverStatus::kOk) {
      motors_->Stop();
      throw std::runtime_error("live calibration: the motors failed while moving to " +
                               Degrees(target) + ": " + motors_->StatusMessage());
    }
    const double now = clock_->NowSeconds();
    const JointState now_at = motors_->Read().position;
    if (MaxDifference(now_at, last) > options_.joint_still_rad) {
      still_since = now;
      last = now_at;
    }
    // Still long enough: where the head stopped (the target, or short of it at a joint limit,
    // which the safety layer clamps to: the reading is what counts).
    const bool near = MaxDifference(now_at, target) <= 0.01;
    if (now - still_since >= options_.still_s && (near || now - start >= 2 * options_.still_s)) {
      // Standing still where it started, far from the target: the command did not arrive or the
      // torque is off; a view there would carry the wrong joint state's meaning.
      if (!near && MaxDifference(now_at, from) <= options_.joint_still_rad &&
          MaxDifference(from, target) > 0.01) {
        motors_->Stop();
        throw std::runtime_error("live calibration: the head did not move toward " +
                                 Degrees(target) + " (it stays at " + Degrees(now_at) +
                                 "): a joint limit, or the torque off?");
      }
      at_ = now_at;
      break;
    }
    if (now - start > options_.move_timeout_s) {
      motors_->Stop();
      throw std::runtime_error("live calibration: the head did not stand still within " +
                               std::to_string(static_cast<int>(options_.move_timeout_s)) +
                               " s of moving to " + Degrees(target) + " (it reads " +
                               Degrees(now_at) + ")");
    }
  }
  flush_ = true;
  return at_;
}

std::optional<JointState> LiveCalibrationCapture::HomeJoints(int station) const {
  (void)station;
  return home_;
}

struct LiveCalibrationHead::Devices {
  std::unique_ptr<DynamixelHead> dynamixel;
  std::unique_ptr<SafeMotorDriver> safe;
  std::unique_ptr<ViscaZoomHead> visca;
  std::unique_ptr<OpenCvCameraSource> cameras;
  bool live = false;
};

LiveCalibrationHead::LiveCalibrationHead(const OpenCvStereoSpec& cameras,
                                         const LiveDevices& devices,
                                         const HeadKinematics& kinematics, double zoom_max,
                                         const JointState& emulator_joints)
    : d_(std::make_unique<Devices>()) {
  if (devices.motors.driver == "dynamixel") {
    d_->dynamixel = std::make_unique<DynamixelHead>(devices.motors, kinematics, &clock_,
                                                    emulator_joints, devices.dynamixel);
    d_->safe = std::make_unique<SafeMotorDriver>(&d_->dynamixel->Driver(), kinematics);
  } else if (devices.motors.driver != "simulated") {
    throw std::invalid_argument("live calibration: unknown motor driver '" +
                                devices.motors.driver + "'");
  }
  if (devices.zoom.driver == "visca") {
    d_->visca = std::make_unique<ViscaZoomHead>(devices.zoom, &clock_, 1.0,
                                                std::max(1.0, zoom_max), 1.0);
  } else if (devices.zoom.driver != "simulated") {
    throw std::invalid_argument("live calibration: unknown zoom driver '" + devices.zoom.driver +
                                "'");
  }
  // Frames as delivered: the calibration measures the camera at its own resolution.
  d_->cameras = std::make_unique<OpenCvCameraSource>(cameras, &clock_, Motors(), Zoom());
  d_->live = d_->cameras->Live();
}

LiveCalibrationHead::~LiveCalibrationHead() {
  // The head holds where it stands (torque stays on), the lens where it is.
  if (d_->safe) d_->safe->Stop();
}

CameraSource& LiveCalibrationHead::Cameras() { return *d_->cameras; }
MotorDriver* LiveCalibrationHead::Motors() { return d_->safe.get(); }
ZoomDriver* LiveCalibrationHead::Zoom() { return d_->visca ? &d_->visca->Driver() : nullptr; }
bool LiveCalibrationHead::LiveCameras() const { return d_->live; }

std::string LiveCalibrationHead::Describe() const {
  return d_->cameras->Describe() +
         (d_->dynamixel ? ", Dynamixel motors on " + d_->dynamixel->PortName() : ", a fixed head") +
         (d_->visca ? ", a VISCA zoom" : ", a fixed lens");
}

}  // namespace ag
