#include "app/cli/calibrate_kinematics.h"

#include <algorithm>
#include <cstdio>

#include "core/geometry/rotation.h"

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

}  // namespace

std::optional<HeadGeometry> CalibrateKinematics(sim::SimCalibrationCapture& capture,
                                                const std::vector<int>& stations,
                                                const calib::BoardSpec& spec,
                                                const std::array<ZoomCameraModel, 2>& cameras,
                                                double max_rms_px, nlohmann::json* report,
                                                std::vector<std::string>* problems) {
  const double zoom = std::max(cameras[0].zoom_min, cameras[1].zoom_min);
  const std::array<CameraIntrinsics, 2> intrinsics = {cameras[0].AtZoom(zoom),
                                                      cameras[1].AtZoom(zoom)};
  // Every fifth joint state of each station is left out of the fit to check it.
  std::vector<calib::KinematicView> fit, check_left, check_right;
  nlohmann::json rejected = nlohmann::json::array();
  for (int station : stations) {
    const auto home = capture.HomeJoints(station);
    if (!home) {
      problems->push_back("kinematic calibration: the head cannot fixate board station " +
                          std::to_string(station));
      continue;
    }
    calib::KinematicCaptured c = calib::CaptureKinematicViews(
        capture, spec, station, zoom, calib::KinematicJointPlan(*home));
    for (const auto& r : c.rejected)
      rejected.push_back({{"camera", r.camera},
                          {"view", "station" + std::to_string(station) + "_" + r.view},
                          {"reason", r.reason}});
    for (std::size_t i = 0; i < c.left.size(); ++i) {
      for (auto* v : {&c.left[i], &c.right[i]}) {
        v->station = station;
        v->name = "station" + std::to_string(station) + "_" + v->name;
      }
      if (i % 5 == 2) {
        check_left.push_back(c.left[i]);
        check_right.push_back(c.right[i]);
      } else {
        fit.push_back(c.left[i]);
        fit.push_back(c.right[i]);
      }
    }
  }
  nlohmann::json& h = (*report)["hand_eye"];
  h["stations"] = stations;
  h["zoom"] = zoom;
  h["views_rejected"] = rejected;
  calib::HandEyeResult r;
  try {
    r = calib::CalibrateHandEye(fit, intrinsics, HeadGeometry::Default());
  } catch (const std::exception& e) {
    problems->push_back(e.what());
    return std::nullopt;
  }
  nlohmann::json dropped = nlohmann::json::array();
  for (const auto& [view, reason] : r.dropped) dropped.push_back({{"view", view}, {"reason", reason}});
  const calib::KinematicValidation v =
      calib::ValidateKinematics(check_left, check_right, intrinsics, r.geometry, r.base_from_board);
  std::vector<calib::KinematicView> check = check_left;
  check.insert(check.end(), check_right.begin(), check_right.end());
  const double held_out = calib::KinematicRmsPx(check, intrinsics, r.geometry, r.base_from_board);
  h["views_used"] = r.views_used.size();
  h["views_dropped"] = dropped;
  h["start_rms_px"] = r.start_rms_px;
  h["rms_px"] = r.rms_px;
  h["camera_rms_px"] = {{"left", r.camera_rms_px[0]}, {"right", r.camera_rms_px[1]}};
  h["joint_correction_rms_deg"] = r.joint_correction_rms_deg;
  h["iterations"] = r.iterations;
  h["held_out"] = {{"views", check.size()},
                   {"rms_px", held_out},
                   {"pairs", v.pairs},
                   {"epipolar_rms_px", v.epipolar_rms_px},
                   {"triangulation_rms_m", v.triangulation_rms_m}};
  h["geometry"] = GeometryJson(r.geometry);
  std::fprintf(stderr,
               "calibrate: kinematics: %zu views, RMS %.3f px (start %.3f), held out %.3f px, "
               "epipolar %.3f px\n",
               r.views_used.size(), r.rms_px, r.start_rms_px, held_out, v.epipolar_rms_px);
  if (r.rms_px > max_rms_px)
    problems->push_back("kinematic calibration RMS " + std::to_string(r.rms_px) +
                        " px is above --max-rms-px (did the head move while a view was taken?)");
  if (!(held_out <= 2 * max_rms_px))
    problems->push_back("kinematic calibration: views left out of the fit reproject at " +
                        std::to_string(held_out) +
                        " px: the joint states do not constrain the head (vary pan, tilt and "
                        "vergence more)");
  // The simulator's truth.
  const HeadGeometry& truth = capture.TrueGeometry();
  double rot = 0, trans = 0;
  for (Eye eye : {Eye::kLeft, Eye::kRight}) {
    const calib::MountError e = calib::CameraMountError(r.geometry, truth, eye);
    rot = std::max(rot, e.rotation_deg);
    trans = std::max(trans, e.translation_m);
  }
  (*report)["hand_eye_rotation_error_deg"] = rot;
  (*report)["hand_eye_translation_error_m"] = trans;
  (*report)["hand_eye_baseline_error_m"] = std::abs(r.geometry.baseline_m - truth.baseline_m);
  (*report)["truth"]["head"] = GeometryJson(truth);
  return r.geometry;
}

}  // namespace ag::cli
