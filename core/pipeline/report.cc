#include "core/pipeline/report.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

namespace ag {

std::string DriverStatusText(DriverStatus status, const std::string& message) {
  if (status == DriverStatus::kOk) return "ok";
  return std::string(status == DriverStatus::kFault ? "fault: " : "disconnected: ") + message;
}

SearchEvaluation EvaluateSearch(const sim::World& world, const SearchRecord& r) {
  SearchEvaluation e;
  e.record = r;
  const sim::WorldState steady = world.StateAt(r.t_steady_s);
  e.true_object_id = steady.person.gaze_target_id == "head" ? "" : steady.person.gaze_target_id;
  if (!r.completed) return e;
  e.t_search_s = r.t_found_s - r.t_steady_s;
  const sim::WorldState found = world.StateAt(r.t_found_s);
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& o : found.objects) {
    const double d = world.DistanceToObject(found, o.id, r.found_point_m);
    if (d < nearest && d <= 0.05) nearest = d, e.found_object_id = o.id;
  }
  e.found = !e.true_object_id.empty() && e.found_object_id == e.true_object_id;
  if (!e.true_object_id.empty()) {
    // The true gaze line at the moment the gaze became steady, through the true object.
    const Eigen::Vector3d origin = steady.person.HeadOrigin(), dir = steady.person.GazeDirection();
    const auto span = world.IntersectObject(steady, e.true_object_id, origin, dir);
    if (span) {
      // The robot sees the object from the other side than the person: its ZDF can only find where
      // the line runs through the object, so the error is the distance to that chord.
      const double t_in = std::max(0.0, span->first), t_out = std::max(t_in, span->second);
      const double t = std::clamp((r.found_point_m - origin).dot(dir), t_in, t_out);
      e.object_error_m = (r.found_point_m - (origin + t * dir)).norm();
      e.object_entry_error_m = (r.found_point_m - (origin + t_in * dir)).norm();
    } else {
      e.object_error_m = e.object_entry_error_m =
          world.DistanceToObject(steady, e.true_object_id, r.found_point_m);
    }
  }
  return e;
}

void Summarise(const sim::World& world, const std::vector<SearchRecord>& records,
               RunReport* report) {
  report->searches.clear();
  int found = 0;
  for (const auto& r : records) {
    report->searches.push_back(EvaluateSearch(world, r));
    const SearchEvaluation& e = report->searches.back();
    found += e.found;
    report->object_error_m = std::max(report->object_error_m, e.object_error_m);
    report->t_search_s = std::max(report->t_search_s, e.t_search_s);
  }
  report->success_rate = records.empty() ? 0.0 : static_cast<double>(found) / records.size();
}

const SearchEvaluation* SearchOfLook(const RunReport& report, const std::string& object_id,
                                     double t_start_s, double t_end_s) {
  for (const SearchEvaluation& e : report.searches)
    if (e.true_object_id == object_id && e.record.t_steady_s >= t_start_s &&
        e.record.t_steady_s < t_end_s)
      return &e;
  return nullptr;
}

bool FoundWithin(const SearchEvaluation& e, double max_error_m) {
  return e.found && e.object_error_m >= 0 && e.object_error_m <= max_error_m;
}

std::string ReportToJson(const RunReport& r) {
  using nlohmann::json;
  auto num = [](double v) { return v < 0 ? json(nullptr) : json(v); };
  json j;
  j["scenario"] = r.scenario;
  j["search"] = r.search;
  j["gaze_source"] = r.gaze_source;
  j["motors"] = r.motors;
  j["motor_status"] = r.motor_status;
  j["zoom"] = r.zoom;
  j["zoom_status"] = r.zoom_status;
  j["cameras"] = r.cameras;
  j["camera_status"] = r.camera_status;
  j["engine_camera"] = r.engine_camera;
  j["engine_right_camera"] = r.engine_right_camera;
  j["engine_kinematics"] = r.engine_kinematics;
  j["mode"] = r.mode;
  j["frames"] = r.frames;
  j["wall_s"] = r.wall_s;
  j["sim_s"] = r.sim_s;
  json events = json::array();
  for (const auto& e : r.events)
    events.push_back({{"t_s", e.t_s}, {"name", e.name}, {"detail", e.detail}});
  j["events"] = events;
  json searches = json::array();
  for (const auto& e : r.searches) {
    json curve = json::array(), confirm = json::array();
    for (const auto& [d, s] : e.record.ncc_curve) curve.push_back({d, s});
    for (const auto& [d, s] : e.record.confirm_curve) confirm.push_back({d, s});
    json hypotheses = json::array();
    for (const auto& h : e.record.hypotheses)
      hypotheses.push_back(
          {{"d_m", h.peak.d_m},
           {"score", h.peak.score},
           {"confirmed_d_m", h.confirmed.d_m},
           {"confirmed_score", h.confirmed.score > -2 ? json(h.confirmed.score) : json(nullptr)},
           {"contrast", h.contrast > -2 ? json(h.contrast) : json(nullptr)},
           {"surface_d_m", h.surface ? json(h.surface_point.d_m) : json(nullptr)},
           {"surface_ncc", h.surface ? json(h.surface_point.score) : json(nullptr)}});
    const Eigen::Vector3d& p = e.record.found_point_m;
    searches.push_back(
        {{"found", r.scored ? json(e.found) : json(nullptr)},
         {"completed", e.record.completed},
         {"found_object_id", e.found_object_id.empty() ? json(nullptr) : json(e.found_object_id)},
         {"true_object_id", e.true_object_id.empty() ? json(nullptr) : json(e.true_object_id)},
         {"object_error_m", num(e.object_error_m)},
         {"object_entry_error_m", num(e.object_entry_error_m)},
         {"t_steady_gaze_s", e.record.t_steady_s},
         {"t_search_s", num(e.t_search_s)},
         {"ncc_max", e.record.completed ? json(e.record.ncc_max) : json(nullptr)},
         {"found_d_m", e.record.completed ? json(e.record.found_d_m) : json(nullptr)},
         {"found_point_m", e.record.completed ? json::array({p.x(), p.y(), p.z()}) : json(nullptr)},
         {"ncc_curve", curve},
         {"confirm_curve", confirm},
         {"hypotheses", hypotheses},
         {"confirm_zoom",
          e.record.method == SearchMethod::kFast ? json(e.record.confirm_zoom) : json(nullptr)},
         {"confirmed_by",
          e.record.confirmed_by.empty() ? json(nullptr) : json(e.record.confirmed_by)}});
  }
  j["searches"] = searches;
  j["scored"] = r.scored;
  j["success_rate"] = r.scored ? json(r.success_rate) : json(nullptr);
  j["object_error_m"] = num(r.object_error_m);
  j["t_search_s"] = num(r.t_search_s);
  j["watchdog_holds"] = r.watchdog_holds;
  if (r.attention.evaluated) {
    const AttentionReport& a = r.attention;
    auto stats = [](const MeanStd& m) {
      return m.n == 0 ? json(nullptr) : json({{"mean", m.mean}, {"std", m.std}, {"n", m.n}});
    };
    j["t_attention_s"] = num(a.t_attention_s);
    j["tracking_err_px"] = {{"left", stats(a.tracking_err_left_px)},
                            {"right", stats(a.tracking_err_right_px)}};
    j["tracking_truth_err_px"] = {{"left", stats(a.truth_err_left_px)},
                                  {"right", stats(a.truth_err_right_px)}};
    j["tracking_err_floor_px"] = {{"left", num(a.tracking_floor_left_px)},
                                  {"right", num(a.tracking_floor_right_px)}};
    j["false_attention"] = a.false_attention;
    j["depth_rmse_m"] = num(a.depth_rmse_m);
    j["depth_raw_rmse_m"] = num(a.depth_raw_rmse_m);
    j["depth_tentative_rmse_m"] = num(a.depth_tentative_rmse_m);
    j["tracking_fraction"] = a.tracking_fraction;
  }
  if (r.face.evaluated) {
    const FaceReport& f = r.face;
    j["head_translation_rmse_m"] = num(f.head_translation_rmse_m);
    j["head_rotation_rmse_deg"] = num(f.head_rotation_rmse_deg);
    j["eye_gaze_median_err_deg"] = num(f.eye_gaze_median_err_deg);
    j["eye_gaze_raw_median_err_deg"] = num(f.eye_gaze_raw_median_err_deg);
    j["track_lost_count"] = f.track_lost_count;
    j["t_recover_s"] = num(f.t_recover_s);
    j["face_occlusions"] = f.occlusions;
    j["t_first_model_s"] = num(f.t_first_model_s);
    j["t_face_first_seen_s"] = num(f.t_face_first_seen_s);
    j["face_models_acquired"] = f.models_acquired;
    j["face_acquisition_attempts"] = f.acquisition_attempts;
    j["face_acquisition_failures"] = json::object();
    for (const auto& [reason, n] : f.acquisition_failures)
      j["face_acquisition_failures"][reason] = n;
    j["face_acquisition_last_error"] =
        f.last_acquisition_error.empty() ? json(nullptr) : json(f.last_acquisition_error);
    j["face_models_anchored"] = f.models_anchored;
    j["face_tracked_fraction"] = f.tracked_fraction;
  }
  j["safety_clamps"] = r.safety_clamps;
  // Event details carry text from outside (a device's message, a remote command's frame id):
  // invalid UTF-8 in it is replaced, never the end of the report.
  return j.dump(2, ' ', false, json::error_handler_t::replace);
}

}  // namespace ag
