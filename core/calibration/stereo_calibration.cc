#include "core/calibration/stereo_calibration.h"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include <opencv2/calib3d.hpp>

namespace ag::calib {
namespace {

void WriteMatrix(std::ostringstream& out, const char* name, const cv::Mat& m) {
  out << name << ":\n  rows: " << m.rows << "\n  cols: " << m.cols << "\n  data: [";
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c)
      out << (r == 0 && c == 0 ? "" : ", ") << m.at<double>(r, c);
  out << "]\n";
}

}  // namespace

std::vector<StereoPair> PairViews(const std::vector<CalibrationView>& left,
                                  const std::vector<CalibrationView>& right,
                                  int min_common_points) {
  if (left.size() != right.size())
    throw std::invalid_argument("stereo: " + std::to_string(left.size()) + " left views but " +
                                std::to_string(right.size()) + " right views");
  std::vector<StereoPair> pairs;
  for (std::size_t i = 0; i < left.size(); ++i) {
    std::map<int, std::size_t> right_index;
    for (std::size_t j = 0; j < right[i].ids.size(); ++j) right_index[right[i].ids[j]] = j;
    StereoPair p;
    p.left.name = left[i].name;
    p.right.name = right[i].name;
    for (std::size_t j = 0; j < left[i].ids.size(); ++j) {
      const auto it = right_index.find(left[i].ids[j]);
      if (it == right_index.end()) continue;
      for (auto [from, to] : {std::pair{&left[i], &p.left}, std::pair{&right[i], &p.right}}) {
        const std::size_t k = from == &left[i] ? j : it->second;
        to->image_points.push_back(from->image_points[k]);
        to->object_points.push_back(from->object_points[k]);
        to->ids.push_back(from->ids[k]);
      }
    }
    if (static_cast<int>(p.left.ids.size()) >= min_common_points) pairs.push_back(std::move(p));
  }
  return pairs;
}

StereoCalibration CalibrateStereo(const std::vector<StereoPair>& pairs,
                                  const MonoCalibration& left, const MonoCalibration& right,
                                  int min_pairs) {
  if (static_cast<int>(pairs.size()) < min_pairs)
    throw std::runtime_error("stereo calibration: " + std::to_string(pairs.size()) +
                             " pairs with the board seen by both cameras, at least " +
                             std::to_string(min_pairs) + " needed");
  if (left.image_size != right.image_size)
    throw std::runtime_error("stereo calibration: the cameras' image sizes differ");
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image_left, image_right;
  StereoCalibration s;
  for (const auto& p : pairs) {
    object.push_back(p.left.object_points);
    image_left.push_back(p.left.image_points);
    image_right.push_back(p.right.image_points);
    s.pair_names.push_back(p.left.name + " + " + p.right.name);
  }
  cv::Mat k1 = left.camera_matrix.clone(), d1 = left.distortion.clone();
  cv::Mat k2 = right.camera_matrix.clone(), d2 = right.distortion.clone();
  cv::Mat r, t, e, f;
  try {
    s.rms_px = cv::stereoCalibrate(object, image_left, image_right, k1, d1, k2, d2,
                                   left.image_size, r, t, e, f, cv::CALIB_FIX_INTRINSIC);
  } catch (const cv::Exception& ex) {
    throw std::runtime_error(std::string("stereo calibration: OpenCV failed: ") + ex.err);
  }
  if (!cv::checkRange(r) || !cv::checkRange(t) || !std::isfinite(s.rms_px))
    throw std::runtime_error("stereo calibration: the fit diverged");
  s.rotation = r;
  s.translation = t;
  s.baseline_m = cv::norm(t);
  s.pairs = static_cast<int>(pairs.size());
  return s;
}

StereoValidation ValidateStereo(const std::vector<StereoPair>& pairs, const MonoCalibration& left,
                                const MonoCalibration& right, const StereoCalibration& stereo,
                                const BoardSpec& spec) {
  StereoValidation v;
  // P1 = [I | 0], P2 = [R | T] in normalised (undistorted) coordinates.
  cv::Mat p1 = cv::Mat::eye(3, 4, CV_64F), p2(3, 4, CV_64F);
  stereo.rotation.copyTo(p2(cv::Rect(0, 0, 3, 3)));
  stereo.translation.copyTo(p2(cv::Rect(3, 0, 1, 3)));
  // Essential matrix E = [T]x R: a right normalised point x2 lies on the line E x1.
  const cv::Mat t = stereo.translation;
  const cv::Mat tx = (cv::Mat_<double>(3, 3) << 0, -t.at<double>(2), t.at<double>(1),
                      t.at<double>(2), 0, -t.at<double>(0), -t.at<double>(1), t.at<double>(0), 0);
  const cv::Mat e = tx * stereo.rotation;
  const double f_right = right.camera_matrix.at<double>(0, 0);
  double epipolar = 0, distances = 0;
  int epipolar_n = 0, distance_n = 0;
  const std::vector<cv::Point3f> corners = spec.CornerPoints();
  for (const auto& p : pairs) {
    std::vector<cv::Point2f> n1, n2;
    cv::undistortPoints(p.left.image_points, n1, left.camera_matrix, left.distortion);
    cv::undistortPoints(p.right.image_points, n2, right.camera_matrix, right.distortion);
    for (std::size_t i = 0; i < n1.size(); ++i) {
      const cv::Mat x1 = (cv::Mat_<double>(3, 1) << n1[i].x, n1[i].y, 1);
      const cv::Mat line = e * x1;
      const double a = line.at<double>(0), b = line.at<double>(1), c = line.at<double>(2);
      const double d = (a * n2[i].x + b * n2[i].y + c) / std::hypot(a, b);
      epipolar += std::pow(d * f_right, 2);
      ++epipolar_n;
    }
    cv::Mat homogeneous;
    cv::triangulatePoints(p1, p2, n1, n2, homogeneous);
    homogeneous.convertTo(homogeneous, CV_64F);
    std::map<int, cv::Point3d> by_id;
    for (int i = 0; i < homogeneous.cols; ++i) {
      const double w = homogeneous.at<double>(3, i);
      by_id[p.left.ids[i]] = cv::Point3d(homogeneous.at<double>(0, i) / w,
                                         homogeneous.at<double>(1, i) / w,
                                         homogeneous.at<double>(2, i) / w);
    }
    // Each corner against its right-hand and lower neighbour: their true distance is known.
    for (const auto& [id, point] : by_id)
      for (int step : {1, spec.CornerCols()}) {
        if (step == 1 && (id + 1) % spec.CornerCols() == 0) continue;
        const auto other = by_id.find(id + step);
        if (other == by_id.end()) continue;
        const double truth = cv::norm(cv::Point3d(corners[id + step]) - cv::Point3d(corners[id]));
        distances += std::pow(cv::norm(other->second - point) - truth, 2);
        ++distance_n;
      }
  }
  v.points = epipolar_n;
  v.epipolar_rms_px = epipolar_n ? std::sqrt(epipolar / epipolar_n) : std::nan("");
  v.triangulation_rms_m = distance_n ? std::sqrt(distances / distance_n) : std::nan("");
  return v;
}

std::string RosCameraInfoYaml(const std::string& camera_name, const MonoCalibration& fit,
                              const cv::Mat& rectification, const cv::Mat& projection) {
  std::ostringstream out;
  out.precision(12);
  out << "image_width: " << fit.image_size.width << "\nimage_height: " << fit.image_size.height
      << "\ncamera_name: " << camera_name << "\n";
  WriteMatrix(out, "camera_matrix", fit.camera_matrix);
  out << "distortion_model: plumb_bob\n";
  WriteMatrix(out, "distortion_coefficients", fit.distortion);
  const cv::Mat r = rectification.empty() ? cv::Mat::eye(3, 3, CV_64F) : rectification;
  cv::Mat p = projection;
  if (p.empty()) {
    p = cv::Mat::zeros(3, 4, CV_64F);
    fit.camera_matrix.copyTo(p(cv::Rect(0, 0, 3, 3)));
  }
  WriteMatrix(out, "rectification_matrix", r);
  WriteMatrix(out, "projection_matrix", p);
  return out.str();
}

}  // namespace ag::calib
