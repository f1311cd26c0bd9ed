// Frames from a folder of images (in name order) or a video file, for the CLI's single-camera
// commands (attend, track-face). Errors name the path.
#pragma once

#include <algorithm>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

namespace ag::cli {

// Frames from a folder of images or a video file, in order.
class FrameReader {
 public:
  FrameReader(const std::optional<std::string>& images, const std::optional<std::string>& video) {
    if (images) {
      if (!std::filesystem::is_directory(*images))
        throw std::runtime_error(*images + ": not a folder of images");
      for (const auto& e : std::filesystem::directory_iterator(*images)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
        if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp")
          files_.push_back(e.path().string());
      }
      std::sort(files_.begin(), files_.end());
      if (files_.empty()) throw std::runtime_error(*images + ": no .png/.jpg images");
    } else {
      if (!std::filesystem::exists(*video)) throw std::runtime_error(*video + ": no such file");
      capture_.open(*video);
      if (!capture_.isOpened()) throw std::runtime_error(*video + ": cannot open as a video");
    }
  }
  bool Next(cv::Mat* frame) {
    if (!files_.empty()) {
      if (next_ >= files_.size()) return false;
      *frame = cv::imread(files_[next_], cv::IMREAD_COLOR);
      if (frame->empty()) throw std::runtime_error(files_[next_] + ": not a readable image");
      ++next_;
      return true;
    }
    return capture_.read(*frame) && !frame->empty();
  }

 private:
  std::vector<std::string> files_;
  std::size_t next_ = 0;
  cv::VideoCapture capture_;
};

}  // namespace ag::cli
