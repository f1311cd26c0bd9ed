#include "core/pipeline/face_report.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace ag {

namespace {

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

}  // namespace

void FaceAccumulator::Add(const FaceObservation& o) {
  FaceReport& r = counts_;
  if (o.acquisition_failure != AcquisitionFailure::kNone) {
    ++r.acquisition_attempts;
    ++r.acquisition_failures[AcquisitionFailureName(o.acquisition_failure)];
    r.last_acquisition_error = o.acquisition_error;
  }
  if (r.t_face_first_seen_s < 0 &&
      (o.acquired || (o.acquisition_failure != AcquisitionFailure::kNone &&
                      AcquisitionFoundFace(o.acquisition_failure))))
    r.t_face_first_seen_s = o.t_s;
  if (o.acquired) {
    ++r.acquisition_attempts;
    ++r.models_acquired;
    if (r.t_first_model_s < 0) r.t_first_model_s = o.t_s;
  }
  if (o.anchored) ++r.models_anchored;
  if (o.model_generation == 0) return;
  ++after_first_;
  const sim::WorldState state = world_.StateAt(o.t_s);
  if (state.person.face_covered && !covered_) ++r.occlusions;
  if (!state.person.face_covered && covered_) reappeared_s_ = o.t_s;
  covered_ = state.person.face_covered;
  if (o.pose_valid) {
    ++tracked_;
    if (lost_since_ >= 0) {
      longest_loss_ = std::max(longest_loss_, o.t_s - lost_since_);
      lost_since_ = -1.0;
    }
    if (reappeared_s_ >= 0) {
      worst_after_occlusion_ = std::max(worst_after_occlusion_, o.t_s - reappeared_s_);
      reappeared_s_ = -1.0;
    }
    auto it = head_from_model_.find(o.model_generation);
    if (it == head_from_model_.end())
      it = head_from_model_
               .emplace(o.model_generation,
                        state.person.world_from_head.inverse() * o.world_from_model)
               .first;
    const Eigen::Isometry3d truth = state.person.world_from_head * it->second;
    const double et = (o.world_from_model.translation() - truth.translation()).norm();
    const double er =
        Eigen::AngleAxisd(truth.linear().transpose() * o.world_from_model.linear()).angle() *
        180.0 / M_PI;
    sum_t2_ += et * et;
    sum_r2_ += er * er;
    ++posed_;
  } else if (was_tracking_) {
    ++r.track_lost_count;
    lost_since_ = o.t_s;
  }
  was_tracking_ = o.pose_valid;
  const Eigen::Vector3d truth_gaze =
      state.person.right_eye_gaze.normalized() + state.person.left_eye_gaze.normalized();
  if (o.sample) gaze_err_.Add(AngleDeg(o.sample->direction, truth_gaze));
  if (o.gaze && o.gaze->valid) raw_err_.Add(AngleDeg(o.gaze->direction, truth_gaze));
}

FaceReport FaceAccumulator::Report() const {
  FaceReport r = counts_;
  r.evaluated = true;
  if (posed_ > 0) {
    r.head_translation_rmse_m = std::sqrt(sum_t2_ / posed_);
    r.head_rotation_rmse_deg = std::sqrt(sum_r2_ / posed_);
  }
  r.t_recover_s = r.occlusions > 0 ? worst_after_occlusion_ : longest_loss_;
  r.eye_gaze_median_err_deg = gaze_err_.Median();
  r.eye_gaze_raw_median_err_deg = raw_err_.Median();
  r.tracked_fraction = after_first_ > 0 ? static_cast<double>(tracked_) / after_first_ : 0.0;
  return r;
}

FaceReport EvaluateFaceTracking(const sim::World& world,
                                const std::vector<FaceObservation>& observations) {
  FaceAccumulator acc(world);
  for (const FaceObservation& o : observations) acc.Add(o);
  return acc.Report();
}

}  // namespace ag
