#include "core/pipeline/attention_report.h"

#include <cmath>

namespace ag {
namespace {

MeanStd Stats(const RunningMeanStd& v) {
  MeanStd s;
  s.n = v.Count();
  s.mean = v.Mean();
  s.std = v.Std();
  return s;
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
  a.tentative_m = s.person->tentative_m;
  return a;
}

AttentionAccumulator::AttentionAccumulator(const sim::World& world,
                                           const HeadKinematics& kinematics,
                                           const StereoZoomCamera& cameras)
    : world_(world), kinematics_(kinematics), cameras_(cameras) {}

void AttentionAccumulator::Add(const AttentionSample& a) {
  ++samples_;
  const sim::WorldState st = world_.StateAt(a.t_s);
  if (!st.person.present) return;
  ++with_person_;
  if (a.state != BehaviourState::kTrackPerson) return;
  ++tracking_;
  const CameraIntrinsics kl = cameras_.AtZoom(Eye::kLeft, a.zoom);
  const CameraIntrinsics kr = cameras_.AtZoom(Eye::kRight, a.zoom);
  if (err_left_.Count() == 0) fx_first_ = kl.fx;
  err_left_.Add(a.left_px.x() - kl.cx);
  err_right_.Add(a.right_px.x() - kr.cx);
  const Eigen::Vector3d head = st.person.HeadOrigin();
  for (int e = 0; e < 2; ++e) {
    const Eye eye = e == 0 ? Eye::kLeft : Eye::kRight;
    const CameraIntrinsics& k = e == 0 ? kl : kr;
    const Eigen::Vector3d c = kinematics_.WorldFromCamera(a.joints, eye).inverse() * head;
    if (auto px = k.Project(c)) (e == 0 ? truth_left_ : truth_right_).Add(px->x() - k.cx);
  }
  const Eigen::Vector3d origin = kinematics_.WorldFromTilt(a.joints).translation();
  const double true_range = (head - origin).norm();
  if (a.filtered_m) depth_.Add((*a.filtered_m - origin).norm() - true_range);
  if (a.tentative_m) depth_tentative_.Add((*a.tentative_m - origin).norm() - true_range);
  if (a.raw_m) depth_raw_.Add((*a.raw_m - origin).norm() - true_range);
}

AttentionReport AttentionAccumulator::Report(const std::vector<EngineEvent>& events,
                                             const PanLimits& pan) const {
  AttentionReport r;
  r.evaluated = samples_ > 0;
  const sim::Scenario& sc = world_.GetScenario();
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
    if (e.name == "attention" && !world_.StateAt(e.t_s).person.present) ++r.false_attention;
  r.tracking_err_left_px = Stats(err_left_);
  r.tracking_err_right_px = Stats(err_right_);
  r.truth_err_left_px = Stats(truth_left_);
  r.truth_err_right_px = Stats(truth_right_);
  r.depth_rmse_m = depth_.Rms();
  r.depth_raw_rmse_m = depth_raw_.Rms();
  r.depth_tentative_rmse_m = depth_tentative_.Rms();
  if (err_left_.Count() > 0 && sc.frame_rate_hz > 0) {
    const double dt = 1.0 / sc.frame_rate_hz;
    const int n = err_left_.Count();
    r.tracking_floor_left_px = TrackingErrorFloorPx(err_left_.First(), fx_first_, pan, dt, n);
    r.tracking_floor_right_px = TrackingErrorFloorPx(err_right_.First(), fx_first_, pan, dt, n);
  }
  r.tracking_fraction = with_person_ ? double(tracking_) / with_person_ : 0.0;
  return r;
}

AttentionReport EvaluateAttention(const sim::World& world, const HeadKinematics& kin,
                                  const StereoZoomCamera& cameras,
                                  const std::vector<AttentionSample>& samples,
                                  const std::vector<EngineEvent>& events, const PanLimits& pan) {
  AttentionAccumulator acc(world, kin, cameras);
  for (const AttentionSample& a : samples) acc.Add(a);
  return acc.Report(events, pan);
}

}  // namespace ag
