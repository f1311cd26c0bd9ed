// A real head's configuration file (YAML, docs/devices.md; an example in resources/heads/): the
// motors (Dynamixel: port, baud rate, per joint the servo ID, direction, offset, limits and
// velocity limit), the zoom (VISCA: port, baud rate), the two cameras (device, resolution, frame
// rate, exposure) and the calibration files (paths relative to the head file). Read through the
// project's guards (size, nesting, the YAML subset) before OpenCV's parser; every field checked
// with its physical range; errors name the file and the field. Plain data, thread-safe to copy.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "core/dynamixel/dynamixel_motor_driver.h"
#include "core/pipeline/dynamixel_head.h"
#include "core/pipeline/visca_zoom_head.h"

namespace ag {

struct HeadCameraConfig {
  std::string device;      // "/dev/video0", a device index ("0"), or a video file
  int width = 320;         // px, 16-4096
  int height = 240;        // px, 16-4096
  double fps = 30.0;       // 1-240
  double exposure = -1;    // the driver's exposure value; -1: automatic
  double latency_s = 0.0;  // from the exposure to the frame's arrival, 0-1 s (USB: ~1 frame)
};

struct HeadConfig {
  std::string name;
  MotorSpec motors;                // driver "simulated" or "dynamixel"
  DynamixelHeadOptions dynamixel;  // IDs (also in motors.ids), directions, offsets, limits
  ZoomSpec zoom;                   // driver "simulated" or "visca"
  std::optional<HeadCameraConfig> left, right;
  std::string camera_calibration;      // camera model file (absolute, or "" for none)
  // The right camera's model file (absolute), or "": camera_calibration serves both cameras.
  std::string right_camera_calibration;
  std::string kinematics_calibration;  // head kinematics file (absolute, or "")
};

// Throws CheckError "ORIGIN: field 'motors.tilt.id': ..." on anything out of range.
// `base_dir` resolves relative calibration paths (the head file's folder).
HeadConfig HeadConfigFromYaml(const std::string& text, const std::string& origin,
                              const std::string& base_dir);
HeadConfig LoadHeadConfig(const std::string& path);

}  // namespace ag
