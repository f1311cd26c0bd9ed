// A live session on a head file (docs/devices.md): what `activegaze-cli live --head` and the GUI's
// "Open head..." both open. The head file's cameras (two device indices, or device paths / video
// files), its motors and zoom, its camera calibration, and the list of files it names (inputs that
// no output may replace).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/head_kinematics.h"
#include "core/pipeline/camera_session.h"
#include "core/pipeline/head_config.h"

namespace ag {

struct LiveHeadPlan {
  HeadConfig head;
  OpenCvStereoSpec cameras;
  LiveDevices devices;
  std::vector<std::string> inputs;  // the head file and every file it names
  // calibration.kinematics, read (ReadHeadGeometryYaml); nullopt: the default head geometry.
  std::optional<HeadGeometry> kinematics;
};

// Reads the head file and its calibration.kinematics; throws CheckError naming the file and
// field, or std::invalid_argument when it has no cameras (a live session needs cameras.left and
// cameras.right) or when a joint's motor limits do not overlap the kinematics' limits.
LiveHeadPlan PlanLiveHead(const std::string& head_path, const std::string& gaze_source = "vision");

// Opens the plan's devices and cameras (throws naming the device that does not answer).
std::unique_ptr<CameraSession> OpenLiveHead(const LiveHeadPlan& plan, const EngineOptions& options);

}  // namespace ag
