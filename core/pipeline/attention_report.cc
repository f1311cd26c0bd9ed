#include "core/pipeline/attention_report.h"

#include <cmath>

namespace ag {
namespace {

MeanStd Stats(const std::vector<double>& v) {
  MeanStd s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= v.size();
  for (double x : v) s.std += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(s.std / v.size());
  return s;
}

double Rmse(const std::vector<double>& e) {
  if (e.empty()) return -1.0;
  double sum = 0;
  for (double x : e) sum += x * x;
  return std::sqrt(sum / e.size());
}

}  // namespace

double TrackingErrorFloorPx(double first_err_px, double fx_px, const PanLimits& pan,
                            double frame_dt_s, int n) {
  if (n <= 0 || !std::isfinite(first_err_px) || !(fx_px > 0) || !(frame_dt_s > 0) ||
      !(pan.max_velocity_rad_s > 0) || !(pan.max_acceleration_rad_s2 > 0))
    return -1.0;
  const double a = pan.max_acceleration_rad_s2, v = pan.max_velocity_rad_s;
  const double angle = std::atan(std::abs(first_err_px) / fx_px);
  double sum_sq = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = k * frame_dt_s;
    const double turned = t <= v / a ? 0.5 * a * t * t : v * t - 0.5 * v * v / a;
    if (turned >= angle) break;
    const double left_px = fx_px * std::tan(angle - turned);
    sum_sq += left_px * left_px;
  }
  return std::sqrt(sum_sq / n);
}

std::optional<AttentionSample> AttentionSampleOf(const Snapshot& s) {
  if (!s.person) return std::nullopt;
  AttentionSample a;
  a.t_s = s.t_s;
  a.state = s.state;
  a.joints = s.joints;
  a.zoom = s.zoom;
  a.p_o_left = s.person->left.p_o;
  a.p_o_right = s.person->right.p_o;
  a.left_px = s.person->left.centroid_px;
  a.right_px = s.person->right.centroid_px;
  a.raw_m = s.person->raw_m;
  a.filtered_m = s.person->filtered_m;
  return a;
}

AttentionReport EvaluateAttention(const sim::World& world, const HeadKinematics& kin,
                                  const ZoomCameraModel& camera,
                                  const std::vector<AttentionSample>& samples,
                                  const std::vector<EngineEvent>& events, const PanLimits& pan) {
  AttentionReport r;
  r.evaluated = !samples.empty();
  const sim::Scenario& sc = world.GetScenario();
  // t_attention: from the first wave, or the person's entry, to TrackPerson.
  double reference = sc.person.enter_s;
  if (!sc.person.waves.empty()) reference = sc.person.waves.front().start_s;
  for (const EngineEvent& e : events) {
    if (e.name == "state:TrackPerson" && e.t_s >= reference && sc.person.present) {
      r.t_attention_s = e.t_s - reference;
      break;
    }
  }
  for (const EngineEvent& e : events)
    if (e.name == "attention" && !world.StateAt(e.t_s).person.present) ++r.false_attention;
  std::vector<double> el, er, tl, tr, depth, depth_raw;
  int with_person = 0, tracking = 0;
  double fx_first = 0.0;  // at the first tracked frame
  for (const AttentionSample& a : samples) {
    const sim::WorldState st = world.StateAt(a.t_s);
    if (!st.person.present) continue;
    ++with_person;
    if (a.state != BehaviourState::kTrackPerson) continue;
    ++tracking;
    const CameraIntrinsics k = camera.AtZoom(std::clamp(a.zoom, camera.zoom_min, camera.zoom_max));
    if (el.empty()) fx_first = k.fx;
    el.push_back(a.left_px.x() - k.cx);
    er.push_back(a.right_px.x() - k.cx);
    const Eigen::Vector3d head = st.person.HeadOrigin();
    for (int e = 0; e < 2; ++e) {
      const Eye eye = e == 0 ? Eye::kLeft : Eye::kRight;
      const Eigen::Vector3d c = kin.WorldFromCamera(a.joints, eye).inverse() * head;
      if (auto px = k.Project(c)) (e == 0 ? tl : tr).push_back(px->x() - k.cx);
    }
    const Eigen::Vector3d origin = kin.WorldFromTilt(a.joints).translation();
    const double true_range = (head - origin).norm();
    if (a.filtered_m) depth.push_back((*a.filtered_m - origin).norm() - true_range);
    if (a.raw_m) depth_raw.push_back((*a.raw_m - origin).norm() - true_range);
  }
  r.tracking_err_left_px = Stats(el);
  r.tracking_err_right_px = Stats(er);
  r.truth_err_left_px = Stats(tl);
  r.truth_err_right_px = Stats(tr);
  r.depth_rmse_m = Rmse(depth);
  r.depth_raw_rmse_m = Rmse(depth_raw);
  if (!el.empty() && sc.frame_rate_hz > 0) {
    const double dt = 1.0 / sc.frame_rate_hz;
    const int n = static_cast<int>(el.size());
    r.tracking_floor_left_px = TrackingErrorFloorPx(el.front(), fx_first, pan, dt, n);
    r.tracking_floor_right_px = TrackingErrorFloorPx(er.front(), fx_first, pan, dt, n);
  }
  r.tracking_fraction = with_person ? double(tracking) / with_person : 0.0;
  return r;
}

}  // namespace ag
