// Behaviour, part 2: the frame entry point and Fig. 9 process A (gaining attention and tracking
// the person with motion and skin), and the hand-over to and from the gaze states (process B).
#include <cmath>
#include <sstream>

#include "core/pipeline/behaviour.h"

namespace ag {
namespace {

constexpr double kAtHomeRad = 0.0087;   // 0.5 deg: the head counts as at its default pose
constexpr double kPresenceGapS = 0.15;  // absences this short do not restart the attention hold

}  // namespace

std::optional<JointTarget> Behaviour::OnFrame(const StereoFrame& frame,
                                              const std::vector<GazeSample>& gaze) {
  std::optional<JointTarget> target = JointStep(frame, gaze);
  // A zoomed confirmation with the face zoom off: afterwards the zoom goes back to where it was.
  if (options_.face_zoom_eye_px <= 0 && state_ == BehaviourState::kToLineStart &&
      ZoomedConfirmation() && !zoom_restore_)
    zoom_restore_ = frame.zoom;
  zoom_target_ = ZoomTarget(frame);
  if (zoom_restore_ && state_ != BehaviourState::kShowObject &&
      state_ != BehaviourState::kToLineStart && state_ != BehaviourState::kSearchLine &&
      std::abs(frame.zoom - *zoom_restore_) <= options_.zoom_settle_tol)
    zoom_restore_.reset();
  if (zoom_target_) {
    if (!target) {
      // Hold the joints where they are going, but still move the zoom.
      if (!target_joints_) return std::nullopt;
      target = JointTarget{*target_joints_, frame.t_s};
    }
    target->zoom = zoom_target_;
  }
  return target;
}

std::optional<double> Behaviour::ZoomTarget(const StereoFrame& frame) const {
  // The fast search confirms and shows the object zoomed in.
  if (ZoomedConfirmation() && ((state_ == BehaviourState::kSearchLine && confirming_) ||
                               state_ == BehaviourState::kShowObject))
    return searches_.back().confirm_zoom;
  if (options_.face_zoom_eye_px <= 0) return zoom_restore_;
  const bool on_face =
      state_ == BehaviourState::kTrackHead || state_ == BehaviourState::kWaitSteadyGaze;
  const ZoomCameraModel& camera = cameras_.left;  // one zoom command drives both lenses
  if (!on_face || !face_m_) return camera.zoom_min;
  const double z = (*face_m_ - kinematics_.CameraCentre(frame.joints, Eye::kLeft)).norm();
  const double eye_px = options_.face_zoom_eye_px * camera.width / 320.0;
  // fx(zoom) = intercept + slope * zoom; the eyes are eye_px apart when fx = eye_px z / 0.09.
  const double fx = eye_px * z / 0.09;
  const double zoom = (fx - camera.fx_intercept_px) / camera.fx_slope_px;
  return std::clamp(zoom, camera.zoom_min, camera.zoom_max);
}

std::optional<JointTarget> Behaviour::JointStep(const StereoFrame& frame,
                                                const std::vector<GazeSample>& gaze) {
  const double t = frame.t_s;
  if (!default_pose_) default_pose_ = frame.joints;
  for (const GazeSample& g : gaze)
    if (g.origin_m.allFinite()) last_gaze_s_ = g.t_s;
  const bool gaze_live = last_gaze_s_ && t - *last_gaze_s_ <= options_.lost_hold_s;
  // Head and gaze measurements take over from motion and skin (Fig. 9 B)...
  if (InAttentionState() && gaze_live) {
    if (person_) person_->ResetTracking();
    present_since_s_.reset();
    absent_since_s_.reset();
  }
  // ... and when they stop, the head goes back to finding the person by itself.
  if ((state_ == BehaviourState::kTrackHead || state_ == BehaviourState::kWaitSteadyGaze) &&
      !gaze_live) {
    AddEvent(t, "gaze_lost", "no head or gaze measurements");
    face_m_.reset();
    Enter(BehaviourState::kIdle, t);
  }
  std::optional<JointState> q = GazeStep(frame, gaze);
  if (InAttentionState() && gaze_live && face_m_) {
    Enter(BehaviourState::kTrackHead, t);
    q = Fixate(*face_m_, t);
  }
  if (InAttentionState()) return AttentionStep(frame);
  if (!q) return std::nullopt;
  JointTarget target;
  target.joints = *q;
  target.t_s = t;
  return target;
}

std::optional<JointTarget> Behaviour::AttentionStep(const StereoFrame& frame) {
  const double t = frame.t_s;
  auto home = [&]() -> std::optional<JointTarget> {
    if (!default_pose_) return std::nullopt;
    JointTarget target;
    target.joints = *default_pose_;
    target.t_s = t;
    return target;
  };
  if (!person_) return state_ == BehaviourState::kIdle ? home() : std::nullopt;
  const bool tracking = state_ != BehaviourState::kIdle;
  person_->Observe(frame, tracking);
  // A person in either camera; while tracking, a measurement the 3-D gate accepted (down to the
  // keep threshold) counts too, and so does weak evidence near the filter before it is confirmed.
  const bool present =
      person_->SeenByEither() || (tracking && (person_->Measured() || person_->WeaklySeen()));
  if (present) {
    if (!present_since_s_) present_since_s_ = t;
    last_present_s_ = t;
    absent_since_s_.reset();
  } else {
    // A wave stops at each end of its swing: gaps up to kPresenceGapS keep the count going.
    if (!last_present_s_ || t - *last_present_s_ > kPresenceGapS) present_since_s_.reset();
    if (!absent_since_s_) absent_since_s_ = t;
  }
  switch (state_) {
    case BehaviourState::kIdle:
      // Attention is gained at the default pose, with the head still: while it is still moving
      // there, what ego-motion compensation leaves on a skin-coloured background looks like a
      // person.
      if (default_pose_ &&
          (frame.joints.AsVector() - default_pose_->AsVector()).cwiseAbs().maxCoeff() >
              kAtHomeRad) {
        present_since_s_.reset();
      }
      if (present_since_s_ && t - *present_since_s_ >= options_.attention_hold_s) {
        const PersonTrack& p = person_->Track();
        std::ostringstream detail;
        detail << "p_o " << p.left.p_o << " / " << p.right.p_o;
        AddEvent(t, "attention", detail.str());
        Enter(BehaviourState::kAttention, t);
        person_->ResetTracking();
      }
      return home();
    case BehaviourState::kAttention:
    case BehaviourState::kTrackPerson: {
      if (absent_since_s_ && t - *absent_since_s_ >= options_.lost_hold_s) {
        AddEvent(t, "person_lost", "no motion and skin in either camera");
        person_->ResetTracking();
        Enter(BehaviourState::kIdle, t);
        AddEvent(t, "motion_onset", "to the default pose");
        return home();
      }
      auto command = person_->Command(frame);
      if (command && state_ == BehaviourState::kAttention) Enter(BehaviourState::kTrackPerson, t);
      if (command) {
        command->t_s = t;
        const PersonTrack& track = person_->Track();
        fixation_ = track.filtered_m ? track.filtered_m : track.tentative_m;
        return command;
      }
      // No 3-D estimate yet: hold still (a fresh target keeps the watchdog quiet).
      JointTarget hold;
      hold.joints = frame.joints;
      hold.t_s = t;
      return hold;
    }
    default:
      return std::nullopt;
  }
}

}  // namespace ag
