#include "core/calibration/zoom_calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>
#include <opencv2/calib3d.hpp>

namespace ag::calib {
namespace {

using Pose = BoardPose;

double Residuals(const std::vector<const CalibrationView*>& views,
                 const std::vector<const Pose*>& poses, const cv::Mat& k, const cv::Mat& d,
                 std::vector<double>* r) {
  r->clear();
  double sum = 0;
  std::vector<cv::Point2f> projected;
  for (std::size_t i = 0; i < views.size(); ++i) {
    cv::projectPoints(views[i]->object_points, poses[i]->rvec, poses[i]->tvec, k, d, projected);
    for (std::size_t j = 0; j < projected.size(); ++j) {
      const cv::Point2f e = projected[j] - views[i]->image_points[j];
      r->push_back(e.x);
      r->push_back(e.y);
      sum += e.dot(e);
    }
  }
  return sum;
}

// A planar board seen with little perspective has two poses that fit a view almost equally (tilted
// toward or away from the camera); a station's first pose may be the wrong one, and a bundle
// adjustment cannot turn it over. For every station, every candidate (its pose, and both IPPE
// solutions from each of its views with that zoom's intrinsics) is scored on all its views at all
// zooms; the best one is kept.
void ChooseStationPoses(const std::vector<ZoomLevelViews>& levels,
                        const std::vector<ZoomLevelResult>& fits, StationPoses* poses) {
  auto score = [&](int station, const BoardPose& pose) {
    double sum = 0;
    std::vector<cv::Point2f> projected;
    for (std::size_t l = 0; l < levels.size(); ++l)
      for (const auto& v : levels[l].views) {
        if (v.station != station) continue;
        cv::projectPoints(v.object_points, pose.rvec, pose.tvec, fits[l].fit.camera_matrix,
                          fits[l].fit.distortion, projected);
        for (std::size_t i = 0; i < projected.size(); ++i) {
          const cv::Point2f e = projected[i] - v.image_points[i];
          sum += std::min(e.dot(e), 100.0f);  // a wrong pose's misses count, but not without bound
        }
      }
    return sum;
  };
  for (auto& [station, pose] : *poses) {
    double best = score(station, pose);
    for (std::size_t l = 0; l < levels.size(); ++l)
      for (const auto& v : levels[l].views) {
        if (v.station != station || v.image_points.size() < 4) continue;
        std::vector<cv::Mat> rvecs, tvecs;
        try {
          cv::solvePnPGeneric(v.object_points, v.image_points, fits[l].fit.camera_matrix,
                              fits[l].fit.distortion, rvecs, tvecs, false, cv::SOLVEPNP_IPPE);
        } catch (const cv::Exception&) {
          continue;
        }
        for (std::size_t k = 0; k < rvecs.size(); ++k) {
          BoardPose candidate{rvecs[k].clone(), tvecs[k].clone()};
          candidate.rvec.convertTo(candidate.rvec, CV_64F);
          candidate.tvec.convertTo(candidate.tvec, CV_64F);
          if (!cv::checkRange(candidate.rvec) || !cv::checkRange(candidate.tvec)) continue;
          const double s = score(station, candidate);
          if (s < best) {
            best = s;
            pose = candidate;
          }
        }
      }
  }
}

}  // namespace

MonoCalibration CalibrateAtKnownPoses(const std::vector<CalibrationView>& views,
                                      const StationPoses& poses, cv::Size image_size,
                                      cv::Point2d principal_point, double initial_focal_px,
                                      bool fix_aspect_ratio, int min_views, double initial_k1) {
  std::vector<const CalibrationView*> used;
  std::vector<const Pose*> used_poses;
  MonoCalibration fit;
  fit.image_size = image_size;
  for (const auto& v : views) {
    const auto it = poses.find(v.station);
    if (it == poses.end() || v.image_points.size() < 4) continue;
    used.push_back(&v);
    used_poses.push_back(&it->second);
    fit.view_names.push_back(v.name);
    fit.view_stations.push_back(v.station);
    fit.rvecs.push_back(it->second.rvec);
    fit.tvecs.push_back(it->second.tvec);
    fit.points += static_cast<int>(v.image_points.size());
  }
  if (static_cast<int>(used.size()) < min_views)
    throw std::runtime_error("calibration at known poses: " + std::to_string(used.size()) +
                             " views of stations with known board poses, at least " +
                             std::to_string(min_views) + " needed");
  // Parameters: fx, fy (or one f), k1. Gauss-Newton with a numeric Jacobian (three parameters,
  // a few thousand residuals).
  std::vector<double> p = {initial_focal_px, initial_focal_px, initial_k1};
  auto matrices = [&](const std::vector<double>& q, cv::Mat* k, cv::Mat* d) {
    *k = (cv::Mat_<double>(3, 3) << q[0], 0, principal_point.x, 0, fix_aspect_ratio ? q[0] : q[1],
          principal_point.y, 0, 0, 1);
    *d = (cv::Mat_<double>(1, 5) << q[2], 0, 0, 0, 0);
  };
  const std::vector<int> free =
      fix_aspect_ratio ? std::vector<int>{0, 2} : std::vector<int>{0, 1, 2};
  std::vector<double> r, r_step;
  cv::Mat k, d;
  matrices(p, &k, &d);
  double cost = Residuals(used, used_poses, k, d, &r);
  for (int iteration = 0; iteration < 30; ++iteration) {
    const int n = static_cast<int>(free.size());
    Eigen::MatrixXd jtj = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd jtr = Eigen::VectorXd::Zero(n);
    std::vector<std::vector<double>> columns(n);
    for (int a = 0; a < n; ++a) {
      std::vector<double> q = p;
      const double h = free[a] == 2 ? 1e-6 : 1e-4 * std::max(1.0, q[free[a]]);
      q[free[a]] += h;
      matrices(q, &k, &d);
      Residuals(used, used_poses, k, d, &r_step);
      columns[a].resize(r.size());
      for (std::size_t i = 0; i < r.size(); ++i) columns[a][i] = (r_step[i] - r[i]) / h;
    }
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b)
        for (std::size_t i = 0; i < r.size(); ++i) jtj(a, b) += columns[a][i] * columns[b][i];
      for (std::size_t i = 0; i < r.size(); ++i) jtr(a) += columns[a][i] * r[i];
    }
    const Eigen::VectorXd step = jtj.ldlt().solve(-jtr);
    if (!step.allFinite()) break;
    std::vector<double> q = p;
    for (int a = 0; a < n; ++a) q[free[a]] += step(a);
    matrices(q, &k, &d);
    const double new_cost = Residuals(used, used_poses, k, d, &r_step);
    if (!(new_cost <= cost)) break;
    p = q;
    r = r_step;
    const bool converged = cost - new_cost < 1e-12 * std::max(1.0, cost);
    cost = new_cost;
    if (converged) break;
  }
  if (fix_aspect_ratio) p[1] = p[0];
  matrices(p, &fit.camera_matrix, &fit.distortion);
  fit.rms_px = std::sqrt(cost / std::max(1, fit.points));
  for (std::size_t i = 0; i < used.size(); ++i) {
    std::vector<double> one;
    const double sum =
        Residuals({used[i]}, {used_poses[i]}, fit.camera_matrix, fit.distortion, &one);
    fit.view_rms_px.push_back(std::sqrt(sum / used[i]->image_points.size()));
  }
  if (!cv::checkRange(fit.camera_matrix) || p[0] <= 0 || p[1] <= 0)
    throw std::runtime_error("calibration at known poses: the fit diverged");
  return fit;
}

double WorstPixelDifference(const CameraIntrinsics& got, const CameraIntrinsics& want) {
  double worst = 0;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 6; ++j) {
      const Eigen::Vector2d px((want.width - 1) * i / 8.0, (want.height - 1) * j / 6.0);
      const auto ray = want.Unproject(px);
      const auto back = ray ? got.Project(*ray) : std::nullopt;
      if (!back) return std::numeric_limits<double>::infinity();
      worst = std::max(worst, (*back - px).norm());
    }
  return worst;
}

std::vector<double> PaperZoomFactors(int count) {
  std::vector<double> zooms;
  for (int i = 0; i < count; ++i) zooms.push_back(std::pow(10.0, i / 10.0));
  return zooms;
}

ZoomCalibration CalibrateZoomCamera(const std::vector<ZoomLevelViews>& levels, cv::Size image_size,
                                    const std::optional<ZoomCentreFit>& centre, double zoom_max,
                                    MonoCalibrationOptions options) {
  if (levels.empty()) throw std::runtime_error("zoom calibration: no zoom levels");
  std::vector<ZoomLevelViews> sorted = levels;
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.zoom < b.zoom; });
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (!(sorted[i].zoom > 0) || !std::isfinite(sorted[i].zoom))
      throw std::runtime_error("zoom calibration: zoom factor " + std::to_string(sorted[i].zoom) +
                               " is not positive");
    if (i > 0 && sorted[i].zoom - sorted[i - 1].zoom < 1e-6)
      throw std::runtime_error("zoom calibration: zoom " + std::to_string(sorted[i].zoom) +
                               " given twice");
  }
  ZoomCalibration result;
  result.centre = centre;
  auto calibrate = [&](const ZoomLevelViews& level, const MonoCalibrationOptions& o) {
    try {
      return CalibrateMono(level.views, image_size, o);
    } catch (const std::exception& e) {
      std::ostringstream where;
      where << "zoom " << level.zoom << "x: " << e.what();
      throw std::runtime_error(where.str());
    }
  };
  cv::Point2d pp;
  if (centre) {
    pp = cv::Point2d(centre->centre_px.x(), centre->centre_px.y());
  } else {
    const MonoCalibration widest = calibrate(sorted.front(), options);
    pp = cv::Point2d(widest.camera_matrix.at<double>(0, 2), widest.camera_matrix.at<double>(1, 2));
  }
  if (sorted.size() > 1 || centre) options.fixed_principal_point_px = pp;
  std::vector<ZoomSample> samples;
  double previous_fx = 0;
  // The board's pose at every station seen so far, chained through the zooms: a station first
  // seen at a narrower zoom (the board farther away, where the wide views cannot read it) gets its
  // pose there, from that zoom's fit.
  StationPoses poses;
  for (const auto& level : sorted) {
    // Each zoom starts from the previous zoom's focal length scaled by the zoom ratio, so the
    // narrow views near the top of the range (little perspective) do not start from nothing.
    MonoCalibrationOptions o = options;
    if (previous_fx > 0) o.initial_focal_px = previous_fx * level.zoom / samples.back().zoom;
    ZoomLevelResult r;
    r.zoom = level.zoom;
    int known = 0;
    for (const auto& v : level.views) known += v.station >= 0 && poses.count(v.station);
    if (!result.levels.empty() && known >= options.min_views &&
        options.distortion == DistortionModel::kK1) {
      // The board stood still while the zoom stepped: its poses from the wider zooms (stronger
      // perspective) hold, and only the focal lengths and k1 remain. Zhang's method alone
      // cannot separate focal length from distance in a narrow view.
      try {
        r.fit = CalibrateAtKnownPoses(level.views, poses, image_size, pp, o.initial_focal_px,
                                      o.fix_aspect_ratio, o.min_views, samples.back().k1);
      } catch (const std::exception& e) {
        std::ostringstream where;
        where << "zoom " << level.zoom << "x: " << e.what();
        throw std::runtime_error(where.str());
      }
      r.known_poses = true;
    } else {
      r.fit = calibrate(level, o);
      for (std::size_t i = 0; i < r.fit.view_stations.size(); ++i)
        if (r.fit.view_stations[i] >= 0 && !poses.count(r.fit.view_stations[i]))
          poses[r.fit.view_stations[i]] = {r.fit.rvecs[i], r.fit.tvecs[i]};
    }
    // Stations this zoom sees first: their poses from this zoom's intrinsics.
    for (const auto& v : level.views) {
      if (v.station < 0 || poses.count(v.station) || v.image_points.size() < 6) continue;
      cv::Mat rvec, tvec;
      if (cv::solvePnP(v.object_points, v.image_points, r.fit.camera_matrix, r.fit.distortion, rvec,
                       tvec) &&
          cv::checkRange(rvec) && cv::checkRange(tvec))
        poses[v.station] = {rvec, tvec};
    }
    const CameraIntrinsics k = r.fit.Intrinsics();
    samples.push_back({level.zoom, k.fx, k.fy, k.k1});
    previous_fx = k.fx;
    result.levels.push_back(r);
  }
  // With shared stations, all zooms refined together (zoom_bundle.h); the widest zoom's views
  // join too, so its poses profit from the narrow views.
  ChooseStationPoses(sorted, result.levels, &poses);
  std::vector<ZoomBundleLevel> bundle;
  for (std::size_t i = 0; i < result.levels.size(); ++i)
    if (i == 0 || result.levels[i].known_poses)
      bundle.push_back({sorted[i].zoom, &sorted[i].views, &result.levels[i].fit});
  if (bundle.size() > 1) {
    const MonoCalibration widest = result.levels.front().fit;
    result.bundle = RefineZoomBundle(bundle, poses, widest, options.fix_aspect_ratio);
    for (std::size_t i = 0; i < result.levels.size(); ++i) {
      const CameraIntrinsics k = result.levels[i].fit.Intrinsics();
      samples[i] = {result.levels[i].zoom, k.fx, k.fy, k.k1};
    }
  }
  if (samples.size() == 1) {
    result.model = ZoomCameraModel::Fixed(result.levels.front().fit.Intrinsics());
  } else {
    result.model =
        ZoomCameraModel::FitFromSamples(samples, image_size.width, image_size.height, pp.x, pp.y);
    result.model.zoom_max = std::max(zoom_max, samples.back().zoom);
    result.model.zoom_min = std::min(result.model.zoom_min, samples.front().zoom);
    double sum = 0;
    for (auto& r : result.levels) {
      const CameraIntrinsics at = result.model.AtZoom(r.zoom);
      r.fx_fit_residual_px = r.fit.Intrinsics().fx - at.fx;
      r.fy_fit_residual_px = r.fit.Intrinsics().fy - at.fy;
      sum +=
          r.fx_fit_residual_px * r.fx_fit_residual_px + r.fy_fit_residual_px * r.fy_fit_residual_px;
    }
    result.focal_fit_rms_px = std::sqrt(sum / (2.0 * result.levels.size()));
  }
  if (!result.model.Check())
    throw std::runtime_error("zoom calibration: the fitted model is outside the physical bounds");
  return result;
}

}  // namespace ag::calib
