#include "core/pipeline/device_probe.h"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include <opencv2/videoio.hpp>

#include "core/dynamixel/dynamixel_bus.h"
#include "core/serial/serial_port.h"
#include "core/util/clock.h"
#include "core/visca/visca_zoom_driver.h"

namespace ag {
namespace fs = std::filesystem;
namespace {

bool IsCharDevice(const std::string& path) {
  std::error_code ec;
  return fs::status(path, ec).type() == fs::file_type::character;
}

std::string ModelName(std::uint16_t model) {
  switch (model) {
    case 1020:
      return "XM430-W350";
    case 1030:
      return "XM430-W210";
    default:
      return "";
  }
}

bool CanCapture(const std::string& path, std::string* card) {
  const int fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  v4l2_capability cap{};
  const bool ok = ::ioctl(fd, VIDIOC_QUERYCAP, &cap) == 0;
  ::close(fd);
  if (!ok) return false;
  const std::uint32_t caps =
      (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
  *card = std::string(reinterpret_cast<const char*>(cap.card),
                      strnlen(reinterpret_cast<const char*>(cap.card), sizeof(cap.card)));
  return (caps & (V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_VIDEO_CAPTURE_MPLANE)) != 0;
}

std::string Fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

static ProbeResult GrabFrameOrThrow(const std::string& device);  // below

std::vector<std::string> ListSerialPorts(const std::vector<std::string>& extra) {
  std::set<std::string> found;
  std::error_code ec;
  for (const char* dir : {"/dev/serial/by-id"})
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (IsCharDevice(e.path().string())) found.insert(e.path().string());
  for (const auto& e : fs::directory_iterator("/dev", ec)) {
    const std::string name = e.path().filename().string();
    if ((name.rfind("ttyUSB", 0) == 0 || name.rfind("ttyACM", 0) == 0) &&
        IsCharDevice(e.path().string()))
      found.insert(e.path().string());
  }
  for (const std::string& p : extra)
    if (!p.empty() && IsCharDevice(p)) found.insert(p);
  return {found.begin(), found.end()};
}

std::vector<CameraDeviceInfo> ListCameras() {
  std::vector<CameraDeviceInfo> cameras;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/dev", ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("video", 0) != 0 || !IsCharDevice(e.path().string())) continue;
    CameraDeviceInfo info;
    info.path = e.path().string();
    if (CanCapture(info.path, &info.name)) cameras.push_back(info);
  }
  std::sort(cameras.begin(), cameras.end(),
            [](const auto& a, const auto& b) { return a.path < b.path; });
  return cameras;
}

ProbeResult PingServos(const std::string& port, int baud, const std::vector<int>& ids) {
  ProbeResult result;
  std::ostringstream out;
  try {
    SerialPort link(port, SerialOptions{baud});
    dxl::DynamixelBus bus(&link);
    int answered = 0;
    for (int id : ids) {
      if (id < 0 || id > 252) {
        out << "servo " << id << ": not a Dynamixel ID (0-252)\n";
        continue;
      }
      std::uint16_t model = 0;
      std::uint8_t firmware = 0;
      const dxl::BusResult r = bus.Ping(static_cast<std::uint8_t>(id), &model, &firmware);
      if (r.ok()) {
        ++answered;
        const std::string name = ModelName(model);
        out << "servo " << id << ": " << (name.empty() ? "" : name + " ") << "(model " << model
            << "), firmware " << int(firmware) << "\n";
      } else {
        out << "servo " << id << ": " << r.message << "\n";
      }
    }
    result.ok = answered == static_cast<int>(ids.size()) && !ids.empty();
    out << answered << " of " << ids.size() << " servos answered on " << port << " at " << baud
        << " baud";
  } catch (const std::exception& e) {
    out << e.what();
  }
  result.message = out.str();
  return result;
}

ProbeResult TestZoom(const std::string& port, int baud, double to_zoom) {
  ProbeResult result;
  std::ostringstream out;
  try {
    RealTimeClock clock;
    ViscaZoomDriver zoom(std::make_unique<SerialPort>(port, SerialOptions{baud}), &clock);
    const auto wait_for = [&](double target, double timeout_s) {
      const double start = clock.NowSeconds();
      while (clock.NowSeconds() - start < timeout_s) {
        if (zoom.Status() != DriverStatus::kOk) break;
        if (std::abs(zoom.Read().zoom - target) < 0.05) return clock.NowSeconds() - start;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      return -1.0;
    };
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // a first position inquiry
    const double from = zoom.Read().zoom;
    out << "VISCA camera on " << port << " answered; zoom " << Fixed(from, 2) << "x\n";
    zoom.CommandZoom(to_zoom);
    const double there = wait_for(to_zoom, 4.0);
    zoom.CommandZoom(from);
    const double back = there >= 0 ? wait_for(from, 4.0) : -1.0;
    if (there < 0) {
      out << "the zoom did not reach " << Fixed(to_zoom, 1) << "x within 4 s (at "
          << Fixed(zoom.Read().zoom, 2) << "x)";
      if (!zoom.StatusMessage().empty()) out << ": " << zoom.StatusMessage();
    } else if (back < 0) {
      out << "zoomed to " << Fixed(to_zoom, 1) << "x in " << Fixed(there, 2)
          << " s but did not come back to " << Fixed(from, 2) << "x within 4 s";
    } else {
      out << "zoomed " << Fixed(from, 2) << "x -> " << Fixed(to_zoom, 1) << "x in "
          << Fixed(there, 2) << " s and back in " << Fixed(back, 2) << " s";
      result.ok = true;
    }
  } catch (const std::exception& e) {
    out << e.what();
  }
  result.message = out.str();
  return result;
}

ProbeResult GrabFrame(const std::string& device) {
  try {
    return GrabFrameOrThrow(device);
  } catch (const std::exception& e) {  // OpenCV's own errors (a broken stream, a driver)
    ProbeResult result;
    result.message = device + ": " + e.what();
    return result;
  }
}

static ProbeResult GrabFrameOrThrow(const std::string& device) {
  ProbeResult result;
  const bool index = !device.empty() && device.size() < 6 &&
                     device.find_first_not_of("0123456789") == std::string::npos;
  std::error_code ec;
  if (!index) {
    const auto type = fs::status(device, ec).type();
    if (type != fs::file_type::regular && type != fs::file_type::character) {
      result.message =
          device + (type == fs::file_type::not_found ? ": not found"
                                                     : ": not a camera device or a video file");
      return result;
    }
  }
  cv::VideoCapture cap;
  if (index)
    cap.open(std::stoi(device));
  else
    cap.open(device);
  if (!cap.isOpened()) {
    result.message = device + ": cannot open (missing, in use, no permission, or not a video)";
    return result;
  }
  cv::Mat frame;
  if (!cap.read(frame) || frame.empty()) {
    result.message = device + ": opened, but no frame came";
    return result;
  }
  const double fps = cap.get(cv::CAP_PROP_FPS);
  result.ok = true;
  result.image = frame;
  result.message = device + ": " + std::to_string(frame.cols) + "x" + std::to_string(frame.rows) +
                   (std::isfinite(fps) && fps > 0 ? ", " + Fixed(fps, 1) + " fps" : "");
  return result;
}

}  // namespace ag
