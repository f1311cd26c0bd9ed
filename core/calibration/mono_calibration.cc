#include "core/calibration/mono_calibration.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace ag::calib {
namespace {

// The spreads that fill a coverage bar, as in ROS camera_calibration (x, y, size, skew).
constexpr double kRangeX = 0.7, kRangeY = 0.7, kRangeSize = 0.4, kRangeSkew = 0.5;

double AngleAt(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& c) {
  const cv::Point2d ab = a - b, cb = c - b;
  return std::acos(std::clamp(ab.dot(cb) / (cv::norm(ab) * cv::norm(cb)), -1.0, 1.0));
}

double ViewRms(const CalibrationView& v, const cv::Mat& k, const cv::Mat& d, const cv::Mat& rvec,
               const cv::Mat& tvec) {
  std::vector<cv::Point2f> projected;
  cv::projectPoints(v.object_points, rvec, tvec, k, d, projected);
  double sum = 0;
  for (std::size_t i = 0; i < projected.size(); ++i) {
    const cv::Point2f e = projected[i] - v.image_points[i];
    sum += e.dot(e);
  }
  return std::sqrt(sum / std::max<std::size_t>(1, projected.size()));
}

}  // namespace

CalibrationView MakeView(const std::string& name, const BoardDetection& detection,
                         const BoardSpec& spec) {
  CalibrationView v;
  v.name = name;
  v.image_points = detection.image_points;
  v.object_points = detection.ObjectPoints(spec);
  v.ids = detection.ids;
  return v;
}

std::optional<ViewPose> MeasureViewPose(const CalibrationView& view, const BoardSpec& spec,
                                        cv::Size image_size) {
  if (view.image_points.size() < 4 || image_size.area() <= 0) return std::nullopt;
  std::vector<cv::Point2f> board_xy;
  for (const auto& p : view.object_points) board_xy.emplace_back(p.x, p.y);
  const cv::Mat h = cv::findHomography(board_xy, view.image_points, 0);
  if (h.empty()) return std::nullopt;
  std::vector<cv::Point2f> outline_xy, outline_px;
  for (const auto& p : spec.OutlinePoints()) outline_xy.emplace_back(p.x, p.y);
  cv::perspectiveTransform(outline_xy, outline_px, h);
  for (const auto& p : outline_px)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return std::nullopt;
  const double area = std::abs(cv::contourArea(outline_px));
  if (!(area > 0)) return std::nullopt;
  cv::Point2d centre(0, 0);
  for (const auto& p : outline_px) centre += cv::Point2d(p) * 0.25;
  ViewPose pose;
  pose.x = std::clamp(centre.x / image_size.width, 0.0, 1.0);
  pose.y = std::clamp(centre.y / image_size.height, 0.0, 1.0);
  pose.size = std::clamp(std::sqrt(area / image_size.area()), 0.0, 1.0);
  const double angle = AngleAt(outline_px[0], outline_px[1], outline_px[2]);
  pose.skew = std::min(1.0, 2.0 * std::abs(M_PI / 2 - angle));
  return pose;
}

Coverage MeasureCoverage(const std::vector<ViewPose>& poses) {
  Coverage c;
  c.views = static_cast<int>(poses.size());
  if (poses.empty()) return c;
  auto spread = [&](double ViewPose::*field, double range) {
    double lo = 1e9, hi = -1e9;
    for (const auto& p : poses) {
      lo = std::min(lo, p.*field);
      hi = std::max(hi, p.*field);
    }
    return std::min(1.0, (hi - lo) / range);
  };
  c.x = spread(&ViewPose::x, kRangeX);
  c.y = spread(&ViewPose::y, kRangeY);
  c.size = spread(&ViewPose::size, kRangeSize);
  // Skew counts from square-on: one view at 45 degrees fills the bar.
  double skew = 0;
  for (const auto& p : poses) skew = std::max(skew, p.skew);
  c.skew = std::min(1.0, skew / kRangeSkew);
  return c;
}

bool Coverage::Enough(double fraction) const {
  return x >= fraction && y >= fraction && size >= fraction && skew >= fraction;
}

std::string Coverage::Advice(double fraction) const {
  struct Need {
    double value;
    const char* what;
    const char* advice;
  };
  const Need needs[] = {{skew, "skew", "tilt the board"},
                        {size, "size", "move the board nearer and farther"},
                        {x, "x", "move the board left and right"},
                        {y, "y", "move the board up and down"}};
  const Need* worst = nullptr;
  for (const Need& n : needs)
    if (n.value < fraction && (!worst || n.value < worst->value)) worst = &n;
  if (!worst) return "";
  std::ostringstream out;
  out << worst->advice << ": " << worst->what << " coverage "
      << static_cast<int>(std::lround(100 * worst->value)) << " %";
  return out.str();
}

bool MonoCalibrationOptions::Check() const {
  return min_views >= 2 && min_points_per_view >= 4 && std::isfinite(initial_focal_px) &&
         initial_focal_px >= 0 &&
         (!fixed_principal_point_px || (std::isfinite(fixed_principal_point_px->x) &&
                                        std::isfinite(fixed_principal_point_px->y)));
}

CameraIntrinsics MonoCalibration::Intrinsics() const {
  CameraIntrinsics k;
  k.width = image_size.width;
  k.height = image_size.height;
  k.fx = camera_matrix.at<double>(0, 0);
  k.fy = camera_matrix.at<double>(1, 1);
  k.cx = camera_matrix.at<double>(0, 2);
  k.cy = camera_matrix.at<double>(1, 2);
  k.k1 = distortion.at<double>(0, 0);
  return k;
}

MonoCalibration CalibrateMono(const std::vector<CalibrationView>& views, cv::Size image_size,
                              const MonoCalibrationOptions& options) {
  if (!options.Check()) throw std::invalid_argument("mono calibration: invalid options");
  if (image_size.width <= 0 || image_size.height <= 0)
    throw std::invalid_argument("mono calibration: no image size");
  MonoCalibration fit;
  fit.image_size = image_size;
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  for (const auto& v : views) {
    if (static_cast<int>(v.image_points.size()) < options.min_points_per_view) continue;
    object.push_back(v.object_points);
    image.push_back(v.image_points);
    fit.view_names.push_back(v.name);
    fit.view_stations.push_back(v.station);
    fit.points += static_cast<int>(v.image_points.size());
  }
  if (static_cast<int>(object.size()) < options.min_views)
    throw std::runtime_error("mono calibration: " + std::to_string(object.size()) +
                             " usable views, at least " + std::to_string(options.min_views) +
                             " needed");
  int flags = 0;
  cv::Mat k = cv::Mat::eye(3, 3, CV_64F);
  if (options.initial_focal_px > 0 || options.fixed_principal_point_px) {
    const double f = options.initial_focal_px > 0
                         ? options.initial_focal_px
                         : 0.8 * std::max(image_size.width, image_size.height);
    k.at<double>(0, 0) = k.at<double>(1, 1) = f;
    k.at<double>(0, 2) = (image_size.width - 1) / 2.0;
    k.at<double>(1, 2) = (image_size.height - 1) / 2.0;
    if (options.fixed_principal_point_px) {
      k.at<double>(0, 2) = options.fixed_principal_point_px->x;
      k.at<double>(1, 2) = options.fixed_principal_point_px->y;
      flags |= cv::CALIB_FIX_PRINCIPAL_POINT;
    }
    flags |= cv::CALIB_USE_INTRINSIC_GUESS;
  }
  if (options.fix_aspect_ratio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  if (options.distortion == DistortionModel::kK1)
    flags |= cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3 | cv::CALIB_ZERO_TANGENT_DIST;
  cv::Mat d = cv::Mat::zeros(1, 5, CV_64F);
  try {
    fit.rms_px = cv::calibrateCamera(object, image, image_size, k, d, fit.rvecs, fit.tvecs, flags);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(std::string("mono calibration: OpenCV failed: ") + e.err);
  }
  fit.camera_matrix = k;
  fit.distortion = d.reshape(1, 1);
  if (!cv::checkRange(k) || !cv::checkRange(fit.distortion) || !std::isfinite(fit.rms_px) ||
      k.at<double>(0, 0) <= 0 || k.at<double>(1, 1) <= 0)
    throw std::runtime_error("mono calibration: the fit diverged (views on one plane only?)");
  std::size_t used = 0;
  for (const auto& v : views) {
    if (static_cast<int>(v.image_points.size()) < options.min_points_per_view) continue;
    fit.view_rms_px.push_back(ViewRms(v, k, fit.distortion, fit.rvecs[used], fit.tvecs[used]));
    ++used;
  }
  return fit;
}

double HeldOutRmsPx(const MonoCalibration& fit, const std::vector<CalibrationView>& views) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& v : views) {
    if (v.image_points.size() < 4) continue;
    cv::Mat rvec, tvec;
    if (!cv::solvePnP(v.object_points, v.image_points, fit.camera_matrix, fit.distortion, rvec,
                      tvec))
      continue;
    const double rms = ViewRms(v, fit.camera_matrix, fit.distortion, rvec, tvec);
    sum += rms * rms * v.image_points.size();
    n += v.image_points.size();
  }
  return n == 0 ? std::nan("") : std::sqrt(sum / n);
}

}  // namespace ag::calib
