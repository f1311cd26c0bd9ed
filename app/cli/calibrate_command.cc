// `activegaze-cli calibrate --images DIR [--right-images DIR] --board SPEC ...`: the camera
// calibration of core/calibration on folders of captured views (docs/calibration.md): per zoom
// level Zhang's method, the zoom centre from a zoom sweep, the zoom model fit, and with a right
// camera the stereo extrinsics; the camera YAML the engine loads, ROS camera_info files and a
// JSON report. Refuses to save a fit whose reprojection error is out of bounds, saying why.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "core/calibration/stereo_calibration.h"
#include "core/calibration/zoom_calibration.h"
#include "core/geometry/camera_io.h"
#include "core/util/file_io.h"
#include "core/util/image_file.h"
#include "core/util/strict_number.h"

namespace ag::cli {

const char kCalibrateUsage[] =
    "calibrate options:\n"
    "  --images DIR           the left (or only) camera's views: images, or one folder per zoom\n"
    "                         named zoom_FACTOR (zoom_1, zoom_1.26, ...) and a zoom_sweep folder\n"
    "  --right-images DIR     the right camera's views, laid out and named as the left's\n"
    "  --board SPEC           chessboard:COLSxROWS:SQUARE_M (inner corners) or\n"
    "                         charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT (squares; DICT e.g. 4X4_50)\n"
    "  --distortion MODEL     k1 (the engine's model, default) or opencv5 (k1 k2 p1 p2 k3)\n"
    "  --fix-aspect-ratio     hold fx = fy\n"
    "  --zoom-max Z           the lens's largest zoom factor (default: the largest calibrated)\n"
    "  --max-rms-px PX        refuse a fit whose RMS exceeds this (default 1.0)\n"
    "  --min-views N          refuse a zoom with fewer usable views (default 8)\n"
    "  --out-camera FILE.yml  the left camera's model (ActiveGaze camera YAML)\n"
    "  --out-right-camera FILE.yml  the right camera's model\n"
    "  --ros-dir DIR          ROS camera_info YAML per camera and zoom\n"
    "  --report REPORT.json   what was measured (docs/calibration.md)\n";

namespace {

using calib::BoardDetection;
using calib::BoardSpec;
using calib::CalibrationView;

struct Level {
  double zoom = 1.0;
  std::string folder;
  std::vector<std::string> files;
};

// The zoom levels of a camera folder: zoom_FACTOR subfolders, or the folder itself at 1x.
std::vector<Level> Levels(const std::string& dir, std::optional<std::string>* sweep) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw std::invalid_argument(dir + ": not a folder of images");
  auto images = [](const fs::path& folder) {
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(folder)) {
      std::string ext = e.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
      if (e.is_regular_file() &&
          (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".pgm"))
        files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
  };
  std::vector<Level> levels;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_directory()) continue;
    const std::string name = e.path().filename().string();
    if (name == "zoom_sweep") {
      *sweep = e.path().string();
    } else if (name.rfind("zoom_", 0) == 0) {
      const auto z = ParseStrictDouble(name.substr(5));
      if (!z || !(*z >= 1.0 && *z <= 100.0))
        throw std::invalid_argument(e.path().string() +
                                    ": a zoom folder is named zoom_FACTOR, FACTOR 1-100");
      levels.push_back({*z, e.path().string(), images(e.path())});
    }
  }
  if (levels.empty()) levels.push_back({1.0, dir, images(dir)});
  std::sort(levels.begin(), levels.end(), [](auto& a, auto& b) { return a.zoom < b.zoom; });
  for (const auto& l : levels)
    if (l.files.empty()) throw std::invalid_argument(l.folder + ": no .png/.jpg images");
  return levels;
}

struct Detected {
  std::vector<std::optional<CalibrationView>> views;  // per file, nullopt when rejected
  cv::Size size;
};

Detected DetectAll(const std::vector<std::string>& files, const BoardSpec& spec,
                   const std::string& camera, nlohmann::json* rejected) {
  Detected d;
  for (const auto& file : files) {
    const cv::Mat image = ReadImageFile(file, "calibration view", cv::IMREAD_GRAYSCALE);
    if (d.size.area() == 0) d.size = image.size();
    const std::string name = std::filesystem::path(file).filename().string();
    if (image.size() != d.size) {
      rejected->push_back({{"camera", camera}, {"view", file}, {"reason", "another image size"}});
      d.views.emplace_back();
      continue;
    }
    const BoardDetection det = calib::DetectBoard(image, spec);
    if (!det.Found()) {
      rejected->push_back({{"camera", camera}, {"view", file}, {"reason", det.problem}});
      d.views.emplace_back();
      continue;
    }
    d.views.emplace_back(calib::MakeView(file, det, spec));
  }
  return d;
}

std::vector<CalibrationView> Usable(const Detected& d) {
  std::vector<CalibrationView> v;
  for (const auto& view : d.views)
    if (view) v.push_back(*view);
  return v;
}

// Leave-one-in-four-out: the RMS of each quarter of the views under intrinsics fitted on the
// other three quarters (nan with fewer than 8 views).
double CrossValidatedRms(const std::vector<CalibrationView>& views, cv::Size size,
                         const calib::MonoCalibrationOptions& options) {
  if (views.size() < 8) return std::nan("");
  double sum = 0;
  std::size_t n = 0;
  for (int fold = 0; fold < 4; ++fold) {
    std::vector<CalibrationView> fit, held;
    for (std::size_t i = 0; i < views.size(); ++i) (i % 4 == static_cast<std::size_t>(fold) ? held : fit).push_back(views[i]);
    const double rms = calib::HeldOutRmsPx(calib::CalibrateMono(fit, size, options), held);
    std::size_t points = 0;
    for (const auto& v : held) points += v.image_points.size();
    sum += rms * rms * points;
    n += points;
  }
  return std::sqrt(sum / n);
}

struct CameraResult {
  calib::ZoomCalibration zoom;
  std::vector<std::vector<CalibrationView>> views;  // per level, usable
  std::vector<Detected> detected;                   // per level
  std::vector<double> held_out_rms_px;
  calib::Coverage coverage;  // at the widest zoom
};

CameraResult CalibrateCamera(const std::vector<Level>& levels,
                             const std::optional<std::string>& sweep, const BoardSpec& spec,
                             const std::string& camera, const calib::MonoCalibrationOptions& o,
                             double zoom_max, nlohmann::json* rejected) {
  CameraResult r;
  std::vector<calib::ZoomLevelViews> zoom_levels;
  cv::Size size;
  for (const auto& level : levels) {
    r.detected.push_back(DetectAll(level.files, spec, camera, rejected));
    if (size.area() == 0) size = r.detected.back().size;
    if (r.detected.back().size != size)
      throw std::runtime_error(level.folder + ": images of another size than the first zoom's");
    r.views.push_back(Usable(r.detected.back()));
    zoom_levels.push_back({level.zoom, r.views.back()});
  }
  std::optional<calib::ZoomCentreFit> centre;
  if (sweep) {
    std::optional<std::string> none;
    const std::vector<Level> sweep_level = Levels(*sweep, &none);
    const Detected d = DetectAll(sweep_level.front().files, spec, camera + " zoom sweep", rejected);
    std::vector<BoardDetection> by_zoom;
    for (const auto& v : d.views)
      if (v) by_zoom.push_back({v->image_points, v->ids, ""});
    centre = calib::FitZoomCentre(calib::OrbitsFromDetections(by_zoom));
  }
  r.zoom = calib::CalibrateZoomCamera(zoom_levels, size, centre, zoom_max, o);
  for (std::size_t i = 0; i < r.zoom.levels.size(); ++i) {
    calib::MonoCalibrationOptions held = o;
    const cv::Mat& k = r.zoom.levels[i].fit.camera_matrix;
    if (levels.size() > 1 || centre)
      held.fixed_principal_point_px = cv::Point2d(k.at<double>(0, 2), k.at<double>(1, 2));
    r.held_out_rms_px.push_back(CrossValidatedRms(r.views[i], size, held));
  }
  std::vector<calib::ViewPose> poses;
  for (const auto& v : r.views.front())
    if (const auto p = calib::MeasureViewPose(v, spec, size)) poses.push_back(*p);
  r.coverage = calib::MeasureCoverage(poses);
  return r;
}

nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

}  // namespace

int CalibrateCommand(const std::vector<std::string>& args) {
  const CommandLine cl(args,
                       {"images", "right-images", "board", "distortion", "zoom-max",
                        "max-rms-px", "min-views", "out-camera", "out-right-camera", "ros-dir", "report"},
                       {"fix-aspect-ratio"});
  const auto images = cl.Value("images"), right_images = cl.Value("right-images");
  const auto board = cl.Value("board"), out_camera = cl.Value("out-camera");
  const auto report_path = cl.Value("report");
  if (!images || !board || !out_camera || !report_path)
    throw std::invalid_argument(
        "calibrate needs --images DIR --board SPEC --out-camera FILE.yml --report REPORT.json");
  const BoardSpec spec = calib::ParseBoardSpec(*board);
  calib::MonoCalibrationOptions o;
  const std::string distortion = cl.Value("distortion").value_or("k1");
  if (distortion == "opencv5")
    o.distortion = calib::DistortionModel::kOpenCv5;
  else if (distortion != "k1")
    throw std::invalid_argument("--distortion " + QuoteForError(distortion) +
                                ": give k1 or opencv5");
  o.fix_aspect_ratio = cl.Has("fix-aspect-ratio");
  const double max_rms = cl.Number("max-rms-px", 1.0);
  const double min_views = cl.Number("min-views", 8);
  if (!(min_views >= 3 && min_views <= 1000 && min_views == std::floor(min_views)))
    throw std::invalid_argument("--min-views: give a whole number 3-1000");
  if (!(max_rms > 0 && max_rms <= 100))
    throw std::invalid_argument("--max-rms-px: give 0-100 px");
  const double zoom_max = cl.Number("zoom-max", 0.0);
  if (cl.Has("zoom-max") && !(zoom_max >= 1 && zoom_max <= 100))
    throw std::invalid_argument("--zoom-max: give 1-100");
  const auto out_right = cl.Value("out-right-camera");
  if (out_right && !right_images)
    throw std::invalid_argument("--out-right-camera needs --right-images");
  std::optional<std::string> left_sweep, right_sweep;
  const std::vector<Level> left_levels = Levels(*images, &left_sweep);
  std::vector<Level> right_levels;
  if (right_images) right_levels = Levels(*right_images, &right_sweep);
  // Every image read is an input no output may replace.
  std::vector<std::string> inputs = {*images};
  if (right_images) inputs.push_back(*right_images);
  for (const std::vector<Level>* levels :
       std::initializer_list<const std::vector<Level>*>{&left_levels, &right_levels})
    for (const auto& l : *levels) inputs.insert(inputs.end(), l.files.begin(), l.files.end());
  for (const auto& sweep : {left_sweep, right_sweep})
    if (sweep) {
      std::optional<std::string> none;
      for (const auto& l : Levels(*sweep, &none))
        inputs.insert(inputs.end(), l.files.begin(), l.files.end());
    }
  CheckOutputPath(*out_camera, "--out-camera", inputs);
  CheckOutputPath(*report_path, "--report", inputs);
  if (out_right) CheckOutputPath(*out_right, "--out-right-camera", inputs);
  const auto ros_dir = cl.Value("ros-dir");
  if (ros_dir && !std::filesystem::is_directory(*ros_dir))
    throw std::invalid_argument("--ros-dir " + *ros_dir + ": not a folder");

  nlohmann::json report, rejected = nlohmann::json::array();
  report["board"] = spec.ToString();
  report["distortion"] = distortion;
  std::map<std::string, CameraResult> cameras;
  cameras["left"] =
      CalibrateCamera(left_levels, left_sweep, spec, "left", o, zoom_max, &rejected);
  if (right_images) {
    if (right_levels.size() != left_levels.size())
      throw std::runtime_error(*right_images + ": " + std::to_string(right_levels.size()) +
                               " zoom levels, the left camera has " +
                               std::to_string(left_levels.size()));
    for (std::size_t i = 0; i < left_levels.size(); ++i)
      if (right_levels[i].zoom != left_levels[i].zoom ||
          right_levels[i].files.size() != left_levels[i].files.size())
        throw std::runtime_error(right_levels[i].folder + ": not the same zooms and number of " +
                                 "views as " + left_levels[i].folder +
                                 " (views are paired in name order)");
    cameras["right"] =
        CalibrateCamera(right_levels, right_sweep, spec, "right", o, zoom_max, &rejected);
  }

  std::vector<std::string> problems;
  for (const auto& [name, c] : cameras) {
    nlohmann::json zooms, rms, held, fx, fy, k1, used;
    for (std::size_t i = 0; i < c.zoom.levels.size(); ++i) {
      const auto& level = c.zoom.levels[i];
      const CameraIntrinsics k = level.fit.Intrinsics();
      zooms.push_back(level.zoom);
      rms.push_back(level.fit.rms_px);
      held.push_back(Finite(c.held_out_rms_px[i]));
      fx.push_back(k.fx);
      fy.push_back(k.fy);
      k1.push_back(k.k1);
      used.push_back(level.fit.view_names.size());
      char where[96];
      std::snprintf(where, sizeof where, "%s camera at zoom %gx: RMS %.3f px", name.c_str(),
                    level.zoom, level.fit.rms_px);
      if (static_cast<double>(level.fit.view_names.size()) < min_views)
        problems.push_back(std::string(where) + ", but only " +
                           std::to_string(level.fit.view_names.size()) + " views (--min-views " +
                           std::to_string(static_cast<int>(min_views)) +
                           "): take more views" +
                           (c.coverage.Advice().empty() ? "" : "; " + c.coverage.Advice()));
      if (level.fit.rms_px > max_rms)
        problems.push_back(std::string(where) + " is above --max-rms-px " +
                           std::to_string(max_rms) + " (wrong --board, or blurred views?)");
      if (std::isfinite(c.held_out_rms_px[i]) && c.held_out_rms_px[i] > 2 * max_rms)
        problems.push_back(std::string(where) + ", but views left out of the fit reproject at " +
                           std::to_string(c.held_out_rms_px[i]) +
                           " px: the views do not constrain the camera (add varied views)");
    }
    report["zooms"][name] = zooms;
    report["rms_px"][name] = rms;
    report["held_out_rms_px"][name] = held;
    report["fx_px"][name] = fx;
    report["fy_px"][name] = fy;
    report["k1"][name] = k1;
    report["views_used"][name] = used;
    report["zoom_centre_px"][name] = {c.zoom.model.zoom_centre_x, c.zoom.model.zoom_centre_y};
    report["zoom_centre_source"][name] = c.zoom.centre ? "zoom sweep" : "widest zoom's fit";
    if (c.zoom.centre) {
      report["zoom_centre_orbit_residual_px"][name] = c.zoom.centre->orbit_residual_px;
      report["zoom_centre_rms_px"][name] = c.zoom.centre->rms_px;
    }
    report["focal_fit_rms_px"][name] = c.zoom.focal_fit_rms_px;
    report["coverage"][name] = {{"x", c.coverage.x},       {"y", c.coverage.y},
                                {"size", c.coverage.size}, {"skew", c.coverage.skew},
                                {"advice", c.coverage.Advice()}};
    if (!c.coverage.Enough())
      std::fprintf(stderr, "calibrate: %s camera: %s\n", name.c_str(),
                   c.coverage.Advice().c_str());
  }
  report["views_rejected"] = rejected;

  std::optional<calib::StereoCalibration> stereo;
  if (right_images) {
    std::vector<calib::StereoPair> pairs;
    const auto& l = cameras["left"].detected.front().views;
    const auto& r = cameras["right"].detected.front().views;
    std::vector<CalibrationView> lv, rv;
    for (std::size_t i = 0; i < l.size(); ++i)
      if (l[i] && r[i]) {
        lv.push_back(*l[i]);
        rv.push_back(*r[i]);
      }
    pairs = calib::PairViews(lv, rv);
    const auto& lfit = cameras["left"].zoom.levels.front().fit;
    const auto& rfit = cameras["right"].zoom.levels.front().fit;
    stereo = calib::CalibrateStereo(pairs, lfit, rfit);
    const calib::StereoValidation v = calib::ValidateStereo(pairs, lfit, rfit, *stereo, spec);
    report["stereo"] = {{"zoom", left_levels.front().zoom},
                        {"pairs", stereo->pairs},
                        {"rms_px", stereo->rms_px},
                        {"epipolar_rms_px", Finite(v.epipolar_rms_px)},
                        {"triangulation_rms_m", Finite(v.triangulation_rms_m)},
                        {"rotation", std::vector<double>(stereo->rotation.begin<double>(),
                                                         stereo->rotation.end<double>())},
                        {"translation_m",
                         std::vector<double>(stereo->translation.begin<double>(),
                                             stereo->translation.end<double>())}};
    report["baseline_m"] = stereo->baseline_m;
    if (stereo->rms_px > max_rms)
      problems.push_back("stereo RMS " + std::to_string(stereo->rms_px) +
                         " px is above --max-rms-px (are the left and right views paired?)");
  }
  report["saved"] = problems.empty();
  report["problems"] = problems;
  ReplaceTextFile(*report_path, report.dump(2) + "\n", "calibration report");
  if (!problems.empty()) {
    for (const auto& p : problems) std::fprintf(stderr, "calibrate: %s\n", p.c_str());
    throw std::runtime_error("calibration not saved (the report says why: " + *report_path + ")");
  }
  if (o.distortion == calib::DistortionModel::kOpenCv5)
    std::fprintf(stderr,
                 "calibrate: the camera YAML keeps k1 only (the engine's model); the ROS files "
                 "have all five terms. For the engine, calibrate with --distortion k1.\n");
  WriteZoomCameraYaml(*out_camera, cameras["left"].zoom.model);
  if (out_right) WriteZoomCameraYaml(*out_right, cameras["right"].zoom.model);
  if (ros_dir) {
    for (const auto& [name, c] : cameras)
      for (const auto& level : c.zoom.levels) {
        char file[64];
        std::snprintf(file, sizeof file, "%s_zoom%.2f.yaml", name.c_str(), level.zoom);
        ReplaceTextFile((std::filesystem::path(*ros_dir) / file).string(),
                        calib::RosCameraInfoYaml(name, level.fit), "ROS camera_info");
      }
  }
  for (const auto& [name, c] : cameras)
    for (const auto& level : c.zoom.levels)
      std::fprintf(stderr, "calibrate: %s camera, zoom %gx: %zu views, RMS %.3f px, fx %.2f px\n",
                   name.c_str(), level.zoom, level.fit.view_names.size(), level.fit.rms_px,
                   level.fit.Intrinsics().fx);
  if (stereo)
    std::fprintf(stderr, "calibrate: stereo: %d pairs, RMS %.3f px, baseline %.4f m\n",
                 stereo->pairs, stereo->rms_px, stereo->baseline_m);
  return 0;
}

}  // namespace ag::cli
