#include "core/calibration/stereo_calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include <opencv2/calib3d.hpp>

namespace ag::calib {
namespace {

void WriteMatrix(std::ostringstream& out, const char* name, const cv::Mat& m) {
  out << name << ":\n  rows: " << m.rows << "\n  cols: " << m.cols << "\n  data: [";
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c) out << (r == 0 && c == 0 ? "" : ", ") << m.at<double>(r, c);
  out << "]\n";
}

cv::Mat Rotation(const cv::Mat& rvec) {
  cv::Mat r;
  cv::Rodrigues(rvec, r);
  return r;
}

// The pairs that agree on the cameras' relative pose. From the cameras' own board poses each pair
// gives a candidate right-from-left pose (R_r R_l^T, t_r - R t_l); the one under which the right
// corners reproject best across all pairs (median of the pairs' RMS) wins, and the pairs within
// max(1 px, 3 x that median) of it are kept. A pair whose board pose one camera read the wrong
// way round (a planar board seen with little perspective) would otherwise throw OpenCV's
// initialisation off. All pairs when the fits hold no poses for them.
std::vector<StereoPair> ConsistentPairs(const std::vector<StereoPair>& pairs,
                                        const MonoCalibration& left, const MonoCalibration& right) {
  auto pose_of = [](const MonoCalibration& fit, const std::string& name) -> int {
    for (std::size_t i = 0; i < fit.view_names.size(); ++i)
      if (fit.view_names[i] == name) return static_cast<int>(i);
    return -1;
  };
  struct Known {
    const StereoPair* pair;
    cv::Mat r_left, t_left;
  };
  std::vector<Known> known;
  std::vector<std::pair<cv::Mat, cv::Mat>> candidates;
  for (const auto& p : pairs) {
    const int l = pose_of(left, p.left.name), r = pose_of(right, p.right.name);
    if (l < 0) continue;
    known.push_back({&p, Rotation(left.rvecs[l]), left.tvecs[l]});
    if (r < 0) continue;
    const cv::Mat rot = Rotation(right.rvecs[r]) * known.back().r_left.t();
    candidates.emplace_back(rot, right.tvecs[r] - rot * known.back().t_left);
  }
  double best_score = std::numeric_limits<double>::infinity();
  std::vector<double> best_rms;
  for (const auto& [rot, t] : candidates) {
    std::vector<double> rms;
    for (const Known& k : known) {
      cv::Mat rvec;
      cv::Rodrigues(rot * k.r_left, rvec);
      const cv::Mat tvec = rot * k.t_left + t;
      std::vector<cv::Point2f> projected;
      cv::projectPoints(k.pair->right.object_points, rvec, tvec, right.camera_matrix,
                        right.distortion, projected);
      double sum = 0;
      for (std::size_t i = 0; i < projected.size(); ++i) {
        const cv::Point2f e = projected[i] - k.pair->right.image_points[i];
        sum += e.dot(e);
      }
      rms.push_back(std::sqrt(sum / std::max<std::size_t>(1, projected.size())));
    }
    std::vector<double> sorted = rms;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    if (sorted[sorted.size() / 2] < best_score) {
      best_score = sorted[sorted.size() / 2];
      best_rms = rms;
    }
  }
  if (best_rms.empty() || known.size() != pairs.size()) return pairs;
  std::vector<StereoPair> kept;
  for (std::size_t i = 0; i < known.size(); ++i)
    if (best_rms[i] <= std::max(1.0, 3.0 * best_score)) kept.push_back(*known[i].pair);
  return kept;
}

// The relative pose from the left camera's board poses: every right corner's board point carried
// into the left camera's frame, then one solvePnP over all of them with the right camera's
// intrinsics (its pose of the left camera's frame is right_from_left). Returns the RMS of the
// right corners, or +inf when the fits hold no poses for the pairs.
double RelativePoseFromLeftPoses(const std::vector<StereoPair>& pairs, const MonoCalibration& left,
                                 const MonoCalibration& right, cv::Mat* rotation,
                                 cv::Mat* translation) {
  std::vector<cv::Point3f> in_left;
  std::vector<cv::Point2f> right_px;
  for (const auto& p : pairs) {
    int l = -1;
    for (std::size_t i = 0; i < left.view_names.size(); ++i)
      if (left.view_names[i] == p.left.name) l = static_cast<int>(i);
    if (l < 0) return std::numeric_limits<double>::infinity();
    const cv::Mat r = Rotation(left.rvecs[l]);
    for (std::size_t i = 0; i < p.right.object_points.size(); ++i) {
      const cv::Point3f& b = p.right.object_points[i];
      const cv::Mat x = r * (cv::Mat_<double>(3, 1) << b.x, b.y, b.z) + left.tvecs[l];
      in_left.emplace_back(static_cast<float>(x.at<double>(0)), static_cast<float>(x.at<double>(1)),
                           static_cast<float>(x.at<double>(2)));
      right_px.push_back(p.right.image_points[i]);
    }
  }
  if (in_left.size() < 6) return std::numeric_limits<double>::infinity();
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(in_left, right_px, right.camera_matrix, right.distortion, rvec, tvec, false,
                    cv::SOLVEPNP_EPNP) ||
      !cv::solvePnP(in_left, right_px, right.camera_matrix, right.distortion, rvec, tvec, true,
                    cv::SOLVEPNP_ITERATIVE))
    return std::numeric_limits<double>::infinity();
  std::vector<cv::Point2f> projected;
  cv::projectPoints(in_left, rvec, tvec, right.camera_matrix, right.distortion, projected);
  double sum = 0;
  for (std::size_t i = 0; i < projected.size(); ++i) {
    const cv::Point2f e = projected[i] - right_px[i];
    sum += e.dot(e);
  }
  *rotation = Rotation(rvec);
  *translation = tvec;
  return std::sqrt(sum / projected.size());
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

StereoCalibration CalibrateStereo(const std::vector<StereoPair>& all_pairs,
                                  const MonoCalibration& left, const MonoCalibration& right,
                                  int min_pairs) {
  const std::vector<StereoPair> pairs = ConsistentPairs(all_pairs, left, right);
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
    s.rms_px = cv::stereoCalibrate(object, image_left, image_right, k1, d1, k2, d2, left.image_size,
                                   r, t, e, f, cv::CALIB_FIX_INTRINSIC);
  } catch (const cv::Exception& ex) {
    throw std::runtime_error(std::string("stereo calibration: OpenCV failed: ") + ex.err);
  }
  // OpenCV initialises from the median of per-pair poses and can fail from there on boards seen
  // with little perspective; the estimate from the left camera's (jointly refined) board poses is
  // kept when it explains the right corners better.
  cv::Mat r_pnp, t_pnp;
  const double rms_pnp = RelativePoseFromLeftPoses(pairs, left, right, &r_pnp, &t_pnp);
  if (rms_pnp < s.rms_px || !std::isfinite(s.rms_px) || !cv::checkRange(r) || !cv::checkRange(t)) {
    r = r_pnp;
    t = t_pnp;
    s.rms_px = rms_pnp;
    s.method = "left board poses + solvePnP";
  }
  if (!cv::checkRange(r) || !cv::checkRange(t) || !std::isfinite(s.rms_px))
    throw std::runtime_error("stereo calibration: the fit diverged");
  s.rotation = r;
  s.translation = t;
  s.baseline_m = cv::norm(t);
  s.pairs = static_cast<int>(pairs.size());
  s.pairs_left_out = static_cast<int>(all_pairs.size() - pairs.size());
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
      by_id[p.left.ids[i]] =
          cv::Point3d(homogeneous.at<double>(0, i) / w, homogeneous.at<double>(1, i) / w,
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
