#include "core/calibration/zoom_bundle.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>
#include <opencv2/calib3d.hpp>

namespace ag::calib {
namespace {

constexpr int kMaxIterations = 400;

struct Observation {
  int level = 0;
  int station = 0;  // index into the pose parameters
  const CalibrationView* view = nullptr;
};

struct Parameters {
  std::vector<Eigen::Matrix<double, 6, 1>> poses;  // rvec, tvec per station
  std::vector<Eigen::Vector3d> intrinsics;         // fx, fy, k1 per level
};

cv::Mat CameraMatrix(const Eigen::Vector3d& in, const cv::Mat& reference) {
  cv::Mat k = reference.clone();
  k.at<double>(0, 0) = in(0);
  k.at<double>(1, 1) = in(1);
  return k;
}

cv::Mat Distortion(const Eigen::Vector3d& in) {
  return (cv::Mat_<double>(1, 5) << in(2), 0, 0, 0, 0);
}

// Projects one view; fills its residuals and, when wanted, its Jacobian (2N x 15: rvec, tvec,
// fx, fy, cx, cy, k1, k2, p1, p2, k3).
double Project(const Observation& o, const Parameters& p, const std::vector<cv::Mat>& k_ref,
               std::vector<double>* residuals, cv::Mat* jacobian) {
  const auto& pose = p.poses[o.station];
  const cv::Mat rvec = (cv::Mat_<double>(3, 1) << pose(0), pose(1), pose(2));
  const cv::Mat tvec = (cv::Mat_<double>(3, 1) << pose(3), pose(4), pose(5));
  std::vector<cv::Point2d> projected;
  std::vector<cv::Point3d> object(o.view->object_points.begin(), o.view->object_points.end());
  const Eigen::Vector3d& in = p.intrinsics[o.level];
  if (jacobian)
    cv::projectPoints(object, rvec, tvec, CameraMatrix(in, k_ref[o.level]), Distortion(in),
                      projected, *jacobian);
  else
    cv::projectPoints(object, rvec, tvec, CameraMatrix(in, k_ref[o.level]), Distortion(in),
                      projected);
  double sum = 0;
  residuals->resize(2 * projected.size());
  for (std::size_t i = 0; i < projected.size(); ++i) {
    (*residuals)[2 * i] = projected[i].x - o.view->image_points[i].x;
    (*residuals)[2 * i + 1] = projected[i].y - o.view->image_points[i].y;
    sum += std::pow((*residuals)[2 * i], 2) + std::pow((*residuals)[2 * i + 1], 2);
  }
  return sum;
}

// k1 changes slowly with zoom: neighbouring zooms' k1 are tied with this standard deviation (a
// residual of (k1_l - k1_{l-1}) / kK1StepSigma, weighed like one pixel). Where the views measure
// k1 (the wide zooms) the thousands of corners outweigh it; where they cannot (narrow zooms, where
// k1 moves the image corner by a fraction of a pixel) it keeps k1 from wandering off.
constexpr double kK1StepSigma = 0.05;

double K1Prior(const Parameters& p) {
  double sum = 0;
  for (std::size_t l = 1; l < p.intrinsics.size(); ++l)
    sum += std::pow((p.intrinsics[l](2) - p.intrinsics[l - 1](2)) / kK1StepSigma, 2);
  return sum;
}

double Cost(const std::vector<Observation>& obs, const Parameters& p,
            const std::vector<cv::Mat>& k_ref) {
  double sum = 0;
  std::vector<double> r;
  for (const auto& o : obs) sum += Project(o, p, k_ref, &r, nullptr);
  return sum + K1Prior(p);
}

}  // namespace

ZoomBundleResult RefineZoomBundle(std::vector<ZoomBundleLevel>& levels,
                                  const StationPoses& stations, const MonoCalibration& widest,
                                  bool fix_aspect_ratio) {
  ZoomBundleResult result;
  // Pose parameters: one per station (shared by every zoom's views there), and one per view of
  // the widest zoom taken on its own (station -1: a board position seen only at that zoom).
  std::map<int, int> station_index;
  std::map<std::string, int> free_index;
  Parameters p;
  auto add_pose = [&](const cv::Mat& rvec, const cv::Mat& tvec) {
    Eigen::Matrix<double, 6, 1> pose;
    for (int j = 0; j < 3; ++j) {
      pose(j) = rvec.at<double>(j);
      pose(3 + j) = tvec.at<double>(j);
    }
    p.poses.push_back(pose);
    return static_cast<int>(p.poses.size()) - 1;
  };
  for (const auto& [station, pose] : stations)
    station_index[station] = add_pose(pose.rvec, pose.tvec);
  for (std::size_t i = 0; i < widest.view_stations.size(); ++i)
    if (widest.view_stations[i] < 0)
      free_index[widest.view_names[i]] = add_pose(widest.rvecs[i], widest.tvecs[i]);
  std::vector<Observation> obs;
  std::vector<cv::Mat> k_ref;
  for (std::size_t l = 0; l < levels.size(); ++l) {
    const MonoCalibration& fit = *levels[l].fit;
    k_ref.push_back(fit.camera_matrix.clone());
    p.intrinsics.emplace_back(fit.camera_matrix.at<double>(0, 0),
                              fit.camera_matrix.at<double>(1, 1), fit.distortion.at<double>(0, 0));
    for (const auto& v : *levels[l].views) {
      int index = -1;
      if (v.station >= 0 && station_index.count(v.station)) index = station_index[v.station];
      if (v.station < 0 && l == 0 && free_index.count(v.name)) index = free_index[v.name];
      if (index < 0 || v.image_points.size() < 4) continue;
      obs.push_back({static_cast<int>(l), index, &v});
      result.points += static_cast<int>(v.image_points.size());
    }
  }
  result.stations = static_cast<int>(p.poses.size());
  if (obs.empty() || result.points == 0) return result;
  // Parameter layout: 6 per station, then per level fx, fy, k1 (fx only when fx = fy).
  const int per_level = fix_aspect_ratio ? 2 : 3;
  const int n = 6 * result.stations + per_level * static_cast<int>(levels.size());
  auto level_offset = [&](int l) { return 6 * result.stations + per_level * l; };
  double cost = Cost(obs, p, k_ref);
  result.rms_before_px = std::sqrt((cost - K1Prior(p)) / result.points);
  double lambda = 1e-3;
  std::vector<double> r;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    Eigen::MatrixXd jtj = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd jtr = Eigen::VectorXd::Zero(n);
    for (const auto& o : obs) {
      cv::Mat j;
      Project(o, p, k_ref, &r, &j);
      // Local columns: 6 pose, then fx (+ fy) and k1, mapped to global indices.
      std::vector<int> index;
      std::vector<int> column;
      for (int c = 0; c < 6; ++c) {
        index.push_back(6 * o.station + c);
        column.push_back(c);
      }
      index.push_back(level_offset(o.level));
      column.push_back(6);  // fx (and fy when fx = fy: columns 6 and 7 summed below)
      if (!fix_aspect_ratio) {
        index.push_back(level_offset(o.level) + 1);
        column.push_back(7);
      }
      index.push_back(level_offset(o.level) + per_level - 1);
      column.push_back(10);  // k1
      const int m = static_cast<int>(index.size());
      Eigen::MatrixXd local(j.rows, m);
      for (int row = 0; row < j.rows; ++row)
        for (int c = 0; c < m; ++c) {
          double value = j.at<double>(row, column[c]);
          if (fix_aspect_ratio && column[c] == 6) value += j.at<double>(row, 7);
          local(row, c) = value;
        }
      const Eigen::Map<const Eigen::VectorXd> res(r.data(), static_cast<Eigen::Index>(r.size()));
      const Eigen::MatrixXd ltl = local.transpose() * local;
      const Eigen::VectorXd ltr = local.transpose() * res;
      for (int a = 0; a < m; ++a) {
        jtr(index[a]) += ltr(a);
        for (int b = 0; b < m; ++b) jtj(index[a], index[b]) += ltl(a, b);
      }
    }
    // The k1 prior's terms: residual (k1_l - k1_{l-1}) / sigma.
    for (std::size_t l = 1; l < levels.size(); ++l) {
      const int a = level_offset(static_cast<int>(l)) + per_level - 1;
      const int b = level_offset(static_cast<int>(l) - 1) + per_level - 1;
      const double w = 1.0 / (kK1StepSigma * kK1StepSigma);
      const double d = p.intrinsics[l](2) - p.intrinsics[l - 1](2);
      jtj(a, a) += w;
      jtj(b, b) += w;
      jtj(a, b) -= w;
      jtj(b, a) -= w;
      jtr(a) += w * d;
      jtr(b) -= w * d;
    }
    bool improved = false;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      Eigen::MatrixXd damped = jtj;
      damped.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-12);
      const Eigen::VectorXd step = damped.ldlt().solve(-jtr);
      if (!step.allFinite()) {
        lambda *= 10;
        continue;
      }
      Parameters q = p;
      for (int s = 0; s < result.stations; ++s) q.poses[s] += step.segment<6>(6 * s);
      for (std::size_t l = 0; l < levels.size(); ++l) {
        const int o = level_offset(static_cast<int>(l));
        q.intrinsics[l](0) += step(o);
        q.intrinsics[l](1) += fix_aspect_ratio ? step(o) : step(o + 1);
        q.intrinsics[l](2) += step(o + per_level - 1);
      }
      const double new_cost = Cost(obs, q, k_ref);
      if (std::isfinite(new_cost) && new_cost < cost) {
        improved = true;
        // Converged: a step taken with little damping that barely lowers the cost (a heavily
        // damped step is small because of the damping, not because the minimum is near).
        const bool converged = cost - new_cost < 1e-10 * cost && lambda < 1e-2;
        p = q;
        cost = new_cost;
        lambda = std::max(1e-9, lambda / 10);
        if (converged) iteration = 1000;
      } else {
        lambda *= 10;
      }
    }
    result.iterations = std::min(iteration, kMaxIterations - 1) + 1;
    if (!improved) break;
  }
  result.rms_after_px = std::sqrt((cost - K1Prior(p)) / result.points);
  // Write the refined values back, with each level's views, poses and errors.
  for (std::size_t l = 0; l < levels.size(); ++l) {
    MonoCalibration& fit = *levels[l].fit;
    fit.camera_matrix = CameraMatrix(p.intrinsics[l], k_ref[l]);
    fit.distortion = Distortion(p.intrinsics[l]);
    if (!cv::checkRange(fit.camera_matrix) || !cv::checkRange(fit.distortion))
      throw std::runtime_error("zoom bundle adjustment: the refinement diverged");
    fit.view_names.clear();
    fit.view_stations.clear();
    fit.rvecs.clear();
    fit.tvecs.clear();
    fit.view_rms_px.clear();
    fit.points = 0;
    double sum = 0;
    for (const auto& o : obs) {
      if (o.level != static_cast<int>(l)) continue;
      const double view_sum = Project(o, p, k_ref, &r, nullptr);
      sum += view_sum;
      fit.points += static_cast<int>(o.view->image_points.size());
      fit.view_names.push_back(o.view->name);
      fit.view_stations.push_back(o.view->station);
      const auto& pose = p.poses[o.station];
      fit.rvecs.push_back((cv::Mat_<double>(3, 1) << pose(0), pose(1), pose(2)));
      fit.tvecs.push_back((cv::Mat_<double>(3, 1) << pose(3), pose(4), pose(5)));
      fit.view_rms_px.push_back(std::sqrt(view_sum / o.view->image_points.size()));
    }
    fit.rms_px = fit.points ? std::sqrt(sum / fit.points) : 0.0;
  }
  return result;
}

}  // namespace ag::calib
