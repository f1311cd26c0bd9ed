// `activegaze-cli kinematics`: the geometry of the paper's gaze-line search, headless. A person's
// head H looks at an object; the gaze line P(d) = H + d unit(G) is stepped from 15 cm to 65 cm in
// 7.5 mm steps (the paper's section 2.2) and each point is fixated through the numeric IK of the
// configured head. Prints one row per step (joint angles, fixation error, where the object appears
// in the left image) and a summary; --json writes the same as JSON lines.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "core/geometry/camera_io.h"
#include "core/geometry/gaze_line.h"
#include "core/geometry/head_ik.h"
#include "core/geometry/rotation.h"

namespace ag::cli {

const char kKinematicsUsage[] =
    "kinematics options:\n"
    "  --head default|ideal   head geometry (default: ActiveGaze's offset head)\n"
    "  --camera FILE.yml      camera model (ActiveGaze or OpenCV calibration YAML)\n"
    "  --zoom Z               zoom factor (default 1)\n"
    "  --face X,Y,Z           person's head origin H in the head base frame, m (default "
    "0.05,0.10,1.00)\n"
    "  --object X,Y,Z         looked-at object, m (default -0.10,-0.15,0.55)\n"
    "  --from D --to D --step D   search segment along the gaze line, m (default 0.15 0.65 "
    "0.0075)\n"
    "  --json                 one JSON object per step, then a summary object\n";

// One JSON object per line; non-finite numbers become null (JSON has no inf or nan).
static void PrintJsonLine(const nlohmann::json& j) {
  std::printf("%s\n", j.dump().c_str());
}

int KinematicsCommand(const std::vector<std::string>& args) {
  const CommandLine cl(args, {"head", "camera", "zoom", "face", "object", "from", "to", "step"},
                       {"json"});
  const std::string head = cl.Value("head").value_or("default");
  if (head != "default" && head != "ideal")
    throw std::invalid_argument("--head must be default or ideal");
  const HeadKinematics kin(head == "ideal" ? HeadGeometry::Ideal() : HeadGeometry::Default());
  const ZoomCameraModel camera =
      cl.Value("camera") ? ReadZoomCameraYaml(*cl.Value("camera")) : DefaultZoomCamera();
  const double zoom = cl.Number("zoom", camera.zoom_min);
  if (!(zoom >= camera.zoom_min && zoom <= camera.zoom_max))
    throw std::invalid_argument("--zoom must be within the camera's " +
                                std::to_string(camera.zoom_min) + " to " +
                                std::to_string(camera.zoom_max));
  const CameraIntrinsics k = camera.AtZoom(zoom);
  const Eigen::Vector3d face = cl.Vector3("face").value_or(Eigen::Vector3d(0.05, 0.10, 1.00));
  const Eigen::Vector3d object = cl.Vector3("object").value_or(Eigen::Vector3d(-0.10, -0.15, 0.55));
  const double from = cl.Number("from", 0.15), to = cl.Number("to", 0.65),
               step = cl.Number("step", 0.0075);
  if (!(step > 0) || !(to >= from) || (to - from) / step > 1e6)
    throw std::invalid_argument("--from/--to/--step must give 0 < step and from <= to");
  const bool json = cl.Has("json");

  const GazeLine line = GazeLine::FromPoints(face, object);
  const double object_d = line.ParameterOfClosestPoint(object);
  if (!json) {
    std::printf("head: %s (baseline %.3f m), camera %dx%d, hfov %.1f deg\n", head.c_str(),
                kin.Geometry().baseline_m, k.width, k.height, k.HorizontalFovDeg());
    std::printf("gaze line: H = (%.3f, %.3f, %.3f) m, object at d = %.3f m\n", face.x(), face.y(),
                face.z(), object_d);
    std::printf("%8s %9s %9s %9s %9s %10s %17s\n", "d_m", "pan_deg", "tilt_deg", "left_deg",
                "right_deg", "err_urad", "object_left_px");
  }
  JointState q;
  int steps = 0, failures = 0;
  double best_offset_px = std::numeric_limits<double>::infinity(), best_d = 0;
  const int n = static_cast<int>(std::floor((to - from) / step + 1e-9)) + 1;
  for (int i = 0; i < n; ++i) {
    const double d = from + i * step;
    const IkResult ik = steps == 0 ? SolveFixationIk(kin, line.PointAt(d))
                                   : SolveFixationIk(kin, line.PointAt(d), q);
    ++steps;
    if (!ik.ok()) {
      ++failures;
      if (json) {
        PrintJsonLine({{"d_m", d}, {"status", IkStatusName(ik.status)}, {"message", ik.message}});
      } else {
        std::printf("%8.4f  %s: %s\n", d, IkStatusName(ik.status), ik.message.c_str());
      }
      continue;
    }
    q = ik.joints;
    const auto px = k.Project(kin.WorldFromCamera(q, Eye::kLeft).inverse() * object);
    const double offset = px ? (*px - Eigen::Vector2d(k.cx, k.cy)).norm() : NAN;
    if (px && offset < best_offset_px) best_offset_px = offset, best_d = d;
    if (json) {
      PrintJsonLine({{"d_m", d},
                     {"status", "ok"},
                     {"pan_deg", RadToDeg(q.pan_rad)},
                     {"tilt_deg", RadToDeg(q.tilt_rad)},
                     {"left_vergence_deg", RadToDeg(q.left_vergence_rad)},
                     {"right_vergence_deg", RadToDeg(q.right_vergence_rad)},
                     {"fixation_error_rad", ik.max_error_rad},
                     {"object_left_px", px ? nlohmann::json::array({px->x(), px->y()})
                                           : nlohmann::json(nullptr)}});
    } else {
      std::printf("%8.4f %9.3f %9.3f %9.3f %9.3f %10.3f %8.1f,%8.1f\n", d, RadToDeg(q.pan_rad),
                  RadToDeg(q.tilt_rad), RadToDeg(q.left_vergence_rad),
                  RadToDeg(q.right_vergence_rad), ik.max_error_rad * 1e6, px ? px->x() : NAN,
                  px ? px->y() : NAN);
    }
  }
  if (json) {
    // No step saw the object: no closest step (null, not inf).
    const bool seen = std::isfinite(best_offset_px);
    PrintJsonLine({{"summary", true},
                   {"steps", steps},
                   {"ik_failures", failures},
                   {"object_d_m", object_d},
                   {"closest_step_d_m", seen ? nlohmann::json(best_d) : nlohmann::json(nullptr)},
                   {"closest_step_offset_px",
                    seen ? nlohmann::json(best_offset_px) : nlohmann::json(nullptr)}});
  } else {
    std::printf(
        "%d steps, %d IK failures; the object is nearest the image centre (%.2f px) at d = "
        "%.4f m (true %.4f m)\n",
        steps, failures, best_offset_px, best_d, object_d);
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace ag::cli
