// What the device dialog finds and tests (docs/devices.md): the serial ports and V4L2 cameras on
// this machine, and one test per device: ping the servos, move the zoom, grab a frame. Each test
// opens the device itself, so it fails with "busy" while a session holds it; each returns a
// result naming the device and what happened, never throws. Blocking (up to a few seconds): call
// off a GUI thread.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace ag {

struct ProbeResult {
  bool ok = false;
  std::string message;  // one line per finding: "servo 1: XM430-W350 (model 1020), firmware 45"
  cv::Mat image;        // GrabFrame: the left (or only) frame
};

struct CameraDeviceInfo {
  std::string path;  // "/dev/video0"
  std::string name;  // the driver's card name ("HD Webcam C615")
};

// Serial ports: /dev/serial/by-id/* (the names USB adapters keep across replugs), /dev/ttyUSB*,
// /dev/ttyACM*, and `extra` (a head file's ports, an emulator's pty link) where they exist.
// Sorted, without duplicates.
std::vector<std::string> ListSerialPorts(const std::vector<std::string>& extra = {});
// V4L2 video capture devices (/dev/video*; metadata-only nodes are left out).
std::vector<CameraDeviceInfo> ListCameras();

// Pings each servo ID at the baud rate: model and firmware of each that answers.
ProbeResult PingServos(const std::string& port, int baud, const std::vector<int>& ids);
// Connects to a VISCA camera, zooms to `to_zoom` and back to where it was, and reports the zoom
// positions it read and how long the move took.
ProbeResult TestZoom(const std::string& port, int baud, double to_zoom = 2.0);
// Opens a camera (a device index "0", a device path, or a video file) and grabs one frame.
ProbeResult GrabFrame(const std::string& device);

}  // namespace ag
