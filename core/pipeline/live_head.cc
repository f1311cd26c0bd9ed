#include "core/pipeline/live_head.h"

#include <stdexcept>

namespace ag {
namespace {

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
  for (const std::string& p : {head.camera_calibration, head.kinematics_calibration})
    if (!p.empty()) plan.inputs.push_back(p);
  if (!head.left || !head.right)
    throw std::invalid_argument(head_path +
                                ": a live session needs cameras.left and cameras.right");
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
  spec.frame_rate_hz = head.left->fps;
  spec.exposure_latency_s = head.left->latency_s;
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
                                         plan.devices);
}

}  // namespace ag
