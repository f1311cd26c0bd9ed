#include "core/pipeline/person_tracker.h"

#include <cmath>

#include "core/geometry/ego_motion.h"
#include "core/geometry/head_ik.h"
#include "core/geometry/triangulation.h"
#include "core/util/check.h"

namespace ag {

bool PersonTrackerOptions::Check() const {
  return attention.Check() && kalman.Check() && gain_per_s > 0 && lead_s >= 0 &&
         max_ray_gap_m > 0 && min_depth_m > 0 && max_depth_m > min_depth_m && gate_m > 0 &&
         regate_frames >= 1 && coast_s > 0;
}

PersonTracker::PersonTracker(const HeadKinematics& kinematics, const ZoomCameraModel& camera,
                             const SkinChart& chart, const PersonTrackerOptions& options)
    : kinematics_(kinematics), camera_(camera), options_(options), kalman_(options.kalman) {
  THROW_CHECK_MSG(options_.Check(), "invalid person tracker options");
  AttentionOptions right = options_.attention;
  right.filter.seed += 1;  // independent noise in the two filters
  left_ = std::make_unique<AttentionTracker>(camera.width, camera.height, chart,
                                             options_.attention);
  right_ = std::make_unique<AttentionTracker>(camera.width, camera.height, chart, right);
}

PersonTracker::~PersonTracker() = default;

void PersonTracker::ResetTracking() {
  kalman_ = ConstantVelocityKalman3(options_.kalman);
  rejected_in_a_row_ = 0;
  last_measurement_t_s_ = -1e9;
  track_.raw_m.reset();
  track_.filtered_m.reset();
}

void PersonTracker::Observe(const StereoFrame& frame, bool tracking) {
  const double zoom = std::clamp(frame.zoom, camera_.zoom_min, camera_.zoom_max);
  const CameraIntrinsics k = camera_.AtZoom(zoom);
  std::optional<CameraMotion> motion[2];
  if (previous_ && frame.t_s > previous_->t_s) {
    const double dt = frame.t_s - previous_->t_s;
    const Eigen::Vector4d rate = (frame.joints.AsVector() - previous_->joints.AsVector()) / dt;
    const JointRates rates{rate(0), rate(1), rate(2), rate(3)};
    // The rotation between the two exposures, at the mid-point joint angles.
    const JointState mid = JointState::FromVector(
        0.5 * (frame.joints.AsVector() + previous_->joints.AsVector()));
    for (int e = 0; e < 2; ++e) {
      CameraMotion m;
      m.intrinsics = k;
      m.omega_camera = CameraAngularVelocity(mid, rates, e == 0 ? Eye::kLeft : Eye::kRight);
      m.dt_s = dt;
      motion[e] = m;
    }
  }
  track_.left = left_->Process(frame.left, motion[0]);
  track_.right = right_->Process(frame.right, motion[1]);
  track_.left_particles.clear();
  track_.right_particles.clear();
  for (const auto& p : left_->Filter().Particles()) track_.left_particles.push_back(p.position_px);
  for (const auto& p : right_->Filter().Particles())
    track_.right_particles.push_back(p.position_px);
  StereoFrame header;
  header.t_s = frame.t_s;
  header.joints = frame.joints;
  header.zoom = frame.zoom;
  previous_ = header;

  track_.raw_m.reset();
  if (!tracking) return;
  if (Present()) {
    const auto p = TriangulateStereo(kinematics_, frame.joints, k, k, track_.left.centroid_px,
                                     track_.right.centroid_px);
    if (p && p->max_ray_distance_m <= options_.max_ray_gap_m) {
      const Eigen::Vector3d head = kinematics_.WorldFromTilt(frame.joints).translation();
      const double depth = (p->point - head).norm();
      if (depth >= options_.min_depth_m && depth <= options_.max_depth_m) track_.raw_m = p->point;
    }
  }
  if (kalman_.Initialised()) kalman_.Predict(std::max(0.0, frame.t_s - last_kalman_t_s_));
  last_kalman_t_s_ = frame.t_s;
  // Gating: a measurement far from where the filter expects the person is the attention filter
  // jumping to something else (a still person's p_o falls and the particles wander); many in a
  // row mean the person really is there, and the filter restarts.
  if (track_.raw_m && kalman_.Initialised() &&
      (*track_.raw_m - kalman_.Position()).norm() > options_.gate_m) {
    if (++rejected_in_a_row_ < options_.regate_frames) {
      track_.raw_m.reset();
    } else {
      kalman_ = ConstantVelocityKalman3(options_.kalman);
      rejected_in_a_row_ = 0;
    }
  } else if (track_.raw_m) {
    rejected_in_a_row_ = 0;
  }
  if (track_.raw_m) {
    last_measurement_t_s_ = frame.t_s;
    const Eigen::Vector3d head = kinematics_.WorldFromTilt(frame.joints).translation();
    const double depth = std::max(options_.min_depth_m, (*track_.raw_m - head).norm());
    const double baseline = (kinematics_.WorldFromCamera(frame.joints, Eye::kLeft).translation() -
                             kinematics_.WorldFromCamera(frame.joints, Eye::kRight).translation())
                                .norm();
    // Fig. 8's deviations are along the head's axes (x across, y up, z along the line of sight);
    // the filter runs in the world frame, where the head is at most a pan and tilt away: the
    // across-axis deviation applies to x and the depth deviation to z, as for a head facing +z.
    const Eigen::Vector3d sigma =
        FieldOfViewMeasurementSigmas(depth, k.width, k.height, k.fx, k.fy, baseline);
    kalman_.Update(*track_.raw_m, sigma);
  }
  if (kalman_.Initialised()) track_.filtered_m = kalman_.Position();
}

std::optional<JointTarget> PersonTracker::Command(const StereoFrame& frame) const {
  if (!kalman_.Initialised()) return std::nullopt;
  const Eigen::Vector3d aim = kalman_.PredictedPosition(options_.lead_s);
  const IkResult ik = SolveFixationIk(kinematics_, aim, frame.joints);
  if (!ik.joints.AllFinite() || ik.status == IkStatus::kBehindHead) return std::nullopt;
  JointTarget t;
  t.joints = ik.joints;  // the vergence position commands (and pan/tilt for reference)
  t.velocity_mode = {true, true, false, false};
  if (frame.t_s - last_measurement_t_s_ > options_.coast_s) {
    t.joints = frame.joints;  // nothing seen lately: hold still rather than follow a guess
    return t;                 // (zero rates)
  }
  double ff_pan = 0, ff_tilt = 0;
  if (options_.feed_forward) {
    constexpr double kDt = 0.05;
    const IkResult ahead = SolveFixationIk(kinematics_, aim + kalman_.Velocity() * kDt, ik.joints);
    if (ahead.joints.AllFinite()) {
      ff_pan = (ahead.joints.pan_rad - ik.joints.pan_rad) / kDt;
      ff_tilt = (ahead.joints.tilt_rad - ik.joints.tilt_rad) / kDt;
    }
  }
  t.rates.pan_rad_s = options_.gain_per_s * (ik.joints.pan_rad - frame.joints.pan_rad) + ff_pan;
  t.rates.tilt_rad_s = options_.gain_per_s * (ik.joints.tilt_rad - frame.joints.tilt_rad) + ff_tilt;
  return t;
}

}  // namespace ag
