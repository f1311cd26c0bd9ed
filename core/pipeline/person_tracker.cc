#include "core/pipeline/person_tracker.h"

#include <cmath>

#include "core/geometry/ego_motion.h"
#include "core/geometry/head_ik.h"
#include "core/geometry/triangulation.h"
#include "core/util/check.h"

namespace ag {

bool PersonTrackerOptions::Check() const {
  return attention.Check() && kalman.Check() && gain_per_s > 0 && lead_s >= 0 &&
         keep_threshold > 0 && keep_threshold <= attention.filter.presence_threshold &&
         max_ray_gap_m > 0 && assumed_depth_m > 0 && min_depth_m > 0 && max_depth_m > min_depth_m &&
         gate_m > 0 && regate_frames >= 1 && confirm_updates >= 0 && max_rate_rad_s > 0 &&
         coast_s > 0 && flow_radius_px > 0 && flow_sigma_floor_px > 0;
}

PersonTracker::PersonTracker(const HeadKinematics& kinematics, const StereoZoomCamera& cameras,
                             const SkinChart& chart, const PersonTrackerOptions& options)
    : kinematics_(kinematics), cameras_(cameras), options_(options), kalman_(options.kalman) {
  THROW_CHECK_MSG(options_.Check(), "invalid person tracker options");
  AttentionOptions right = options_.attention;
  right.filter.seed += 1;  // independent noise in the two filters
  left_ = std::make_unique<AttentionTracker>(cameras.left.width, cameras.left.height, chart,
                                             options_.attention);
  right_ =
      std::make_unique<AttentionTracker>(cameras.right.width, cameras.right.height, chart, right);
}

PersonTracker::~PersonTracker() = default;

void PersonTracker::ResetTracking() {
  kalman_ = ConstantVelocityKalman3(options_.kalman);
  rejected_in_a_row_ = 0;
  updates_ = 0;
  last_measurement_t_s_ = -1e9;
  track_.raw_m.reset();
  weakly_seen_ = false;
  track_.filtered_m.reset();
  track_.tentative_m.reset();
  track_.bearing_m.reset();
  bearing_t_s_ = -1e9;
}

std::optional<Eigen::Vector2d> PersonTracker::Projection(const StereoFrame& frame,
                                                         const CameraIntrinsics& k, Eye eye,
                                                         const Eigen::Vector3d& world) const {
  const Eigen::Vector3d c = kinematics_.WorldFromCamera(frame.joints, eye).inverse() * world;
  auto px = k.Project(c);
  if (px && (px->x() < 0 || px->y() < 0 || px->x() >= k.width || px->y() >= k.height)) px.reset();
  return px;
}

// Each camera's target flow, px/frame with the head's rotation removed, is the image motion a
// still camera would see: for the person at (X, Y, Z) in the camera frame, du/dt = fx (Z Vx - X Vz)
// / Z^2 and dv/dt = fy (Z Vy - Y Vz) / Z^2, linear in the velocity relative to the camera (its
// centre moves as the head turns). Measured at the Kalman position, after the position update.
void PersonTracker::UpdateVelocityFromFlow(const StereoFrame& frame, const Intrinsics& intrinsics) {
  if (!options_.flow_velocity || !previous_ || !kalman_.Initialised()) return;
  const double dt = frame.t_s - previous_->t_s;
  if (!(dt > 0)) return;
  for (int e = 0; e < 2; ++e) {
    const Eye eye = e == 0 ? Eye::kLeft : Eye::kRight;
    const CameraIntrinsics& k = intrinsics[e];
    const double scale = k.width / 320.0;
    const AttentionEstimate& estimate = e == 0 ? track_.left : track_.right;
    const AttentionTracker& tracker = e == 0 ? *left_ : *right_;
    const auto flow = tracker.FlowAt(estimate.centroid_px, options_.flow_radius_px * scale);
    if (!flow) continue;
    const Eigen::Isometry3d world_from_camera = kinematics_.WorldFromCamera(frame.joints, eye);
    const Eigen::Vector3d p = world_from_camera.inverse() * kalman_.Position();
    if (!(p.z() > options_.min_depth_m)) continue;
    Eigen::Matrix<double, 2, 3> image_from_velocity;
    image_from_velocity << k.fx / p.z(), 0, -k.fx * p.x() / (p.z() * p.z()), 0, k.fy / p.z(),
        -k.fy * p.y() / (p.z() * p.z());
    const Eigen::Matrix<double, 2, 3> a =
        image_from_velocity * world_from_camera.rotation().transpose();
    const Eigen::Vector3d camera_velocity =
        (world_from_camera.translation() -
         kinematics_.WorldFromCamera(previous_->joints, eye).translation()) /
        dt;
    const double floor = options_.flow_sigma_floor_px * scale;
    const Eigen::Vector2d sigma_px(std::sqrt(flow->covariance(0, 0) + floor * floor),
                                   std::sqrt(flow->covariance(1, 1) + floor * floor));
    kalman_.UpdateVelocity(a, flow->flow_px / dt + a * camera_velocity, sigma_px / dt);
  }
}

void PersonTracker::Observe(const StereoFrame& frame, bool tracking) {
  const Intrinsics k = {cameras_.AtZoom(Eye::kLeft, frame.zoom),
                        cameras_.AtZoom(Eye::kRight, frame.zoom)};
  std::optional<CameraMotion> motion[2];
  if (previous_ && frame.t_s > previous_->t_s) {
    const double dt = frame.t_s - previous_->t_s;
    const Eigen::Vector4d rate = (frame.joints.AsVector() - previous_->joints.AsVector()) / dt;
    const JointRates rates{rate(0), rate(1), rate(2), rate(3)};
    // The rotation between the two exposures, at the mid-point joint angles.
    const JointState mid =
        JointState::FromVector(0.5 * (frame.joints.AsVector() + previous_->joints.AsVector()));
    for (int e = 0; e < 2; ++e) {
      CameraMotion m;
      m.intrinsics = k[e];
      m.omega_camera = CameraAngularVelocity(mid, rates, e == 0 ? Eye::kLeft : Eye::kRight);
      m.dt_s = dt;
      motion[e] = m;
    }
  }
  std::optional<Eigen::Vector2d> focus[2];
  if (tracking && kalman_.Initialised()) {
    const Eigen::Vector3d expected =
        kalman_.PredictedPosition(std::max(0.0, frame.t_s - last_kalman_t_s_));
    focus[0] = Projection(frame, k[0], Eye::kLeft, expected);
    focus[1] = Projection(frame, k[1], Eye::kRight, expected);
  }
  // Nothing tracked and the head still since the last frame: the still skin is background.
  const bool still =
      !tracking && previous_ &&
      (frame.joints.AsVector() - previous_->joints.AsVector()).cwiseAbs().maxCoeff() < 1e-5;
  left_->SetStillBackground(still);
  right_->SetStillBackground(still);
  track_.left = left_->Process(frame.left, motion[0], focus[0]);
  track_.right = right_->Process(frame.right, motion[1], focus[1]);
  track_.left_particles.clear();
  track_.right_particles.clear();
  for (const auto& p : left_->Filter().Particles()) track_.left_particles.push_back(p.position_px);
  for (const auto& p : right_->Filter().Particles())
    track_.right_particles.push_back(p.position_px);
  auto motion_grid = [](const FlowField& f) {
    cv::Mat m(f.rows, f.cols, CV_32F);
    for (int r = 0; r < f.rows; ++r)
      for (int c = 0; c < f.cols; ++c) m.at<float>(r, c) = static_cast<float>(f.At(c, r).p_m);
    return m;
  };
  track_.left_skin = left_->SkinGrid().clone();
  track_.right_skin = right_->SkinGrid().clone();
  track_.left_motion = motion_grid(left_->Flow());
  track_.right_motion = motion_grid(right_->Flow());
  track_.raw_m.reset();
  if (tracking) Estimate(frame, k);
  StereoFrame header;
  header.t_s = frame.t_s;
  header.joints = frame.joints;
  header.zoom = frame.zoom;
  previous_ = header;
}

std::optional<Eigen::Vector3d> PersonTracker::Triangulate(const StereoFrame& frame,
                                                          const Intrinsics& k) const {
  const auto p = TriangulateStereo(kinematics_, frame.joints, k[0], k[1], track_.left.centroid_px,
                                   track_.right.centroid_px);
  if (!p || p->max_ray_distance_m > options_.max_ray_gap_m) return std::nullopt;
  const Eigen::Vector3d head = kinematics_.WorldFromTilt(frame.joints).translation();
  const double depth = (p->point - head).norm();
  if (depth < options_.min_depth_m || depth > options_.max_depth_m) return std::nullopt;
  return p->point;
}

// The 3-D measurement, the Kalman filter and, before a fix, the bearing.
void PersonTracker::Estimate(const StereoFrame& frame, const Intrinsics& k) {
  // Weak evidence (a still person: skin only) counts once the filter is confirmed on someone; a
  // first fix needs a person in both cameras.
  const double needed = kalman_.Initialised() && updates_ >= options_.confirm_updates
                            ? options_.keep_threshold
                            : options_.attention.filter.presence_threshold;
  const double weak = options_.keep_threshold;
  weakly_seen_ = false;
  track_.filtered_m.reset();
  track_.tentative_m.reset();
  if (track_.left.p_o > needed && track_.right.p_o > needed) {
    track_.raw_m = Triangulate(frame, k);
  } else if (kalman_.Initialised() && track_.left.p_o > weak && track_.right.p_o > weak) {
    const auto p = Triangulate(frame, k);
    weakly_seen_ = p && (*p - kalman_.Position()).norm() <= options_.gate_m;
  }
  if (kalman_.Initialised()) kalman_.Predict(std::max(0.0, frame.t_s - last_kalman_t_s_));
  last_kalman_t_s_ = frame.t_s;
  // Gating: a measurement far from where the filter expects the person is the attention filter
  // jumping to something else (a still person's p_o falls and the particles wander); many in a
  // row mean the person really is there, and the filter restarts.
  if (track_.raw_m && kalman_.Initialised() &&
      (*track_.raw_m - kalman_.Position()).norm() > options_.gate_m) {
    // Only strong evidence (p_o above the presence threshold in both cameras) counts towards a
    // restart: weak evidence elsewhere is skin-coloured background.
    if (!Present()) rejected_in_a_row_ = 0;
    if (updates_ < options_.confirm_updates ||
        (Present() && ++rejected_in_a_row_ >= options_.regate_frames)) {
      kalman_ = ConstantVelocityKalman3(options_.kalman);
      rejected_in_a_row_ = 0;
      updates_ = 0;
    } else {
      track_.raw_m.reset();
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
        FieldOfViewMeasurementSigmas(depth, k[0].width, k[0].height, k[0].fx, k[0].fy, baseline);
    kalman_.Update(*track_.raw_m, sigma);
    ++updates_;
    UpdateVelocityFromFlow(frame, k);
  }
  if (kalman_.Initialised() && frame.t_s - last_measurement_t_s_ > options_.coast_s)
    kalman_.StopMotion();
  // Before the first 3-D fix, one camera alone gives a bearing to turn along; a waved hand's p_o
  // dips under the threshold between swings, and the last bearing holds for coast_s meanwhile.
  if (kalman_.Initialised() || frame.t_s - bearing_t_s_ > options_.coast_s)
    track_.bearing_m.reset();
  if (!kalman_.Initialised() && SeenByEither()) {
    const bool left =
        track_.left.present && (!track_.right.present || track_.left.p_o >= track_.right.p_o);
    const Eye eye = left ? Eye::kLeft : Eye::kRight;
    const auto ray =
        k[left ? 0 : 1].Unproject(left ? track_.left.centroid_px : track_.right.centroid_px);
    if (ray) {
      const Eigen::Isometry3d world_from_camera = kinematics_.WorldFromCamera(frame.joints, eye);
      track_.bearing_m = world_from_camera * (*ray * options_.assumed_depth_m);
      bearing_t_s_ = frame.t_s;
    }
  }
  if (kalman_.Initialised())
    (updates_ >= options_.confirm_updates ? track_.filtered_m : track_.tentative_m) =
        kalman_.Position();
}

std::optional<JointTarget> PersonTracker::Command(const StereoFrame& frame) const {
  if (!kalman_.Initialised() && !track_.bearing_m) return std::nullopt;
  const Eigen::Vector3d aim =
      kalman_.Initialised() ? kalman_.PredictedPosition(options_.lead_s) : *track_.bearing_m;
  const IkResult ik = SolveFixationIk(kinematics_, aim, frame.joints);
  if (!ik.joints.AllFinite() || ik.status == IkStatus::kBehindHead) return std::nullopt;
  JointTarget t;
  t.joints = ik.joints;  // the vergence position commands (and pan/tilt for reference)
  t.velocity_mode = {true, true, false, false};
  if (kalman_.Initialised() && frame.t_s - last_measurement_t_s_ > options_.coast_s) {
    t.joints = frame.joints;  // nothing seen lately: hold still rather than follow a guess
    return t;                 // (zero rates)
  }
  double ff_pan = 0, ff_tilt = 0;
  if (options_.feed_forward && kalman_.Initialised()) {
    constexpr double kDt = 0.05;
    const IkResult ahead = SolveFixationIk(kinematics_, aim + kalman_.Velocity() * kDt, ik.joints);
    if (ahead.joints.AllFinite()) {
      ff_pan = (ahead.joints.pan_rad - ik.joints.pan_rad) / kDt;
      ff_tilt = (ahead.joints.tilt_rad - ik.joints.tilt_rad) / kDt;
    }
  }
  const double limit = options_.max_rate_rad_s;
  t.rates.pan_rad_s = std::clamp(
      options_.gain_per_s * (ik.joints.pan_rad - frame.joints.pan_rad) + ff_pan, -limit, limit);
  t.rates.tilt_rad_s = std::clamp(
      options_.gain_per_s * (ik.joints.tilt_rad - frame.joints.tilt_rad) + ff_tilt, -limit, limit);
  return t;
}

}  // namespace ag
