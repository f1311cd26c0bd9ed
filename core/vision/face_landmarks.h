// dlib's HOG frontal face detector and 68-landmark shape predictor (the iBUG 300-W model shipped
// by Debian's libdlib-data) behind an OpenCV interface. Landmark indices follow iBUG: 36/39 the
// image-left eye's outer/inner corners, 42/45 the image-right eye's inner/outer corners, 48/54 the
// mouth corners. Loading the model takes about a second; reuse one detector.
// Not thread-safe: use one instance per thread.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace ag {

struct DetectedFace {
  cv::Rect box;                               // detector box, px
  double score = 0.0;                         // HOG detection score (higher is surer)
  std::array<Eigen::Vector2d, 68> landmarks;  // iBUG 68 points, px
};

class FaceLandmarkDetector {
 public:
  // Throws CheckError naming the file if the model cannot be read.
  explicit FaceLandmarkDetector(const std::string& model_path = DefaultModelPath());
  ~FaceLandmarkDetector();
  FaceLandmarkDetector(const FaceLandmarkDetector&) = delete;
  FaceLandmarkDetector& operator=(const FaceLandmarkDetector&) = delete;

  // Faces in a BGR or grey 8-bit image, best score first. `upsample` doubles the image that many
  // times before detection (the HOG detector misses faces under about 80 px); coordinates are in
  // the input image either way. `threshold` is the lowest HOG score kept (dlib's own is 0; a
  // negative one also returns weaker candidates).
  std::vector<DetectedFace> Detect(const cv::Mat& image, int upsample = 0,
                                   double threshold = 0.0) const;

  static std::string DefaultModelPath();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ag
