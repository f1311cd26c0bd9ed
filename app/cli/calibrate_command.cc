// `activegaze-cli calibrate --images DIR [--right-images DIR] --board SPEC ...`: the camera
// calibration of core/calibration on folders of captured views (docs/calibration.md): per zoom
// level Zhang's method, the zoom centre from a zoom sweep, the zoom model fit, and with a right
// camera the stereo extrinsics; the camera YAML the engine loads, ROS camera_info files and a
// JSON report. Refuses to save a fit whose reprojection error is out of bounds, saying why.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/cli/calibrate_kinematics.h"
#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/resources.h"
#include "core/calibration/joint_readings.h"
#include "core/calibration/procedure.h"
#include "core/geometry/camera_io.h"
#include "core/geometry/kinematics_io.h"
#include "core/pipeline/live_calibration_capture.h"
#include "core/pipeline/live_head.h"
#include "core/sensors/opencv_camera_source.h"
#include "core/sim/sim_calibration_capture.h"
#include "core/sim/stereo_rig.h"
#include "core/util/file_io.h"
#include "core/util/image_file.h"
#include "core/util/strict_number.h"

namespace ag::cli {

const char kCalibrateUsage[] =
    "calibrate options:\n"
    "  --scenario FILE        a scenario with a calibration_board: the simulated head takes the\n"
    "                         views itself, and the report adds the errors against the truth\n"
    "  --seed N               with --scenario: the sensor noise's seed\n"
    "  --zooms LIST           with --scenario or live: the zooms, e.g. 1,2,4 (default the\n"
    "                         paper's ten; live without a zoom lens: 1)\n"
    "  --head HEAD.yml        live, on a real head (docs/devices.md): its cameras, zoom and\n"
    "                         motors; the operator places the board at each station\n"
    "  --cameras SPEC         live, on two cameras of a fixed head at 1x: 0,1 (devices),\n"
    "                         left.avi,right.avi or left_%04d.png,right_%04d.png (files)\n"
    "  --stations N           live: board placements (default 10)\n"
    "  --kinematic-stations N live with --out-head: placements of a still board while the head\n"
    "                         moves through 45 joint states at each (default 3)\n"
    "  --images DIR           the left (or only) camera's views: images, or one folder per zoom\n"
    "                         named zoom_FACTOR (zoom_1, zoom_1.26, ...) and a zoom_sweep folder\n"
    "  --right-images DIR     the right camera's views, laid out and named as the left's\n"
    "  --board SPEC           (default with --scenario: its board)\n"
    "                         chessboard:COLSxROWS:SQUARE_M (inner corners) or\n"
    "                         charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT (squares; DICT e.g. "
    "4X4_50)\n"
    "  --distortion MODEL     k1 (the engine's model, default) or opencv5 (k1 k2 p1 p2 k3)\n"
    "  --fix-aspect-ratio     hold fx = fy\n"
    "  --zoom-max Z           the lens's largest zoom factor (default: the largest calibrated)\n"
    "  --max-rms-px PX        refuse a fit whose RMS exceeds this (default 1.0)\n"
    "  --min-views N          refuse a zoom with fewer usable views (default 8)\n"
    "  --out-camera FILE.yml  the left camera's model (ActiveGaze camera YAML)\n"
    "  --out-right-camera FILE.yml  the right camera's model\n"
    "  --kinematics DIR       with --images/--right-images: views of a still board at known\n"
    "                         joint angles, DIR/joints.csv naming DIR/left and DIR/right images\n"
    "  --out-head FILE.yml    the head kinematics (needs --kinematics, a --head with motors, or\n"
    "                         a --scenario whose board has kinematic_stations: the head moves\n"
    "                         itself)\n"
    "  --export-views DIR     with --scenario: also write every view taken, laid out for\n"
    "                         --images DIR/left --right-images DIR/right --kinematics\n"
    "                         DIR/kinematics\n"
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

// One camera's views from its folder: per zoom level, the usable views; a view's station is its
// file name's index among all names, so views named alike in different zoom folders share the
// board's pose. Unusable views go to `rejected`.
calib::CameraViews LoadCameraViews(const std::vector<Level>& levels,
                                   const std::optional<std::string>& sweep, const BoardSpec& spec,
                                   const std::string& camera,
                                   std::vector<calib::Rejection>* rejected) {
  calib::CameraViews views;
  std::map<std::string, int> station_of_name;
  auto detect = [&](const std::string& file) -> std::optional<BoardDetection> {
    cv::Mat image;
    try {
      image = ReadImageFile(file, "calibration view", cv::IMREAD_GRAYSCALE);
    } catch (const std::exception& e) {  // a damaged or foreign file costs one view, not the run
      rejected->push_back({camera, file, e.what()});
      return std::nullopt;
    }
    if (views.image_size.area() == 0) views.image_size = image.size();
    if (image.size() != views.image_size) {
      rejected->push_back({camera, file, "another image size than the first view's"});
      return std::nullopt;
    }
    const BoardDetection d = calib::DetectBoard(image, spec);
    if (!d.Found()) {
      rejected->push_back({camera, file, d.problem});
      return std::nullopt;
    }
    return d;
  };
  for (const auto& level : levels) {
    views.levels.push_back({level.zoom, {}});
    for (const auto& file : level.files) {
      const std::string name = std::filesystem::path(file).filename().string();
      const int station =
          station_of_name.emplace(name, static_cast<int>(station_of_name.size())).first->second;
      if (const auto d = detect(file)) {
        CalibrationView v = calib::MakeView(file, *d, spec);
        v.station = station;
        views.levels.back().views.push_back(std::move(v));
      }
    }
  }
  if (sweep) {
    std::optional<std::string> none;
    // Held in a local: a range-for over Levels(...).front().files would outlive the vector.
    const std::vector<Level> sweep_levels = Levels(*sweep, &none);
    for (const auto& file : sweep_levels.front().files)
      if (const auto d = detect(file)) views.sweep.push_back(*d);
  }
  return views;
}

// "1,1.26,1.58": increasing zoom factors 1-100.
std::vector<double> ParseZoomList(const std::string& text) {
  std::vector<double> zooms;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const auto z = ParseStrictDouble(text.substr(begin, end - begin));
    if (!z || !(*z >= 1.0 && *z <= 100.0) || (!zooms.empty() && *z <= zooms.back()))
      throw std::invalid_argument("--zooms " + QuoteForError(text) +
                                  ": give increasing zoom factors 1-100, e.g. 1,2,4");
    zooms.push_back(*z);
    begin = end + 1;
  }
  if (zooms.size() > 64) throw std::invalid_argument("--zooms: at most 64 zooms");
  return zooms;
}

// Live: tells the operator what to do at a station and waits for Enter (on a terminal) or the
// next line of the standard input (its end: at once), so that a script can pace the stations.
void AskForBoard(bool moves, int station, int count, std::size_t zooms) {
  if (moves)
    std::fprintf(stderr,
                 "calibrate: head-motion station %d of %d: place the board about 1 m in front of "
                 "the head, centred in both images, and hold it still while the head moves "
                 "through 45 joint states",
                 station + 1, count);
  else
    std::fprintf(stderr,
                 "calibrate: station %d of %d: hold the board still in view of both cameras, at "
                 "a new distance and tilt (%zu zoom%s, then the next station)",
                 station + 1, count, zooms, zooms == 1 ? "" : "s");
  if (isatty(STDIN_FILENO)) std::fprintf(stderr, "; press Enter when it is in place");
  std::fprintf(stderr, "\n");
  std::string line;
  std::getline(std::cin, line);
}

nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

}  // namespace

int CalibrateCommand(const std::vector<std::string>& args) {
  const CommandLine cl(
      args,
      {"images", "right-images", "scenario", "seed", "board", "zooms", "distortion", "zoom-max",
       "max-rms-px", "min-views", "out-camera", "out-right-camera", "out-head", "ros-dir",
       "report", "kinematics", "export-views", "head", "cameras", "stations",
       "kinematic-stations"},
      {"fix-aspect-ratio"});
  const auto images = cl.Value("images"), right_images = cl.Value("right-images");
  const auto scenario_path = cl.Value("scenario");
  const auto head_path = cl.Value("head"), camera_spec = cl.Value("cameras");
  const auto out_camera = cl.Value("out-camera"), report_path = cl.Value("report");
  const int sources = images.has_value() + scenario_path.has_value() + head_path.has_value() +
                      camera_spec.has_value();
  if (sources != 1 || !out_camera || !report_path)
    throw std::invalid_argument(
        "calibrate needs (--images DIR | --scenario FILE | --head HEAD.yml | --cameras SPEC) "
        "--out-camera FILE.yml --report REPORT.json");
  const bool live = head_path || camera_spec;
  if (!live && (cl.Has("stations") || cl.Has("kinematic-stations")))
    throw std::invalid_argument("--stations and --kinematic-stations go with --head or --cameras");
  if (live && right_images)
    throw std::invalid_argument("--right-images goes with --images (a live head has both cameras)");
  // A live head: its devices, described by a head file or (a fixed head) by the cameras alone.
  std::optional<LiveHeadPlan> live_plan;
  if (head_path) live_plan = PlanLiveHead(*head_path, "none");
  if (camera_spec) {
    live_plan.emplace();
    live_plan->cameras = ParseCameraSpec(*camera_spec);
    for (const std::string& f : {live_plan->cameras.left_file, live_plan->cameras.right_file})
      if (!f.empty()) live_plan->inputs.push_back(f);
  }
  const bool live_motors = live_plan && live_plan->devices.motors.driver == "dynamixel";
  const bool live_zoom = live_plan && live_plan->devices.zoom.driver == "visca";
  const double live_stations = cl.Number("stations", 10);
  if (!(live_stations >= 1 && live_stations <= 1000 && live_stations == std::floor(live_stations)))
    throw std::invalid_argument("--stations: give a whole number 1-1000");
  const double kinematic_count = cl.Number("kinematic-stations", 3);
  if (!(kinematic_count >= 1 && kinematic_count <= 20 &&
        kinematic_count == std::floor(kinematic_count)))
    throw std::invalid_argument("--kinematic-stations: give a whole number 1-20");
  if (scenario_path && right_images)
    throw std::invalid_argument("--right-images goes with --images (a scenario has both cameras)");
  std::optional<sim::Scenario> scenario;
  if (scenario_path) {
    scenario = sim::LoadScenario(*scenario_path);
    if (cl.Has("seed")) {
      const double seed = cl.Number("seed", 0);
      if (!(seed >= 0 && seed <= 4294967295.0 && seed == std::floor(seed)))
        throw std::invalid_argument("--seed: give a whole number 0-4294967295");
      scenario->seed = static_cast<unsigned>(seed);
    }
    if (!scenario->calibration_board)
      throw std::runtime_error(*scenario_path + ": no calibration_board to calibrate with");
  }
  auto board = cl.Value("board");
  if (!board && scenario) board = scenario->calibration_board->board;
  if (!board) throw std::invalid_argument("calibrate --images needs --board SPEC");
  const BoardSpec spec = calib::ParseBoardSpec(*board);
  if (cl.Has("seed") && !scenario) throw std::invalid_argument("--seed goes with --scenario");
  if (cl.Has("zooms") && images)
    throw std::invalid_argument("--zooms goes with --scenario or a live head (with --images the "
                                "folders say)");
  calib::CapturePlan plan;
  if (live && !live_zoom) plan.zooms = {1.0};
  if (const auto zooms = cl.Value("zooms")) plan.zooms = ParseZoomList(*zooms);
  if (live && !live_zoom && plan.zooms != std::vector<double>{1.0})
    throw std::invalid_argument("--zooms " + *cl.Value("zooms") +
                                ": this head has no zoom driver (a head file's zoom: visca), so "
                                "only 1x can be calibrated");
  // Live, the zoom sweeps at the first station (with a lens and more than one zoom).
  if (live) plan.sweep_station = live_zoom && plan.zooms.size() > 1 ? 0 : -1;
  calib::MonoCalibrationOptions o;
  const std::string distortion = cl.Value("distortion").value_or("k1");
  if (distortion == "opencv5")
    o.distortion = calib::DistortionModel::kOpenCv5;
  else if (distortion != "k1")
    throw std::invalid_argument("--distortion " + QuoteForError(distortion) +
                                ": give k1 or opencv5");
  o.fix_aspect_ratio = cl.Has("fix-aspect-ratio");
  const double max_rms = cl.Number("max-rms-px", 1.0);
  if (!(max_rms > 0 && max_rms <= 100)) throw std::invalid_argument("--max-rms-px: give 0-100 px");
  const double min_views = cl.Number("min-views", 8);
  if (!(min_views >= 3 && min_views <= 1000 && min_views == std::floor(min_views)))
    throw std::invalid_argument("--min-views: give a whole number 3-1000");
  const double zoom_max = cl.Number("zoom-max", 0.0);
  if (cl.Has("zoom-max") && !(zoom_max >= 1 && zoom_max <= 100))
    throw std::invalid_argument("--zoom-max: give 1-100");
  const auto out_right = cl.Value("out-right-camera");
  if (out_right && !right_images && !scenario && !live)
    throw std::invalid_argument("--out-right-camera needs --right-images");
  const auto out_head = cl.Value("out-head");
  const auto kinematics_dir = cl.Value("kinematics");
  if (kinematics_dir && !right_images)
    throw std::invalid_argument("--kinematics goes with --images and --right-images");
  const bool kinematic = kinematics_dir.has_value() ||
                         (scenario && !scenario->calibration_board->kinematic_stations.empty()) ||
                         (out_head && live_motors);
  if (out_head && !kinematic)
    throw std::invalid_argument(
        "--out-head needs views taken at known joint angles: --kinematics DIR, a --head whose "
        "motors are dynamixel, or a --scenario whose calibration_board has kinematic_stations");
  if (cl.Has("kinematic-stations") && !(out_head && live_motors))
    throw std::invalid_argument("--kinematic-stations goes with --out-head on a --head with motors");
  const auto export_dir = cl.Value("export-views");
  if (export_dir && !scenario && !live)
    throw std::invalid_argument("--export-views goes with --scenario or a live head");
  if (export_dir && std::filesystem::exists(*export_dir) &&
      !(std::filesystem::is_directory(*export_dir) &&
        std::filesystem::is_empty(*export_dir)))
    throw std::invalid_argument("--export-views " + *export_dir +
                                ": give a new or empty folder (nothing is overwritten)");
  std::optional<std::string> left_sweep, right_sweep;
  std::vector<Level> left_levels, right_levels;
  std::vector<std::string> inputs;
  if (images) {
    left_levels = Levels(*images, &left_sweep);
    if (right_images) right_levels = Levels(*right_images, &right_sweep);
    // Every image read is an input no output may replace.
    inputs = {*images};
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
  } else if (live_plan) {
    inputs = live_plan->inputs;
  } else {
    inputs = {*scenario_path};
  }
  if (kinematics_dir)
    for (const auto& f : KinematicInputs(*kinematics_dir)) inputs.push_back(f);
  CheckOutputPath(*out_camera, "--out-camera", inputs);
  CheckOutputPath(*report_path, "--report", inputs);
  if (out_right) CheckOutputPath(*out_right, "--out-right-camera", inputs);
  if (out_head) CheckOutputPath(*out_head, "--out-head", inputs);
  const auto ros_dir = cl.Value("ros-dir");
  if (ros_dir && !std::filesystem::is_directory(*ros_dir))
    throw std::invalid_argument("--ros-dir " + *ros_dir + ": not a folder");

  nlohmann::json report;
  report["board"] = spec.ToString();
  report["distortion"] = distortion;
  std::vector<calib::Rejection> rejections;
  std::map<std::string, calib::CameraViews> views;
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::SimCalibrationCapture> capture;
  std::unique_ptr<LiveCalibrationHead> live_head;
  std::unique_ptr<LiveCalibrationCapture> live_capture;
  bool live_moves = false;  // live: the board placements for the head's moves
  // --export-views: every frame the simulated head takes, in the folder layout --images,
  // --right-images and --kinematics read.
  std::vector<calib::JointReading> exported_joints;
  calib::FrameSink sink;
  if (export_dir) {
    std::filesystem::create_directories(*export_dir);
    sink = [&](const calib::CapturedFrame& f, const std::array<cv::Mat, 2>& frames) {
      namespace fs = std::filesystem;
      char folder[64], file[64];
      if (f.kind == calib::CapturedFrame::Kind::kView) {
        std::snprintf(folder, sizeof folder, "zoom_%g", f.zoom);
        std::snprintf(file, sizeof file, "station%02d.png", f.station);
      } else if (f.kind == calib::CapturedFrame::Kind::kSweep) {
        std::snprintf(folder, sizeof folder, "zoom_sweep");
        std::snprintf(file, sizeof file, "%02d.png", f.index);
      } else {
        std::snprintf(folder, sizeof folder, "kinematics");
        if (f.kind == calib::CapturedFrame::Kind::kKinematic)
          std::snprintf(file, sizeof file, "s%02d_j%02d.png", f.station, f.index);
        else
          std::snprintf(file, sizeof file, "s%02d_z%.3g_j%02d.png", f.station, f.zoom, f.index);
        exported_joints.push_back({file, f.station, f.joints, f.zoom});
      }
      for (int side = 0; side < 2; ++side) {
        const char* camera = side == 0 ? "left" : "right";
        const bool kinematic = f.kind == calib::CapturedFrame::Kind::kKinematic ||
                               f.kind == calib::CapturedFrame::Kind::kKinematicCheck;
        const fs::path dir = kinematic ? fs::path(*export_dir) / folder / camera
                                       : fs::path(*export_dir) / camera / folder;
        fs::create_directories(dir);
        const std::string path = (dir / file).string();
        if (!cv::imwrite(path, frames[side]))
          throw std::runtime_error("--export-views: cannot write " + path);
      }
    };
  }
  if (scenario) {
    world = std::make_unique<sim::World>(*scenario, FaceTexturePath());
    capture = std::make_unique<sim::SimCalibrationCapture>(
        *world, sim::InitialJoints(*world, sim::ScenarioKinematics(*scenario)));
    calib::Captured captured = calib::CaptureViews(*capture, spec, plan, {}, sink);
    views["left"] = std::move(captured.left);
    views["right"] = std::move(captured.right);
    rejections = std::move(captured.rejected);
    report["frames"] = captured.frames;
  } else if (live_plan) {
    live_head = std::make_unique<LiveCalibrationHead>(
        live_plan->cameras, live_plan->devices,
        HeadKinematics(live_plan->kinematics.value_or(HeadGeometry::Default())),
        plan.zooms.back());
    std::fprintf(stderr, "calibrate: live on %s\n", live_head->Describe().c_str());
    LiveCaptureOptions lo;
    lo.stations = static_cast<int>(live_stations);
    live_capture = std::make_unique<LiveCalibrationCapture>(
        &live_head->Cameras(), &live_head->GetClock(), live_head->Motors(), live_head->Zoom(),
        [&](int station, int count) { AskForBoard(live_moves, station, count, plan.zooms.size()); },
        lo, live_head->LiveCameras());
    calib::Captured captured = calib::CaptureViews(*live_capture, spec, plan, {}, sink);
    report["live"] = {{"head", live_head->Describe()},
                      {"stations", static_cast<int>(live_stations)},
                      {"frames_dropped", live_capture->FramesDropped()}};
    views["left"] = std::move(captured.left);
    views["right"] = std::move(captured.right);
    rejections = std::move(captured.rejected);
    report["frames"] = captured.frames;
  } else {
    views["left"] = LoadCameraViews(left_levels, left_sweep, spec, "left", &rejections);
    if (right_images) {
      if (right_levels.size() != left_levels.size())
        throw std::runtime_error(*right_images + ": " + std::to_string(right_levels.size()) +
                                 " zoom levels, the left camera has " +
                                 std::to_string(left_levels.size()));
      for (std::size_t i = 0; i < left_levels.size(); ++i)
        if (right_levels[i].zoom != left_levels[i].zoom ||
            right_levels[i].files.size() != left_levels[i].files.size())
          throw std::runtime_error(right_levels[i].folder + ": not the same zooms and number " +
                                   "of views as " + left_levels[i].folder +
                                   " (views are paired in name order)");
      views["right"] = LoadCameraViews(right_levels, right_sweep, spec, "right", &rejections);
    }
  }
  nlohmann::json rejected = nlohmann::json::array();
  for (const auto& r : rejections)
    rejected.push_back({{"camera", r.camera}, {"view", r.view}, {"reason", r.reason}});
  std::map<std::string, calib::CameraCalibrationResult> cameras;
  std::vector<std::string> problems;
  for (const auto& [name, v] : views) {
    nlohmann::json detected;
    for (const auto& level : v.levels) detected.push_back(level.views.size());
    report["views_detected"][name] = detected;
    report["sweep_views_detected"][name] = v.sweep.size();
    try {
      cameras[name] = calib::CalibrateCameraViews(v, spec, o, zoom_max, name);
      for (const auto& d : cameras[name].dropped)
        rejected.push_back({{"camera", d.camera}, {"view", d.view}, {"reason", d.reason}});
    } catch (const std::exception& e) {
      problems.push_back(name + " camera: " + e.what());
    }
  }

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
                           std::to_string(static_cast<int>(min_views)) + "): take more views" +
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
    if (c.zoom.bundle)
      report["bundle"][name] = {{"rms_before_px", c.zoom.bundle->rms_before_px},
                                {"rms_after_px", c.zoom.bundle->rms_after_px},
                                {"iterations", c.zoom.bundle->iterations},
                                {"poses", c.zoom.bundle->stations},
                                {"points", c.zoom.bundle->points}};
    report["coverage"][name] = {{"x", c.coverage.x},
                                {"y", c.coverage.y},
                                {"size", c.coverage.size},
                                {"skew", c.coverage.skew},
                                {"advice", c.coverage.Advice()}};
    if (!c.coverage.Enough())
      std::fprintf(stderr, "calibrate: %s camera: %s\n", name.c_str(), c.coverage.Advice().c_str());
  }
  report["views_rejected"] = rejected;

  std::optional<calib::StereoCalibration> stereo;
  if (cameras.count("right") && cameras.count("left")) {
    const std::vector<calib::StereoPair> pairs =
        calib::WidestZoomPairs(cameras["left"].views, cameras["right"].views);
    const auto& lfit = cameras["left"].zoom.levels.front().fit;
    const auto& rfit = cameras["right"].zoom.levels.front().fit;
    stereo = calib::CalibrateStereo(pairs, lfit, rfit);
    const calib::StereoValidation v = calib::ValidateStereo(pairs, lfit, rfit, *stereo, spec);
    report["stereo"] = {{"zoom", cameras["left"].zoom.levels.front().zoom},
                        {"pairs", stereo->pairs},
                        {"pairs_left_out", stereo->pairs_left_out},
                        {"method", stereo->method},
                        {"rms_px", stereo->rms_px},
                        {"epipolar_rms_px", Finite(v.epipolar_rms_px)},
                        {"triangulation_rms_m", Finite(v.triangulation_rms_m)},
                        {"rotation", std::vector<double>(stereo->rotation.begin<double>(),
                                                         stereo->rotation.end<double>())},
                        {"translation_m", std::vector<double>(stereo->translation.begin<double>(),
                                                              stereo->translation.end<double>())}};
    report["baseline_m"] = stereo->baseline_m;
    if (stereo->rms_px > max_rms)
      problems.push_back("stereo RMS " + std::to_string(stereo->rms_px) +
                         " px is above --max-rms-px (are the left and right views paired?)");
  }
  std::optional<HeadGeometry> head;
  if (kinematic && !(cameras.count("left") && cameras.count("right"))) {
    problems.push_back("kinematic calibration: needs both cameras calibrated");
  } else if (kinematic) {
    // At the widest zoom both models cover, with each camera's calibrated intrinsics there.
    const ZoomCameraModel& l = cameras["left"].zoom.model;
    const ZoomCameraModel& r = cameras["right"].zoom.model;
    const double zoom = std::max(l.zoom_min, r.zoom_min);
    // New zooms (between the calibrated ones) that both models cover, for the check.
    std::vector<double> check_zooms;
    for (double z : calib::KinematicCheckZooms(plan.zooms))
      if (z > zoom && z <= std::min(l.zoom_max, r.zoom_max)) check_zooms.push_back(z);
    KinematicSet set;
    if (capture) {
      set = CaptureKinematicSet(*capture, scenario->calibration_board->kinematic_stations, spec,
                                zoom, check_zooms, sink, &problems);
    } else if (live_capture) {
      // New placements of the board, each held still while the head moves.
      live_moves = true;
      live_capture->SetStationCount(static_cast<int>(kinematic_count));
      std::vector<int> stations;
      for (int i = 0; i < static_cast<int>(kinematic_count); ++i) stations.push_back(i);
      set = CaptureKinematicSet(*live_capture, stations, spec, zoom, check_zooms, sink,
                                &problems);
    } else {
      set = LoadKinematicSet(*kinematics_dir, spec, zoom);
    }
    if (export_dir)
      ReplaceTextFile((std::filesystem::path(*export_dir) / "kinematics" / "joints.csv").string(),
                      calib::JointReadingsCsv(exported_joints), "joint readings");
    head = FitKinematics(set, {&l, &r}, zoom, max_rms, &report, &problems);
    if (head && capture) ReportKinematicTruth(*head, capture->TrueGeometry(), &report);
  }
  if (capture && !cameras.empty()) {
    // The simulator's truth: how far the calibration is from the camera that rendered the views.
    double centre = 0, focal = 0, k1 = 0, k1_to_5x = 0, pixels = 0;
    for (const auto& [name, c] : cameras) {
      // Each camera against its own truth (a scenario's right_camera may differ from the left).
      const ZoomCameraModel& truth =
          capture->TrueCameras().Of(name == "right" ? Eye::kRight : Eye::kLeft);
      const ZoomCameraModel& m = c.zoom.model;
      centre = std::max(centre, std::hypot(m.zoom_centre_x - truth.zoom_centre_x,
                                           m.zoom_centre_y - truth.zoom_centre_y));
      nlohmann::json per_zoom = nlohmann::json::array();
      for (double z : plan.zooms) {
        const CameraIntrinsics got = m.AtZoom(std::clamp(z, m.zoom_min, m.zoom_max));
        const CameraIntrinsics want = truth.AtZoom(z);
        const double f = std::max(std::abs(got.fx / want.fx - 1), std::abs(got.fy / want.fy - 1));
        const double px = calib::WorstPixelDifference(got, want);
        focal = std::max(focal, f);
        k1 = std::max(k1, std::abs(got.k1 - want.k1));
        if (z <= 5.0 + 1e-9) k1_to_5x = std::max(k1_to_5x, std::abs(got.k1 - want.k1));
        pixels = std::max(pixels, px);
        per_zoom.push_back({{"zoom", z},
                            {"focal_error_rel", f},
                            {"k1_error", got.k1 - want.k1},
                            {"model_error_px", px}});
      }
      report["truth_errors"][name] = per_zoom;
    }
    const ZoomCameraModel& left_truth = capture->TrueCameras().left;
    const ZoomCameraModel& right_truth = capture->TrueCameras().right;
    report["truth"]["zoom_centre_px"] = {left_truth.zoom_centre_x, left_truth.zoom_centre_y};
    report["truth"]["right_zoom_centre_px"] = {right_truth.zoom_centre_x,
                                               right_truth.zoom_centre_y};
    report["truth"]["baseline_m"] = capture->TrueBaselineM();
    report["zoom_centre_error_px"] = centre;
    report["focal_error_max_rel"] = focal;
    report["k1_error_max"] = k1;
    report["k1_error_max_to_5x"] = k1_to_5x;
    report["model_error_max_px"] = pixels;
    if (stereo)
      report["baseline_error_m"] = std::abs(stereo->baseline_m - capture->TrueBaselineM());
  }
  if (out_head && !head && problems.empty())
    problems.push_back("kinematic calibration: no head geometry to save");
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
  if (out_head) WriteHeadGeometryYaml(*out_head, *head);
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
