#include "core/sensors/opencv_camera_source.h"

#include <opencv2/imgproc.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <filesystem>

#include "core/util/check.h"
#include "core/util/logging.h"
#include "core/util/strict_number.h"

namespace ag {
namespace {

// "left_%04d.png": an image sequence's printf pattern, with exactly one %d conversion (a flag 0
// and a width allowed) and no other '%'. nullopt for a plain path.
std::optional<std::string> SequenceFirstFile(const std::string& path) {
  const std::size_t at = path.find('%');
  if (at == std::string::npos) return std::nullopt;
  std::size_t i = at + 1;
  while (i < path.size() && i - at <= 3 && std::isdigit(static_cast<unsigned char>(path[i]))) ++i;
  THROW_CHECK_MSG(i < path.size() && path[i] == 'd' && path.find('%', i) == std::string::npos,
                  path << ": an image sequence is named by one %d pattern (e.g. left_%04d.png); "
                          "no other '%' is allowed");
  const std::string spec = path.substr(at, i + 1 - at);
  for (int first : {0, 1}) {
    char number[32];
    std::snprintf(number, sizeof number, spec.c_str(), first);
    const std::string file = path.substr(0, at) + number + path.substr(i + 1);
    if (std::filesystem::is_regular_file(file)) return file;
  }
  THROW_CHECK_MSG(false, path << ": image sequence not found (its first image, numbered 0 or 1, "
                                 "does not exist)");
  return std::nullopt;
}

cv::VideoCapture OpenFile(const std::string& path) {
  // A file named with a '%' ("clip%20a.avi") is that file; otherwise a '%' names a sequence.
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) && SequenceFirstFile(path)) {
    cv::VideoCapture cap(path, cv::CAP_IMAGES);
    THROW_CHECK_MSG(cap.isOpened(), path << ": cannot open as an image sequence");
    return cap;
  }
  THROW_CHECK_MSG(std::filesystem::exists(path), path << ": video file not found");
  const auto type = std::filesystem::status(path).type();
  THROW_CHECK_MSG(type == std::filesystem::file_type::regular ||
                      type == std::filesystem::file_type::character,
                  path << ": not a video file or a camera device (a pipe or socket would block the "
                          "open)");
  cv::VideoCapture cap(path);
  THROW_CHECK_MSG(cap.isOpened(), path << ": cannot open as video (unsupported format or corrupt)");
  return cap;
}

cv::VideoCapture OpenDevice(int index) {
  cv::VideoCapture cap(index);
  THROW_CHECK_MSG(cap.isOpened(), "camera device " << index << " (/dev/video" << index
                                                   << "): cannot open "
                                                      "(missing, in use, or no permission)");
  return cap;
}

// Asks a camera device for the settings and warns, naming the camera, about what it did not take.
void ApplyCapture(cv::VideoCapture& cap, const CaptureSettings& want, const std::string& name) {
  if (want.width > 0) cap.set(cv::CAP_PROP_FRAME_WIDTH, want.width);
  if (want.height > 0) cap.set(cv::CAP_PROP_FRAME_HEIGHT, want.height);
  if (want.fps > 0) cap.set(cv::CAP_PROP_FPS, want.fps);
  // V4L2's exposure modes through OpenCV: 1 manual, 3 automatic (aperture priority).
  if (want.exposure >= 0) {
    cap.set(cv::CAP_PROP_AUTO_EXPOSURE, 1);
    cap.set(cv::CAP_PROP_EXPOSURE, want.exposure);
  } else {
    cap.set(cv::CAP_PROP_AUTO_EXPOSURE, 3);
  }
  const int w = static_cast<int>(cap.get(cv::CAP_PROP_FRAME_WIDTH));
  const int h = static_cast<int>(cap.get(cv::CAP_PROP_FRAME_HEIGHT));
  const double fps = cap.get(cv::CAP_PROP_FPS);
  if ((want.width > 0 && w != want.width) || (want.height > 0 && h != want.height))
    AG_LOG(WARNING) << name << ": asked for " << want.width << "x" << want.height
                    << ", the camera delivers " << w << "x" << h;
  if (want.fps > 0 && std::isfinite(fps) && fps > 0 && std::abs(fps - want.fps) > 0.5)
    AG_LOG(WARNING) << name << ": asked for " << want.fps << " fps, the camera runs at " << fps;
  if (want.exposure >= 0 && std::abs(cap.get(cv::CAP_PROP_EXPOSURE) - want.exposure) > 1e-6)
    AG_LOG(WARNING) << name << ": exposure " << want.exposure << " not taken (the camera reports "
                    << cap.get(cv::CAP_PROP_EXPOSURE) << ")";
}

}  // namespace

OpenCvStereoSpec ParseCameraSpec(const std::string& text) {
  const auto trim = [](const std::string& s) {
    const std::size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? std::string() : s.substr(a, b + 1 - a);
  };
  const auto number = [](const std::string& s) {
    return !s.empty() && s.size() < 6 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  OpenCvStereoSpec spec;
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) {
    spec.kind = OpenCvStereoSpec::Kind::kSideBySide;
    spec.left_file = trim(text);
    if (spec.left_file.empty())
      throw std::invalid_argument("cameras: give two device numbers (0,1), two video files or "
                                  "one side-by-side stream");
    return spec;
  }
  const std::string left = trim(text.substr(0, comma)), right = trim(text.substr(comma + 1));
  if (left.empty() || right.empty() || right.find(',') != std::string::npos)
    throw std::invalid_argument("cameras " + QuoteForError(text) +
                                ": give two devices or files separated by one comma");
  if (number(left) && number(right)) {
    spec.kind = OpenCvStereoSpec::Kind::kTwoDevices;
    spec.left_device = std::stoi(left);
    spec.right_device = std::stoi(right);
  } else {
    spec.kind = OpenCvStereoSpec::Kind::kTwoFiles;
    spec.left_file = left;
    spec.right_file = right;
  }
  return spec;
}

OpenCvCameraSource::OpenCvCameraSource(const OpenCvStereoSpec& spec, Clock* clock,
                                       MotorDriver* motors, ZoomDriver* zoom,
                                       const JointState& fixed_joints, double fixed_zoom)
    : spec_(spec),
      clock_(clock),
      motors_(motors),
      zoom_(zoom),
      fixed_joints_(fixed_joints),
      fixed_zoom_(fixed_zoom) {
  THROW_CHECK_MSG(clock_ != nullptr, "a camera source needs a clock");
  switch (spec_.kind) {
    case OpenCvStereoSpec::Kind::kTwoDevices:
      THROW_CHECK_MSG(spec_.left_device != spec_.right_device,
                      "left and right camera devices must differ");
      left_ = OpenDevice(spec_.left_device);
      right_ = OpenDevice(spec_.right_device);
      description_ = "cameras " + std::to_string(spec_.left_device) + " and " +
                     std::to_string(spec_.right_device);
      break;
    case OpenCvStereoSpec::Kind::kTwoFiles:
      left_ = OpenFile(spec_.left_file);
      right_ = OpenFile(spec_.right_file);
      description_ = "videos " + spec_.left_file + " and " + spec_.right_file;
      break;
    case OpenCvStereoSpec::Kind::kSideBySide: {
      const std::string& s = spec_.left_file;
      const bool device = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
      left_ = device ? OpenDevice(std::stoi(s)) : OpenFile(s);
      description_ = "side-by-side " + s;
      break;
    }
  }
  const auto is_device = [](const std::string& path) {
    std::error_code ec;
    return std::filesystem::status(path, ec).type() == std::filesystem::file_type::character;
  };
  switch (spec_.kind) {
    case OpenCvStereoSpec::Kind::kTwoDevices:
      live_ = true;
      break;
    case OpenCvStereoSpec::Kind::kTwoFiles:
      live_ = is_device(spec_.left_file) || is_device(spec_.right_file);
      break;
    case OpenCvStereoSpec::Kind::kSideBySide:
      live_ = spec_.left_file.find_first_not_of("0123456789") == std::string::npos ||
              is_device(spec_.left_file);
      break;
  }
  if (live_) {
    ApplyCapture(left_, spec_.left_capture, description_ + " (left)");
    if (right_.isOpened()) ApplyCapture(right_, spec_.right_capture, description_ + " (right)");
  }
  const double fps = left_.get(cv::CAP_PROP_FPS);
  frame_rate_hz_ = std::isfinite(fps) && fps > 0 && fps < 1000 ? fps : spec_.frame_rate_hz;
}

void OpenCvCameraSource::SetError(const std::string& message) {
  std::lock_guard<std::mutex> lock(error_mutex_);
  error_ = message;
}

std::optional<std::string> OpenCvCameraSource::Error() const {
  std::lock_guard<std::mutex> lock(error_mutex_);
  return error_;
}

std::optional<StereoFrame> OpenCvCameraSource::Grab() {
  StereoFrame f;
  cv::Mat a, b;
  if (spec_.kind == OpenCvStereoSpec::Kind::kSideBySide) {
    if (!left_.read(a) || a.empty()) {
      SetError(description_ + (live_ ? ": no frame: the camera was unplugged or failed"
                                     : ": stream ended or failed"));
      return std::nullopt;
    }
    THROW_CHECK_MSG(a.cols >= 2 && a.cols % 2 == 0,
                    description_ << ": a side-by-side frame needs an even width");
    f.left = a(cv::Rect(0, 0, a.cols / 2, a.rows)).clone();
    f.right = a(cv::Rect(a.cols / 2, 0, a.cols / 2, a.rows)).clone();
  } else {
    // grab() both first, then retrieve(), to keep the two exposures as close as OpenCV allows.
    if (!left_.grab() || !right_.grab() || !left_.retrieve(a) || !right_.retrieve(b) || a.empty() ||
        b.empty()) {
      SetError(description_ + (live_ ? ": no frame: a camera was unplugged or failed"
                                     : ": stream ended or failed"));
      return std::nullopt;
    }
    if (a.size() != b.size()) {
      SetError(description_ + ": left and right frames differ in size");
      return std::nullopt;
    }
    f.left = a;
    f.right = b;
  }
  if (spec_.output_width > 0 && f.left.cols != spec_.output_width) {
    const double aspect = static_cast<double>(f.left.cols) / f.left.rows;
    const double want = static_cast<double>(spec_.output_width) / spec_.output_height;
    if (std::abs(aspect / want - 1.0) > 0.01) {
      SetError(description_ + ": frames are " + std::to_string(f.left.cols) + "x" +
               std::to_string(f.left.rows) + ", the camera calibration is " +
               std::to_string(spec_.output_width) + "x" + std::to_string(spec_.output_height) +
               " (another aspect ratio: calibrate at this resolution)");
      return std::nullopt;
    }
    cv::Mat l, r;
    const cv::Size size(spec_.output_width, spec_.output_height);
    cv::resize(f.left, l, size, 0, 0, cv::INTER_AREA);
    cv::resize(f.right, r, size, 0, 0, cv::INTER_AREA);
    f.left = l, f.right = r;
  }
  if (f.left.channels() == 1) {
    cv::Mat l, r;
    cv::cvtColor(f.left, l, cv::COLOR_GRAY2BGR);
    cv::cvtColor(f.right, r, cv::COLOR_GRAY2BGR);
    f.left = l, f.right = r;
  }
  f.index = next_index_++;
  f.t_s = clock_->NowSeconds() - spec_.exposure_latency_s;
  std::optional<JointState> at_exposure;
  if (motors_ && joints_at_) at_exposure = joints_at_(f.t_s);
  f.joints = at_exposure ? *at_exposure : motors_ ? motors_->Read().position : fixed_joints_;
  f.zoom = zoom_ ? zoom_->Read().zoom : fixed_zoom_;
  return f;
}

}  // namespace ag
