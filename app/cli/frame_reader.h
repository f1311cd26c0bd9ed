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

#include "core/util/image_file.h"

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
      inputs_ = files_;
    } else {
      if (!std::filesystem::exists(*video)) throw std::runtime_error(*video + ": no such file");
      capture_.open(*video);
      if (!capture_.isOpened()) throw std::runtime_error(*video + ": cannot open as a video");
      const double w = capture_.get(cv::CAP_PROP_FRAME_WIDTH),
                   h = capture_.get(cv::CAP_PROP_FRAME_HEIGHT);
      if (!(w >= 1 && h >= 1 && w <= kMaxImageSidePx && h <= kMaxImageSidePx))
        throw std::runtime_error(*video + ": frames of " + std::to_string(w) + "x" +
                                 std::to_string(h) + " px; at most " +
                                 std::to_string(kMaxImageSidePx) + " a side");
      inputs_ = {*video};
    }
    where_ = images ? *images : *video;
  }
  bool Next(cv::Mat* frame) {
    if (!files_.empty()) {
      if (next_ >= files_.size()) return false;
      *frame = ReadImageFile(files_[next_], "image");
      ++next_;
    } else if (!capture_.read(*frame) || frame->empty()) {
      return false;
    }
    // Every frame the size of the first: the trackers are built for one image size.
    if (size_.empty()) size_ = frame->size();
    if (frame->size() != size_)
      throw std::runtime_error(Where() + ": frame " + std::to_string(frames_) + " is " +
                               std::to_string(frame->cols) + "x" + std::to_string(frame->rows) +
                               ", the first was " + std::to_string(size_.width) + "x" +
                               std::to_string(size_.height));
    ++frames_;
    return true;
  }
  // The inputs, for checking that an output does not overwrite one.
  std::vector<std::string> Inputs() const { return inputs_; }

 private:
  std::string Where() const {
    return files_.empty() ? where_ : files_[std::min(next_, files_.size()) - 1];
  }

  std::vector<std::string> files_, inputs_;
  std::string where_;
  std::size_t next_ = 0;
  long frames_ = 0;
  cv::Size size_;
  cv::VideoCapture capture_;
};

}  // namespace ag::cli
