#include "core/calibration/procedure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include <opencv2/calib3d.hpp>
#include <stdexcept>

namespace ag::calib {
namespace {

std::string ViewName(const char* camera, int station, double zoom) {
  std::ostringstream out;
  out << camera << " station " << station << " zoom " << zoom;
  return out.str();
}

// Leave-one-in-four-out: the RMS of each quarter of the views under intrinsics fitted on the
// other three quarters (nan with fewer than 8 views).
double CrossValidatedRms(const std::vector<CalibrationView>& views, cv::Size size,
                         const MonoCalibrationOptions& options) {
  if (views.size() < 8) return std::nan("");
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t fold = 0; fold < 4; ++fold) {
    std::vector<CalibrationView> fit, held;
    for (std::size_t i = 0; i < views.size(); ++i) (i % 4 == fold ? held : fit).push_back(views[i]);
    const double rms = HeldOutRmsPx(CalibrateMono(fit, size, options), held);
    std::size_t points = 0;
    for (const auto& v : held) points += v.image_points.size();
    sum += rms * rms * points;
    n += points;
  }
  return std::sqrt(sum / n);
}

// Misdetections: a corner more than max(2 px, 5 x the level's median corner error) from where the
// level's own Zhang fit puts it is dropped, and a view left with fewer than 6 corners, or whose
// RMS is above max(1 px, 3 x the median view RMS), is dropped whole. Returns what was dropped.
std::vector<Rejection> DropOutliers(ZoomLevelViews* level, cv::Size size,
                                    const MonoCalibrationOptions& options,
                                    const std::string& camera) {
  std::vector<Rejection> dropped;
  MonoCalibration fit;
  try {
    fit = CalibrateMono(level->views, size, options);
  } catch (const std::exception&) {
    return dropped;  // too few views to judge: CalibrateZoomCamera will say so
  }
  std::vector<double> errors;
  std::vector<std::vector<double>> per_view;
  std::size_t used = 0;
  for (const auto& v : level->views) {
    per_view.emplace_back();
    if (static_cast<int>(v.image_points.size()) < options.min_points_per_view) continue;
    std::vector<cv::Point2f> projected;
    cv::projectPoints(v.object_points, fit.rvecs[used], fit.tvecs[used], fit.camera_matrix,
                      fit.distortion, projected);
    ++used;
    for (std::size_t i = 0; i < projected.size(); ++i) {
      per_view.back().push_back(cv::norm(projected[i] - v.image_points[i]));
      errors.push_back(per_view.back().back());
    }
  }
  if (errors.empty()) return dropped;
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  const double corner_bound = std::max(2.0, 5.0 * errors[errors.size() / 2]);
  std::vector<double> view_rms;
  for (const auto& e : per_view) {
    double sum = 0;
    for (double x : e) sum += x * x;
    view_rms.push_back(e.empty() ? 0.0 : std::sqrt(sum / e.size()));
  }
  std::vector<double> sorted_rms = view_rms;
  std::nth_element(sorted_rms.begin(), sorted_rms.begin() + sorted_rms.size() / 2,
                   sorted_rms.end());
  const double view_bound = std::max(1.0, 3.0 * sorted_rms[sorted_rms.size() / 2]);
  std::vector<CalibrationView> kept;
  for (std::size_t k = 0; k < level->views.size(); ++k) {
    CalibrationView v = level->views[k];
    std::ostringstream why;
    why.precision(3);
    if (!per_view[k].empty() && view_rms[k] > view_bound) {
      why << "reprojection error " << view_rms[k]
          << " px (the level's views: " << sorted_rms[sorted_rms.size() / 2]
          << " px): a misdetected board?";
      dropped.push_back({camera, v.name, why.str()});
      continue;
    }
    if (!per_view[k].empty()) {
      CalibrationView clean = v;
      clean.image_points.clear();
      clean.object_points.clear();
      clean.ids.clear();
      for (std::size_t i = 0; i < v.ids.size(); ++i)
        if (per_view[k][i] <= corner_bound) {
          clean.image_points.push_back(v.image_points[i]);
          clean.object_points.push_back(v.object_points[i]);
          clean.ids.push_back(v.ids[i]);
        }
      if (clean.ids.size() < 6) {
        dropped.push_back({camera, v.name, "fewer than 6 corners agree with the fit"});
        continue;
      }
      if (clean.ids.size() < v.ids.size()) {
        why << v.ids.size() - clean.ids.size() << " of " << v.ids.size() << " corners more than "
            << corner_bound << " px off: dropped";
        dropped.push_back({camera, v.name, why.str()});
      }
      v = std::move(clean);
    }
    kept.push_back(std::move(v));
  }
  level->views = std::move(kept);
  return dropped;
}

}  // namespace

bool CapturePlan::Check() const {
  if (zooms.empty() || sweep_steps < 0 || sweep_steps > 1000) return false;
  for (std::size_t i = 0; i < zooms.size(); ++i)
    if (!(zooms[i] >= 1.0 && zooms[i] <= 100.0) || (i > 0 && zooms[i] <= zooms[i - 1]))
      return false;
  return true;
}

Captured CaptureViews(CalibrationCapture& capture, const BoardSpec& spec, const CapturePlan& plan,
                      const DetectOptions& detect, const FrameSink& sink) {
  if (!plan.Check())
    throw std::invalid_argument("calibration: the zooms must be 1-100 and increase");
  Captured c;
  for (double z : plan.zooms) {
    c.left.levels.push_back({z, {}});
    c.right.levels.push_back({z, {}});
  }
  auto detect_into = [&](const cv::Mat& image, const char* camera, int station, double zoom,
                         CameraViews* views) -> std::optional<BoardDetection> {
    if (views->image_size.area() == 0) views->image_size = image.size();
    const std::string name = ViewName(camera, station, zoom);
    if (image.size() != views->image_size) {
      c.rejected.push_back({camera, name, "another image size"});
      return std::nullopt;
    }
    const BoardDetection d = DetectBoard(image, spec, detect);
    if (!d.Found()) {
      c.rejected.push_back({camera, name, d.problem});
      return std::nullopt;
    }
    return d;
  };
  for (int station = 0; station < capture.StationCount(); ++station) {
    capture.GoToStation(station);
    for (std::size_t i = 0; i < plan.zooms.size(); ++i) {
      capture.SetZoom(plan.zooms[i]);
      const std::array<cv::Mat, 2> frames = capture.Grab();
      ++c.frames;
      if (sink) sink({CapturedFrame::Kind::kView, station, plan.zooms[i], 0, {}}, frames);
      for (int side = 0; side < 2; ++side) {
        const char* camera = side == 0 ? "left" : "right";
        CameraViews& views = side == 0 ? c.left : c.right;
        if (const auto d = detect_into(frames[side], camera, station, plan.zooms[i], &views)) {
          CalibrationView v = MakeView(ViewName(camera, station, plan.zooms[i]), *d, spec);
          v.station = station;
          views.levels[i].views.push_back(std::move(v));
        }
      }
    }
    if (station == plan.sweep_station && plan.sweep_steps >= 2) {
      const double lo = plan.zooms.front(), hi = plan.zooms.back();
      for (int k = 0; k < plan.sweep_steps; ++k) {
        const double z = lo * std::pow(hi / lo, k / double(plan.sweep_steps - 1));
        capture.SetZoom(z);
        const std::array<cv::Mat, 2> frames = capture.Grab();
        ++c.frames;
        if (sink) sink({CapturedFrame::Kind::kSweep, station, z, k, {}}, frames);
        for (int side = 0; side < 2; ++side) {
          const char* camera = side == 0 ? "left" : "right";
          CameraViews& views = side == 0 ? c.left : c.right;
          if (const auto d = detect_into(frames[side], camera, station, z, &views))
            views.sweep.push_back(*d);
        }
      }
    }
  }
  return c;
}

CameraCalibrationResult CalibrateCameraViews(const CameraViews& input, const BoardSpec& spec,
                                             const MonoCalibrationOptions& options, double zoom_max,
                                             const std::string& camera) {
  if (input.levels.empty()) throw std::runtime_error("calibration: no zoom levels");
  CameraCalibrationResult r;
  std::optional<ZoomCentreFit> centre;
  if (!input.sweep.empty()) centre = FitZoomCentre(OrbitsFromDetections(input.sweep));
  CameraViews views = input;
  MonoCalibrationOptions screen = options;
  if (centre)
    screen.fixed_principal_point_px = cv::Point2d(centre->centre_px.x(), centre->centre_px.y());
  for (auto& level : views.levels) {
    const std::vector<Rejection> dropped = DropOutliers(&level, views.image_size, screen, camera);
    r.dropped.insert(r.dropped.end(), dropped.begin(), dropped.end());
  }
  r.zoom = CalibrateZoomCamera(views.levels, views.image_size, centre, zoom_max, options);
  r.views = views;
  // CalibrateZoomCamera sorts by zoom; so do the held-out checks.
  std::vector<const ZoomLevelViews*> sorted;
  for (const auto& l : views.levels) sorted.push_back(&l);
  std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->zoom < b->zoom; });
  for (std::size_t i = 0; i < r.zoom.levels.size(); ++i) {
    MonoCalibrationOptions held = options;
    const cv::Mat& k = r.zoom.levels[i].fit.camera_matrix;
    if (r.zoom.levels.size() > 1 || centre)
      held.fixed_principal_point_px = cv::Point2d(k.at<double>(0, 2), k.at<double>(1, 2));
    // Narrow zooms fitted at known poses are checked the same way (Zhang on the folds): where
    // that is weak it shows as a larger held-out error, never as a smaller one.
    held.initial_focal_px = k.at<double>(0, 0);
    double rms = std::nan("");
    try {
      rms = CrossValidatedRms(sorted[i]->views, views.image_size, held);
    } catch (const std::exception&) {
      // A fold too small to fit: no held-out figure for this zoom.
    }
    r.held_out_rms_px.push_back(rms);
  }
  std::vector<ViewPose> poses;
  for (const auto& v : sorted.front()->views)
    if (const auto p = MeasureViewPose(v, spec, views.image_size)) poses.push_back(*p);
  r.coverage = MeasureCoverage(poses);
  return r;
}

std::vector<StereoPair> WidestZoomPairs(const CameraViews& left, const CameraViews& right) {
  if (left.levels.empty() || right.levels.empty()) return {};
  auto widest = [](const CameraViews& c) {
    const ZoomLevelViews* w = &c.levels.front();
    for (const auto& l : c.levels)
      if (l.zoom < w->zoom) w = &l;
    return w;
  };
  const ZoomLevelViews* l = widest(left);
  const ZoomLevelViews* r = widest(right);
  std::map<int, const CalibrationView*> right_by_station;
  for (const auto& v : r->views) right_by_station[v.station] = &v;
  std::vector<CalibrationView> lv, rv;
  for (const auto& v : l->views) {
    const auto it = right_by_station.find(v.station);
    if (v.station < 0 || it == right_by_station.end()) continue;
    lv.push_back(v);
    rv.push_back(*it->second);
  }
  return PairViews(lv, rv);
}

std::vector<JointState> KinematicJointPlan(const JointState& home, double pan_step_rad,
                                           double tilt_step_rad, double vergence_step_rad) {
  std::vector<JointState> plan;
  // Pan with the vergences turned back by as much: the cameras keep their directions while their
  // centres travel (translation is what a board seen at one depth measures worst). At each pan
  // and tilt, the cameras also turn: both together one way, or toward each other.
  int k = 0;
  for (int p = -2; p <= 2; ++p)
    for (int t = -1; t <= 1; ++t, ++k) {
      JointState q = home;
      q.pan_rad += p * pan_step_rad;
      q.left_vergence_rad -= p * pan_step_rad;
      q.right_vergence_rad -= p * pan_step_rad;
      q.tilt_rad += t * tilt_step_rad;
      plan.push_back(q);
      const double s = k % 2 == 0 ? 1.0 : -1.0;
      JointState turned = q;
      turned.left_vergence_rad += s * vergence_step_rad;
      turned.right_vergence_rad += s * vergence_step_rad;
      plan.push_back(turned);
      JointState verged = q;
      verged.left_vergence_rad -= s * vergence_step_rad;
      verged.right_vergence_rad += s * vergence_step_rad;
      plan.push_back(verged);
    }
  return plan;
}

namespace {

// Moves the head through `joints` at the zoom set and takes a stereo view at each (both images'
// detections, or a rejection of each image without the board).
void GrabKinematicPairs(CalibrationCapture& capture, const BoardSpec& spec, int station,
                        double zoom, const std::vector<JointState>& joints,
                        const std::string& prefix, CapturedFrame::Kind kind,
                        const DetectOptions& detect, const FrameSink& sink,
                        std::vector<KinematicView>* left, std::vector<KinematicView>* right,
                        std::vector<Rejection>* rejected) {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const std::optional<JointState> reading = capture.MoveJoints(joints[i]);
    if (!reading)
      throw std::runtime_error("kinematic calibration: this capture cannot move the head");
    const std::array<cv::Mat, 2> frames = capture.Grab();
    if (sink) sink({kind, station, zoom, static_cast<int>(i), *reading}, frames);
    const std::string suffix = prefix + "joints" + std::to_string(i);
    std::array<BoardDetection, 2> d;
    bool both = true;
    for (int side = 0; side < 2; ++side) {
      d[side] = DetectBoard(frames[side], spec, detect);
      if (!d[side].Found()) {
        rejected->push_back({side == 0 ? "left" : "right",
                             std::string(side == 0 ? "left_" : "right_") + suffix,
                             d[side].problem});
        both = false;
      }
    }
    if (!both) continue;
    for (int side = 0; side < 2; ++side) {
      KinematicView v;
      v.name = std::string(side == 0 ? "left_" : "right_") + suffix;
      v.eye = side == 0 ? Eye::kLeft : Eye::kRight;
      v.joints = *reading;
      v.image_points = d[side].image_points;
      v.object_points = d[side].ObjectPoints(spec);
      (side == 0 ? left : right)->push_back(std::move(v));
    }
  }
}

}  // namespace

KinematicCaptured CaptureKinematicViews(CalibrationCapture& capture, const BoardSpec& spec,
                                        int station, double zoom,
                                        const std::vector<JointState>& joints,
                                        const DetectOptions& detect, const FrameSink& sink) {
  if (station < 0 || station >= capture.StationCount())
    throw std::invalid_argument("kinematic calibration: no board station " +
                                std::to_string(station));
  KinematicCaptured c;
  capture.GoToStation(station);
  capture.SetZoom(zoom);
  GrabKinematicPairs(capture, spec, station, zoom, joints, "", CapturedFrame::Kind::kKinematic,
                     detect, sink, &c.left, &c.right, &c.rejected);
  return c;
}

std::vector<JointState> KinematicCheckJoints(const JointState& home, double pan_step_rad,
                                             double tilt_step_rad, double vergence_step_rad) {
  // (pan steps, tilt steps): the vergences turn back by the pan so the directions stay.
  const double kPanTilt[][2] = {{0.5, 0.0}, {-1.5, 0.0}, {1.5, 0.25}};
  std::vector<JointState> out;
  for (const auto& pt : kPanTilt) {
    JointState q = home;
    q.pan_rad += pt[0] * pan_step_rad;
    q.tilt_rad += pt[1] * tilt_step_rad;
    q.left_vergence_rad -= pt[0] * pan_step_rad;
    q.right_vergence_rad -= pt[0] * pan_step_rad;
    out.push_back(q);
  }
  JointState toward = home;
  toward.left_vergence_rad -= 0.5 * vergence_step_rad;
  toward.right_vergence_rad += 0.5 * vergence_step_rad;
  out.push_back(toward);
  return out;
}

std::vector<double> KinematicCheckZooms(const std::vector<double>& zooms) {
  std::vector<double> out;
  if (zooms.size() < 2) return out;
  const std::size_t n = zooms.size() - 1;  // the gaps between calibrated zooms
  for (std::size_t gap : {std::size_t{0}, n / 3, (2 * n) / 3}) {
    const double z = std::sqrt(zooms[gap] * zooms[gap + 1]);
    if (out.empty() || z > out.back() * 1.001) out.push_back(z);
  }
  return out;
}

std::vector<ZoomCheckViews> CaptureKinematicChecks(CalibrationCapture& capture,
                                                   const BoardSpec& spec, int station,
                                                   const std::vector<double>& zooms,
                                                   const std::vector<JointState>& joints,
                                                   std::vector<Rejection>* rejected,
                                                   const DetectOptions& detect,
                                                   const FrameSink& sink) {
  std::vector<ZoomCheckViews> out;
  for (double zoom : zooms) {
    capture.SetZoom(zoom);
    ZoomCheckViews z;
    z.zoom = zoom;
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "zoom%.3g_", zoom);
    GrabKinematicPairs(capture, spec, station, zoom, joints, prefix,
                       CapturedFrame::Kind::kKinematicCheck, detect, sink, &z.left, &z.right,
                       rejected);
    out.push_back(std::move(z));
  }
  return out;
}

void AddKinematicStation(int station, const std::vector<KinematicView>& left,
                         const std::vector<KinematicView>& right, KinematicSet* set) {
  set->stations.push_back(station);
  for (std::size_t i = 0; i < std::min(left.size(), right.size()); ++i) {
    KinematicView l = left[i], r = right[i];
    l.station = r.station = station;
    if (i % 5 == 2) {
      set->check_left.push_back(std::move(l));
      set->check_right.push_back(std::move(r));
    } else {
      set->fit.push_back(std::move(l));
      set->fit.push_back(std::move(r));
    }
  }
}

double ZoomCheckBoundPx(double zoom, double fit_zoom, double max_rms_px) {
  return 2.0 * max_rms_px * std::max(1.0, zoom / fit_zoom);
}

bool ZoomCheckPasses(const ZoomCheckResult& check, double fit_zoom, double max_rms_px) {
  return check.check.pairs == 0 ||
         check.check.epipolar_rms_px <= ZoomCheckBoundPx(check.zoom, fit_zoom, max_rms_px);
}

void AddZoomCheck(int station, double zoom, const std::vector<KinematicView>& left,
                  const std::vector<KinematicView>& right, KinematicSet* set) {
  auto it = std::find_if(set->zoom_checks.begin(), set->zoom_checks.end(),
                         [&](const ZoomCheckViews& z) { return std::abs(z.zoom / zoom - 1) < 1e-3; });
  if (it == set->zoom_checks.end()) {
    it = std::find_if(set->zoom_checks.begin(), set->zoom_checks.end(),
                      [&](const ZoomCheckViews& z) { return z.zoom > zoom; });
    it = set->zoom_checks.insert(it, ZoomCheckViews{zoom, {}, {}});
  }
  for (std::size_t i = 0; i < std::min(left.size(), right.size()); ++i) {
    KinematicView l = left[i], r = right[i];
    l.station = r.station = station;
    it->left.push_back(std::move(l));
    it->right.push_back(std::move(r));
  }
}

KinematicFit FitKinematicSet(const KinematicSet& set,
                             const std::array<CameraIntrinsics, 2>& intrinsics,
                             const std::array<const ZoomCameraModel*, 2>& zoom_models) {
  KinematicFit f;
  f.result = CalibrateHandEye(set.fit, intrinsics, HeadGeometry::Default());
  // The checks with the intrinsics the engine will use (the camera files'), not the refined ones.
  f.check = ValidateKinematics(set.check_left, set.check_right, intrinsics, f.result.geometry,
                               f.result.base_from_board);
  std::vector<KinematicView> check = set.check_left;
  check.insert(check.end(), set.check_right.begin(), set.check_right.end());
  f.held_out_views = static_cast<int>(check.size());
  f.held_out_rms_px =
      check.empty() ? std::nan("")
                    : KinematicRmsPx(check, intrinsics, f.result.geometry, f.result.base_from_board);
  if (!zoom_models[0] || !zoom_models[1]) return f;
  for (const ZoomCheckViews& z : set.zoom_checks) {
    ZoomCheckResult r;
    r.zoom = z.zoom;
    std::array<CameraIntrinsics, 2> at;
    for (int e = 0; e < 2; ++e) {
      const ZoomCameraModel& m = *zoom_models[e];
      at[e] = m.AtZoom(std::clamp(z.zoom, m.zoom_min, m.zoom_max));
    }
    r.check = ValidateKinematics(z.left, z.right, at, f.result.geometry, f.result.base_from_board);
    std::vector<KinematicView> views = z.left;
    views.insert(views.end(), z.right.begin(), z.right.end());
    r.views = static_cast<int>(views.size());
    r.rms_px = views.empty() ? std::nan("")
                             : KinematicRmsPx(views, at, f.result.geometry, f.result.base_from_board);
    f.zoom_checks.push_back(r);
  }
  return f;
}

}  // namespace ag::calib
