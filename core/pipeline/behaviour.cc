#include "core/pipeline/behaviour.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/util/check.h"
#include "core/util/logging.h"

namespace ag {

const char* BehaviourStateName(BehaviourState s) {
  switch (s) {
    case BehaviourState::kIdle:
      return "Idle";
    case BehaviourState::kTrackHead:
      return "TrackHead";
    case BehaviourState::kWaitSteadyGaze:
      return "WaitSteadyGaze";
    case BehaviourState::kToLineStart:
      return "ToLineStart";
    case BehaviourState::kSearchLine:
      return "SearchLine";
    case BehaviourState::kShowObject:
      return "ShowObject";
    case BehaviourState::kReturnToFace:
      return "ReturnToFace";
    case BehaviourState::kAttention:
      return "Attention";
    case BehaviourState::kTrackPerson:
      return "TrackPerson";
  }
  return "?";
}

const char* SearchMethodName(SearchMethod m) {
  return m == SearchMethod::kFast ? "fast" : "stepping";
}

bool BehaviourOptions::Check() const {
  return steady.Check() && zdf.Check() && line_start_m > 0 && line_end_m > line_start_m &&
         line_step_m > 0 && (line_end_m - line_start_m) / line_step_m < 10000 &&
         settle_tol_rad > 0 && show_s >= 0 && fast_view_d_m > 0 &&
         fast_line_end_m > fast_line_start_m && fast_line_start_m > 0 && hypotheses.Check() &&
         confirm_zoom >= 0 && confirm_window_m >= 0 && confirm_window_far_m >= 0 &&
         confirm_zdf.Check() && surface_range_px >= 2 && surface_range_px <= 64 &&
         surface_shift_tol_px >= 0 && surface_min_ncc > -1 && surface_min_ncc <= 1 &&
         surface_min_uniqueness >= 0 && confirm_max_cover >= 0 && spare_hypotheses >= 0 &&
         repeat_search_deg >= 0 && repeat_search_deg < 90 && joint_margin_rad >= 0 &&
         settle_timeout_s > 0 && person.Check() && attention_hold_s >= 0 && lost_hold_s > 0 &&
         face_zoom_eye_px >= 0 && face_zoom_eye_px < 320 && zoom_settle_tol > 0;
}

Behaviour::Behaviour(const HeadKinematics& kinematics, const StereoZoomCamera& cameras,
                     const BehaviourOptions& options)
    : kinematics_(kinematics), cameras_(cameras), options_(options), detector_(options.steady) {
  THROW_CHECK_MSG(options_.Check(), "invalid behaviour options");
  if (!options_.skin_chart_path.empty()) {
    person_ = std::make_unique<PersonTracker>(
        kinematics_, cameras_, SkinChart::Load(options_.skin_chart_path), options_.person);
  }
}

Behaviour::~Behaviour() = default;

void Behaviour::AddEvent(double t, const std::string& name, const std::string& detail) {
  events_.push_back({t, name, detail});
}

void Behaviour::Enter(BehaviourState s, double t) {
  if (s == state_) return;
  state_ = s;
  ik_limited_ = false;
  AddEvent(t, std::string("state:") + BehaviourStateName(s));
}

std::optional<GazeLine> Behaviour::SearchLine() const {
  if (searches_.empty() || searches_.back().completed) return std::nullopt;
  return searches_.back().line;
}

std::vector<double> Behaviour::LineDistances(double start_m, double end_m) const {
  std::vector<double> ds;
  const int n = static_cast<int>(std::floor((end_m - start_m) / options_.line_step_m + 1e-9));
  for (int i = 0; i <= n; ++i) ds.push_back(start_m + i * options_.line_step_m);
  return ds;
}

std::optional<JointState> Behaviour::Fixate(const Eigen::Vector3d& point, double t) {
  fixation_ = point;
  const IkResult ik = target_joints_ ? SolveFixationIk(kinematics_, point, *target_joints_)
                                     : SolveFixationIk(kinematics_, point);
  if (!ik.ok() && !ik_limited_) {
    ik_limited_ = true;
    AddEvent(t, "ik_limit", ik.message);
  }
  if (ik.status == IkStatus::kBehindHead || !ik.joints.AllFinite()) return target_joints_;
  JointState q = ik.joints;
  for (int i = 0; i < kNumJoints; ++i) {
    const auto& l = kinematics_.Geometry().limits[i];
    double& v = q[static_cast<Joint>(i)];
    v = std::clamp(v, l.min_rad + options_.joint_margin_rad, l.max_rad - options_.joint_margin_rad);
  }
  if (!target_joints_ ||
      (q.AsVector() - target_joints_->AsVector()).cwiseAbs().maxCoeff() > options_.settle_tol_rad)
    move_started_s_ = now_s_;
  target_joints_ = q;
  return target_joints_;
}

bool Behaviour::Settled(const StereoFrame& frame) {
  if (!target_joints_) return true;
  // The images a search scores must be taken at the zoom it asked for (the wide view).
  const bool zoom_there =
      !zoom_target_ || std::abs(frame.zoom - *zoom_target_) <= options_.zoom_settle_tol;
  if (zoom_there && (frame.joints.AsVector() - target_joints_->AsVector()).cwiseAbs().maxCoeff() <=
                        options_.settle_tol_rad)
    return true;
  if (frame.t_s - move_started_s_ > options_.settle_timeout_s) {
    AddEvent(frame.t_s, "settle_timeout", "the head did not reach its target; going on");
    move_started_s_ = frame.t_s;
    return true;
  }
  return false;
}

bool Behaviour::Reachable(const Eigen::Vector3d& point) const {
  const IkResult ik = target_joints_ ? SolveFixationIk(kinematics_, point, *target_joints_)
                                     : SolveFixationIk(kinematics_, point);
  if (!ik.ok()) return false;
  for (int i = 0; i < kNumJoints; ++i) {
    const auto& l = kinematics_.Geometry().limits[i];
    const double v = ik.joints[static_cast<Joint>(i)];
    if (v < l.min_rad + options_.joint_margin_rad || v > l.max_rad - options_.joint_margin_rad)
      return false;
  }
  return true;
}

void Behaviour::StartSearch(double t) {
  const auto line = detector_.MeanLine();
  if (!line) return;
  SearchRecord r;
  r.method = options_.search;
  r.t_steady_s = t;
  r.line = *line;
  searches_.push_back(r);
  armed_ = false;
  confirming_ = false;
  final_d_.reset();
  std::ostringstream detail;
  detail << SearchMethodName(options_.search) << " from (" << line->origin_in_world.transpose()
         << ")";
  AddEvent(t, "search_started", detail.str());
  Enter(BehaviourState::kToLineStart, t);
  AddEvent(t, "motion_onset", "to the line");
}

bool Behaviour::RepeatsLastSearch() const {
  if (options_.repeat_search_deg <= 0 || searches_.empty()) return false;
  const auto line = detector_.MeanLine();
  if (!line) return false;
  const GazeLine& last = searches_.back().line;
  const double cos_angle =
      line->direction_in_world.normalized().dot(last.direction_in_world.normalized());
  return cos_angle >= std::cos(options_.repeat_search_deg * M_PI / 180.0) &&
         (line->origin_in_world - last.origin_in_world).norm() <= 0.05;
}

void Behaviour::FinishSearch(double t, double found_d, double score) {
  SearchRecord& r = searches_.back();
  r.completed = true;
  r.t_found_s = t;
  r.found_d_m = found_d;
  r.found_point_m = r.line.PointAt(found_d);
  r.ncc_max = score;
  std::ostringstream detail;
  detail << "d = " << found_d << " m, score " << score;
  AddEvent(t, "object_found", detail.str());
  show_until_s_ = t + options_.show_s;
  Enter(BehaviourState::kShowObject, t);
}

std::optional<JointState> Behaviour::GazeStep(const StereoFrame& frame,
                                              const std::vector<GazeSample>& gaze) {
  const double t = frame.t_s;
  now_s_ = t;
  for (const GazeSample& g : gaze) {
    detector_.Add(g);
    // The face the head returns to after a search: taken while the head is on the face, not
    // while it looks away (the face then lies at the edge of the wide view, where gaze from the
    // images mistakes other things for it). A position without a gaze (confidence 0: guessed by a
    // template, the face not tracked) only until a tracked face has been seen: a template that
    // half matches would steer the head off the face, where it cannot be found again.
    const bool on_face = state_ == BehaviourState::kTrackHead ||
                         state_ == BehaviourState::kWaitSteadyGaze || InAttentionState();
    if (g.confidence > 0) seen_tracked_face_ = true;
    if (g.origin_m.allFinite() && on_face && (g.confidence > 0 || !seen_tracked_face_))
      face_m_ = g.origin_m;
  }
  const bool steady = detector_.Status().steady;
  if (steady != steady_) {
    steady_ = steady;
    AddEvent(t, steady ? "steady_gaze_on" : "steady_gaze_off");
    if (!steady) armed_ = true;  // a new fixation may be searched once this one has ended
  }
  // The ZDF of the current fixation, for the snapshot and the stepping search.
  cv::Mat left, right;
  auto zdf_images = [&] {
    if (left.empty()) {
      left = PrepareZdfImage(frame.left, options_.zdf);
      right = PrepareZdfImage(frame.right, options_.zdf);
    }
  };
  zdf_images();
  last_zdf_ = CentreZdf(left, right, options_.zdf);

  switch (state_) {
    case BehaviourState::kTrackHead:
    case BehaviourState::kWaitSteadyGaze: {
      if (steady && armed_ && RepeatsLastSearch()) {
        armed_ = false;
        AddEvent(t, "search_skipped", "the same fixation as the last search");
      } else if (steady && armed_) {
        StartSearch(t);
      } else {
        Enter(
            detector_.Status().full ? BehaviourState::kWaitSteadyGaze : BehaviourState::kTrackHead,
            t);
      }
      break;
    }
    default:
      break;
  }

  switch (state_) {
    case BehaviourState::kIdle:
    case BehaviourState::kAttention:
    case BehaviourState::kTrackPerson:
      return std::nullopt;  // OnFrame and AttentionStep drive these
    case BehaviourState::kTrackHead:
    case BehaviourState::kWaitSteadyGaze:
      return face_m_ ? Fixate(*face_m_, t) : target_joints_;
    case BehaviourState::kToLineStart: {
      const SearchRecord& r = searches_.back();
      const double d = options_.search == SearchMethod::kStepping ? options_.line_start_m
                                                                  : options_.fast_view_d_m;
      Fixate(r.line.PointAt(d), t);
      if (!Settled(frame)) return target_joints_;
      AddEvent(t, "motion_done", "at the line");
      Enter(BehaviourState::kSearchLine, t);
      if (options_.search == SearchMethod::kStepping) {
        step_distances_ = LineDistances(options_.line_start_m, options_.line_end_m);
      } else {
        StartConfirmation(frame, left, right);
      }
      return Fixate(r.line.PointAt(step_distances_.front()), t);
    }
    case BehaviourState::kSearchLine: {
      SearchRecord& r = searches_.back();
      if (!Settled(frame)) return target_joints_;
      if (confirming_) return ConfirmStep(frame, left, right);
      // Settled at step_distances_.front(): measure the ZDF there.
      const double d = step_distances_.front();
      if (last_zdf_) r.ncc_curve.emplace_back(d, *last_zdf_);
      step_distances_.erase(step_distances_.begin());
      if (!step_distances_.empty()) return Fixate(r.line.PointAt(step_distances_.front()), t);
      const LinePeak best = BestOnCurve(r.ncc_curve);
      FinishSearch(t, r.ncc_curve.empty() ? d : best.d_m, best.score);
      return Fixate(r.found_point_m, t);
    }
    case BehaviourState::kShowObject:
      if (t >= show_until_s_) {
        Enter(BehaviourState::kReturnToFace, t);
        AddEvent(t, "motion_onset", "to the face");
        if (face_m_) return Fixate(*face_m_, t);
      }
      return Fixate(searches_.back().found_point_m, t);
    case BehaviourState::kReturnToFace:
      if (face_m_) Fixate(*face_m_, t);
      if (Settled(frame)) {
        AddEvent(t, "motion_done", "at the face");
        Enter(BehaviourState::kTrackHead, t);
      }
      return target_joints_;
  }
  return target_joints_;
}

}  // namespace ag
