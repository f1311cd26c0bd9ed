#include "core/pipeline/live_head.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/geometry/kinematics_io.h"

namespace ag {
namespace {

std::string Number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

bool DeviceIndex(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos && s.size() < 6;
}

}  // namespace

LiveHeadPlan PlanLiveHead(const std::string& head_path, const std::string& gaze_source) {
  LiveHeadPlan plan;
  plan.head = LoadHeadConfig(head_path);
  const HeadConfig& head = plan.head;
  plan.inputs = {head_path};
  for (const auto* c : {&head.left, &head.right})
    if (*c) plan.inputs.push_back((*c)->device);
  for (const std::string& p :
       {head.camera_calibration, head.right_camera_calibration, head.kinematics_calibration})
    if (!p.empty()) plan.inputs.push_back(p);
  if (!head.left || !head.right)
    throw std::invalid_argument(head_path +
                                ": a live session needs cameras.left and cameras.right");
  // The calibrated head geometry: read now, so that a bad file stops the session before any device
  // opens. The head file's motor limits narrow its joint limits (the Dynamixel driver keeps the
  // overlap), as they narrow the default geometry's.
  if (!head.kinematics_calibration.empty()) {
    plan.kinematics = ReadHeadGeometryYaml(head.kinematics_calibration);
    const char* names[kNumJoints] = {"pan", "tilt", "left_vergence", "right_vergence"};
    for (int i = 0; i < kNumJoints; ++i) {
      const auto& narrow = head.dynamixel.limits[i];
      const JointLimit& lim = plan.kinematics->limits[i];
      if (head.motors.driver == "dynamixel" && narrow &&
          !(std::max(narrow->min_rad, lim.min_rad) < std::min(narrow->max_rad, lim.max_rad)))
        throw std::invalid_argument(
            head_path + ": field 'motors." + names[i] + "': the limits [" +
            Number(narrow->min_rad * 180 / M_PI) + ", " + Number(narrow->max_rad * 180 / M_PI) +
            "] deg do not overlap the joint limits [" + Number(lim.min_rad * 180 / M_PI) + ", " +
            Number(lim.max_rad * 180 / M_PI) + "] deg of " + head.kinematics_calibration);
    }
  }
  OpenCvStereoSpec& spec = plan.cameras;
  if (DeviceIndex(head.left->device) && DeviceIndex(head.right->device)) {
    spec.kind = OpenCvStereoSpec::Kind::kTwoDevices;
    spec.left_device = std::stoi(head.left->device);
    spec.right_device = std::stoi(head.right->device);
  } else {
    spec.kind = OpenCvStereoSpec::Kind::kTwoFiles;
    spec.left_file = head.left->device;
    spec.right_file = head.right->device;
  }
  // One stereo frame has one time and one set of joint angles: the two cameras must agree.
  if (std::abs(head.left->fps - head.right->fps) > 1e-9)
    throw std::invalid_argument(head_path + ": cameras.left.fps " + Number(head.left->fps) +
                                " and cameras.right.fps " + Number(head.right->fps) +
                                " differ: a stereo pair runs at one rate");
  if (std::abs(head.left->latency_s - head.right->latency_s) > 1e-9)
    throw std::invalid_argument(head_path + ": cameras.left.latency_s " +
                                Number(head.left->latency_s) + " and cameras.right.latency_s " +
                                Number(head.right->latency_s) +
                                " differ: a stereo frame is stamped with one exposure time");
  spec.frame_rate_hz = head.left->fps;
  spec.exposure_latency_s = head.left->latency_s;
  const auto capture = [](const HeadCameraConfig& c) {
    CaptureSettings s;
    s.width = c.width;
    s.height = c.height;
    s.fps = c.fps;
    s.exposure = c.exposure;
    return s;
  };
  spec.left_capture = capture(*head.left);
  spec.right_capture = capture(*head.right);
  plan.devices.motors = head.motors;
  plan.devices.dynamixel = head.dynamixel;
  plan.devices.zoom = head.zoom;
  if (gaze_source != "vision" && gaze_source != "none")
    throw std::invalid_argument("the gaze source must be vision or none, got '" + gaze_source +
                                "'");
  plan.devices.gaze_source = gaze_source;
  return plan;
}

std::unique_ptr<CameraSession> OpenLiveHead(const LiveHeadPlan& plan,
                                            const EngineOptions& options) {
  return std::make_unique<CameraSession>(plan.cameras, plan.head.camera_calibration, options,
                                         plan.devices, plan.head.kinematics_calibration,
                                         plan.head.right_camera_calibration);
}

}  // namespace ag
