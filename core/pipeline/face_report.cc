#include "core/pipeline/face_report.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace ag {

namespace {

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

double Median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

FaceReport EvaluateFaceTracking(const sim::World& world,
                                const std::vector<FaceObservation>& observations) {
  FaceReport r;
  r.evaluated = true;
  std::map<int, Eigen::Isometry3d> head_from_model;  // per model generation
  double sum_t2 = 0, sum_r2 = 0;
  int posed = 0, after_first = 0, tracked = 0;
  std::vector<double> gaze_err, raw_err;
  bool was_tracking = false;
  double lost_since = -1.0, longest_loss = -1.0;
  bool covered = false;
  double reappeared_s = -1.0;  // the face came out from behind the hand; not yet tracked
  double worst_after_occlusion = -1.0;
  for (const FaceObservation& o : observations) {
    if (o.acquired) {
      ++r.models_acquired;
      if (r.t_first_model_s < 0) r.t_first_model_s = o.t_s;
    }
    if (o.anchored) ++r.models_anchored;
    if (o.model_generation == 0) continue;
    ++after_first;
    const sim::WorldState state = world.StateAt(o.t_s);
    if (state.person.face_covered && !covered) ++r.occlusions;
    if (!state.person.face_covered && covered) reappeared_s = o.t_s;
    covered = state.person.face_covered;
    if (o.pose_valid) {
      ++tracked;
      if (lost_since >= 0) {
        longest_loss = std::max(longest_loss, o.t_s - lost_since);
        lost_since = -1.0;
      }
      if (reappeared_s >= 0) {
        worst_after_occlusion = std::max(worst_after_occlusion, o.t_s - reappeared_s);
        reappeared_s = -1.0;
      }
      auto it = head_from_model.find(o.model_generation);
      if (it == head_from_model.end())
        it = head_from_model
                 .emplace(o.model_generation,
                          state.person.world_from_head.inverse() * o.world_from_model)
                 .first;
      const Eigen::Isometry3d truth = state.person.world_from_head * it->second;
      const double et = (o.world_from_model.translation() - truth.translation()).norm();
      const double er =
          Eigen::AngleAxisd(truth.linear().transpose() * o.world_from_model.linear()).angle() *
          180.0 / M_PI;
      sum_t2 += et * et;
      sum_r2 += er * er;
      ++posed;
    } else if (was_tracking) {
      ++r.track_lost_count;
      lost_since = o.t_s;
    }
    was_tracking = o.pose_valid;
    const Eigen::Vector3d truth_gaze =
        state.person.right_eye_gaze.normalized() + state.person.left_eye_gaze.normalized();
    if (o.sample) gaze_err.push_back(AngleDeg(o.sample->direction, truth_gaze));
    if (o.gaze && o.gaze->valid) raw_err.push_back(AngleDeg(o.gaze->direction, truth_gaze));
  }
  if (posed > 0) {
    r.head_translation_rmse_m = std::sqrt(sum_t2 / posed);
    r.head_rotation_rmse_deg = std::sqrt(sum_r2 / posed);
  }
  r.t_recover_s = r.occlusions > 0 ? worst_after_occlusion : longest_loss;
  r.eye_gaze_median_err_deg = Median(gaze_err);
  r.eye_gaze_raw_median_err_deg = Median(raw_err);
  r.tracked_fraction = after_first > 0 ? static_cast<double>(tracked) / after_first : 0.0;
  return r;
}

}  // namespace ag
