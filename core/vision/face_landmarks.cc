#include "core/vision/face_landmarks.h"

#include <algorithm>
#include <fstream>

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv.h>
#include <opencv2/imgproc.hpp>

#include "core/util/check.h"

namespace ag {

struct FaceLandmarkDetector::Impl {
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  dlib::shape_predictor predictor;
};

std::string FaceLandmarkDetector::DefaultModelPath() { return AG_DLIB_LANDMARK_MODEL; }

FaceLandmarkDetector::FaceLandmarkDetector(const std::string& model_path)
    : impl_(std::make_unique<Impl>()) {
  std::ifstream probe(model_path, std::ios::binary);
  THROW_CHECK_MSG(probe.good(), model_path << ": dlib landmark model not found (Debian package "
                                              "libdlib-data)");
  try {
    dlib::deserialize(model_path) >> impl_->predictor;
  } catch (const std::exception& e) {
    THROW_CHECK_MSG(false, model_path << ": cannot read dlib landmark model: " << e.what());
  }
  THROW_CHECK_MSG(impl_->predictor.num_parts() == 68, model_path
                                                          << ": expected a 68-landmark model, got "
                                                          << impl_->predictor.num_parts());
}

FaceLandmarkDetector::~FaceLandmarkDetector() = default;

std::vector<DetectedFace> FaceLandmarkDetector::Detect(const cv::Mat& image, int upsample,
                                                       double threshold) const {
  THROW_CHECK_MSG(
      !image.empty() && image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3),
      "face detection needs an 8-bit grey or BGR image");
  THROW_CHECK_MSG(upsample >= 0 && upsample <= 3, "upsample must be 0..3, got " << upsample);
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = image.clone();
  }
  const double scale = static_cast<double>(1 << upsample);
  if (upsample > 0) cv::resize(grey, grey, cv::Size(), scale, scale, cv::INTER_LINEAR);
  dlib::cv_image<unsigned char> dimg(grey);
  std::vector<dlib::full_detection> detections;
  impl_->detector(dimg, detections, threshold);
  std::sort(detections.begin(), detections.end(), [](const auto& a, const auto& b) {
    return a.detection_confidence > b.detection_confidence;
  });
  std::vector<DetectedFace> faces;
  for (const auto& d : detections) {
    const dlib::rectangle& r = d.rect.get_rect();
    const dlib::full_object_detection shape = impl_->predictor(dimg, r);
    DetectedFace face;
    face.score = d.detection_confidence;
    // dlib's scaled pixel (x, y) maps back to (x + 0.5) / s - 0.5 in the original image.
    auto back = [&](double v) { return (v + 0.5) / scale - 0.5; };
    face.box =
        cv::Rect(cv::Point(static_cast<int>(back(r.left())), static_cast<int>(back(r.top()))),
                 cv::Point(static_cast<int>(back(r.right())), static_cast<int>(back(r.bottom()))));
    for (unsigned i = 0; i < 68; ++i)
      face.landmarks[i] = Eigen::Vector2d(back(shape.part(i).x()), back(shape.part(i).y()));
    faces.push_back(face);
  }
  return faces;
}

}  // namespace ag
