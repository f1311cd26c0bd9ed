#include "app/cli/calibrate_kinematics.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "core/calibration/joint_readings.h"
#include "core/geometry/rotation.h"
#include "core/util/bounded_text.h"
#include "core/util/image_file.h"

namespace ag::cli {
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v, double scale = 1.0) {
  return {v.x() * scale, v.y() * scale, v.z() * scale};
}

nlohmann::json GeometryJson(const HeadGeometry& g) {
  return {{"baseline_m", g.baseline_m},
          {"tilt_above_pan_m", g.tilt_above_pan_m},
          {"vergence_forward_m", g.vergence_forward_m},
          {"left_camera",
           {{"offset_m", Vec(g.left_camera_offset_m)},
            {"rotation_deg", Vec(g.left_camera_rotation, 180.0 / kPi)}}},
          {"right_camera",
           {{"offset_m", Vec(g.right_camera_offset_m)},
            {"rotation_deg", Vec(g.right_camera_rotation, 180.0 / kPi)}}}};
}

std::vector<calib::JointReading> ReadJoints(const std::string& dir) {
  const std::string csv = (std::filesystem::path(dir) / "joints.csv").string();
  return calib::ParseJointReadings(ReadBoundedText(csv, "joint readings"), csv);
}

}  // namespace

KinematicSet CaptureKinematicSet(calib::CalibrationCapture& capture,
                                 const std::vector<int>& stations, const calib::BoardSpec& spec,
                                 double zoom, const std::vector<double>& check_zooms,
                                 const calib::FrameSink& sink, std::vector<std::string>* problems) {
  KinematicSet set;
  for (int station : stations) {
    const auto home = capture.HomeJoints(station);
    if (!home) {
      problems->push_back("kinematic calibration: the head cannot fixate board station " +
                          std::to_string(station));
      continue;
    }
    calib::KinematicCaptured c = calib::CaptureKinematicViews(
        capture, spec, station, zoom, calib::KinematicJointPlan(*home), {}, sink);
    std::vector<calib::ZoomCheckViews> checks = calib::CaptureKinematicChecks(
        capture, spec, station, check_zooms, calib::KinematicCheckJoints(*home), &c.rejected, {},
        sink);
    const std::string prefix = "station" + std::to_string(station) + "_";
    for (const auto& r : c.rejected)
      set.rejected.push_back({{"camera", r.camera}, {"view", prefix + r.view}, {"reason", r.reason}});
    for (auto* views : {&c.left, &c.right})
      for (auto& v : *views) v.name = prefix + v.name;
    calib::AddKinematicStation(station, c.left, c.right, &set);
    for (auto& z : checks) {
      for (auto* views : {&z.left, &z.right})
        for (auto& v : *views) v.name = prefix + v.name;
      calib::AddZoomCheck(station, z.zoom, z.left, z.right, &set);
    }
  }
  return set;
}

std::vector<std::string> KinematicInputs(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw std::invalid_argument("--kinematics " + dir + ": not a folder");
  std::vector<std::string> files = {(fs::path(dir) / "joints.csv").string()};
  for (const auto& r : ReadJoints(dir))
    for (const char* side : {"left", "right"})
      files.push_back((fs::path(dir) / side / r.image).string());
  return files;
}

KinematicSet LoadKinematicSet(const std::string& dir, const calib::BoardSpec& spec, double zoom) {
  namespace fs = std::filesystem;
  KinematicSet set;
  std::map<int, std::array<std::vector<calib::KinematicView>, 2>> by_station;
  // The check views, by zoom and station.
  std::map<std::pair<double, int>, std::array<std::vector<calib::KinematicView>, 2>> checks;
  cv::Size size;
  for (const auto& reading : ReadJoints(dir)) {
    std::array<calib::KinematicView, 2> pair;
    bool both = true;
    for (int side = 0; side < 2; ++side) {
      const char* camera = side == 0 ? "left" : "right";
      const std::string file = (fs::path(dir) / camera / reading.image).string();
      std::string problem;
      try {
        const cv::Mat image = ReadImageFile(file, "calibration view", cv::IMREAD_GRAYSCALE);
        if (size.area() == 0) size = image.size();
        if (image.size() != size) {
          problem = "another image size than the first view's";
        } else {
          const calib::BoardDetection d = calib::DetectBoard(image, spec);
          if (!d.Found()) {
            problem = d.problem;
          } else {
            pair[side].name = file;
            pair[side].eye = side == 0 ? Eye::kLeft : Eye::kRight;
            pair[side].joints = reading.joints;
            pair[side].image_points = d.image_points;
            pair[side].object_points = d.ObjectPoints(spec);
          }
        }
      } catch (const std::exception& e) {
        problem = e.what();
      }
      if (!problem.empty()) {
        set.rejected.push_back({{"camera", camera}, {"view", file}, {"reason", problem}});
        both = false;
      }
    }
    if (!both) continue;
    const bool check = reading.zoom > 0 && std::abs(reading.zoom / zoom - 1) > 0.01;
    auto& lists = check ? checks[{reading.zoom, reading.station}] : by_station[reading.station];
    lists[0].push_back(std::move(pair[0]));
    lists[1].push_back(std::move(pair[1]));
  }
  for (const auto& [station, lists] : by_station)
    calib::AddKinematicStation(station, lists[0], lists[1], &set);
  for (const auto& [key, lists] : checks)
    calib::AddZoomCheck(key.second, key.first, lists[0], lists[1], &set);
  return set;
}

std::optional<HeadGeometry> FitKinematics(const KinematicSet& set,
                                          const std::array<const ZoomCameraModel*, 2>& models,
                                          double zoom, double max_rms_px, nlohmann::json* report,
                                          std::vector<std::string>* problems) {
  const std::array<CameraIntrinsics, 2> intrinsics = {models[0]->AtZoom(zoom),
                                                      models[1]->AtZoom(zoom)};
  nlohmann::json& h = (*report)["hand_eye"];
  h["stations"] = set.stations;
  h["zoom"] = zoom;
  h["views_rejected"] = set.rejected;
  calib::KinematicFit fit;
  try {
    fit = calib::FitKinematicSet(set, intrinsics, models);
  } catch (const std::exception& e) {
    problems->push_back(e.what());
    return std::nullopt;
  }
  const calib::HandEyeResult& r = fit.result;
  const calib::KinematicValidation& v = fit.check;
  const double held_out = fit.held_out_rms_px;
  nlohmann::json dropped = nlohmann::json::array();
  for (const auto& [view, reason] : r.dropped)
    dropped.push_back({{"view", view}, {"reason", reason}});
  auto finite = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nullptr; };
  h["views_used"] = r.views_used.size();
  h["views_dropped"] = dropped;
  h["start_rms_px"] = r.start_rms_px;
  h["rms_px"] = r.rms_px;
  h["camera_rms_px"] = {{"left", r.camera_rms_px[0]}, {"right", r.camera_rms_px[1]}};
  h["joint_correction_rms_deg"] = r.joint_correction_rms_deg;
  h["iterations"] = r.iterations;
  h["held_out"] = {{"views", fit.held_out_views},
                   {"rms_px", finite(held_out)},
                   {"pairs", v.pairs},
                   {"epipolar_rms_px", v.pairs ? finite(v.epipolar_rms_px) : nullptr},
                   {"triangulation_rms_m", v.pairs ? finite(v.triangulation_rms_m) : nullptr}};
  // At new joint angles and zooms: the extrinsics recomputed from the joints, each camera's
  // intrinsics from its zoom model.
  nlohmann::json zoom_checks = nlohmann::json::array();
  for (const calib::ZoomCheckResult& z : fit.zoom_checks) {
    zoom_checks.push_back(
        {{"zoom", z.zoom},
         {"views", z.views},
         {"rms_px", finite(z.rms_px)},
         {"pairs", z.check.pairs},
         {"epipolar_rms_px", z.check.pairs ? finite(z.check.epipolar_rms_px) : nullptr},
         {"triangulation_rms_m", z.check.pairs ? finite(z.check.triangulation_rms_m) : nullptr}});
    std::fprintf(stderr,
                 "calibrate: kinematics checked at zoom %.3g: %d pairs, epipolar %.3f px, "
                 "triangulation %.2f mm\n",
                 z.zoom, z.check.pairs, z.check.epipolar_rms_px, 1000 * z.check.triangulation_rms_m);
    if (!calib::ZoomCheckPasses(z, zoom, max_rms_px))
      problems->push_back("kinematic calibration: at zoom " + std::to_string(z.zoom) +
                          " the epipolar error at new joint states is " +
                          std::to_string(z.check.epipolar_rms_px) + " px, above " +
                          std::to_string(calib::ZoomCheckBoundPx(z.zoom, zoom, max_rms_px)) +
                          " px (the zoom model and the kinematics disagree there)");
  }
  h["zoom_checks"] = zoom_checks;
  h["geometry"] = GeometryJson(r.geometry);
  // The focal lengths refined with the kinematics, and how far they moved from the camera files'.
  for (int e = 0; e < 2; ++e) {
    const CameraIntrinsics& k = r.intrinsics[e];
    h["focal"][e == 0 ? "left" : "right"] = {{"fx_px", k.fx},
                                             {"fy_px", k.fy},
                                             {"fx_change_rel", k.fx / intrinsics[e].fx - 1},
                                             {"fy_change_rel", k.fy / intrinsics[e].fy - 1}};
  }
  std::fprintf(stderr,
               "calibrate: kinematics: %zu views, RMS %.3f px (start %.3f), held out %.3f px, "
               "epipolar %.3f px\n",
               r.views_used.size(), r.rms_px, r.start_rms_px, held_out, v.epipolar_rms_px);
  if (r.rms_px > max_rms_px)
    problems->push_back("kinematic calibration RMS " + std::to_string(r.rms_px) +
                        " px is above --max-rms-px (did the head move while a view was taken?)");
  if (fit.held_out_views == 0)
    problems->push_back("kinematic calibration: no views left to check the fit with (at least "
                        "three joint states per station are needed)");
  else if (!(held_out <= 2 * max_rms_px))
    problems->push_back("kinematic calibration: views left out of the fit reproject at " +
                        std::to_string(held_out) +
                        " px: the joint states do not constrain the head (vary pan, tilt and "
                        "vergence more)");
  return r.geometry;
}

void ReportKinematicTruth(const HeadGeometry& got, const HeadGeometry& truth,
                          nlohmann::json* report) {
  double rot = 0, trans = 0;
  for (Eye eye : {Eye::kLeft, Eye::kRight}) {
    const calib::MountError e = calib::CameraMountError(got, truth, eye);
    rot = std::max(rot, e.rotation_deg);
    trans = std::max(trans, e.translation_m);
  }
  (*report)["hand_eye_rotation_error_deg"] = rot;
  (*report)["hand_eye_translation_error_m"] = trans;
  (*report)["hand_eye_baseline_error_m"] = std::abs(got.baseline_m - truth.baseline_m);
  (*report)["truth"]["head"] = GeometryJson(truth);
}

}  // namespace ag::cli
