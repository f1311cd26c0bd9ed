// Gaining attention and tracking a person in 3-D (active-gaze paper section 3, Fig. 9 process A):
// the attention pipeline in each camera (flow with the head's own motion removed, skin colour,
// particle filter), the person's 3-D position from the two centroids, the Kalman filter (eq 13-14,
// in the world frame, where a walking person does move at a constant velocity; the paper's O_t
// turns with the head) with, beside the positions, the person's own image motion from the flow as
// a measurement of the velocity across each camera's line of sight, and the controllers of
// section 3.4: pan and tilt velocity commands proportional to the angle between the head's line
// of sight and the person (the paper's atan(x/z), atan(y/z)), plus a feed-forward of the person's
// angular velocity from the Kalman velocity, and the vergence position for the person's depth.
// Driven by the behaviour, one frame at a time; not thread-safe.
#pragma once

#include <array>
#include <memory>
#include <optional>

#include "core/control/head_controller.h"
#include "core/estimation/kalman.h"
#include "core/geometry/head_kinematics.h"
#include "core/geometry/stereo_zoom_camera.h"
#include "core/sensors/camera_source.h"
#include "core/vision/attention_tracker.h"

namespace ag {

struct PersonTrackerOptions {
  AttentionOptions attention;
  KalmanOptions kalman;
  double gain_per_s = 6.0;   // pan/tilt rate = gain * angle error (1/s)
  bool feed_forward = true;  // add the person's angular velocity (Kalman)
  // Aim where the Kalman filter expects the person this far ahead of the frame: the latency from
  // exposure to the command taking effect. Stepped mode has none (0.05 put the head 6 px ahead of
  // a 3 km/h walker at 2 m once the flow gave the filter the right velocity); real time on the
  // simulator is best at 0 too (walk_3kmh: std 6.1 px against 8.0 at 0.05). A slower vision
  // pipeline would want its frame-to-command latency.
  double lead_s = 0.0;
  // Once the filter is confirmed on someone, a camera's centroid is used down to this p_o
  // (hysteresis below the presence threshold): a person who stops walking gives no motion, only
  // skin (eq 10: 0.1 per particle on skin, at most; measured 0.04-0.05 for a still person at 2 m,
  // whose face does not hold all the particles), and the 3-D gate keeps the measurement on them.
  // Before, both cameras need p_o above the presence threshold.
  double keep_threshold = 0.03;
  double max_ray_gap_m = 0.15;  // left and right centroids must triangulate within this
  double min_depth_m = 0.3, max_depth_m = 8.0;  // plausible distances of a person
  double gate_m = 0.6;          // a 3-D measurement this far from the Kalman prediction is rejected
  int regate_frames = 15;       // ... unless this many in a row are: the filter restarts there
  int confirm_updates = 5;      // until this many measurements agree, a disagreeing one restarts
                                // the filter at once (a first fix on the wrong pair is common)
  double max_rate_rad_s = 1.0;  // pan/tilt rate commands are clamped to this: fast turns leave
                                // ego-motion residue that looks like a person
  double assumed_depth_m = 2.0;  // one camera sees the person: aim along its ray at this depth
  // The person's own image motion (the object flow over the skin around each centroid) as a
  // measurement of the Kalman velocity across the line of sight: a position-only filter learns a
  // start or a stop from a few frames of noisy positions and overshoots; the flow says it at once.
  bool flow_velocity = true;
  double flow_radius_px = 12.0;      // the neighbourhood of the centroid (at 320 px; scaled)
  double flow_sigma_floor_px = 0.3;  // px/frame (at 320 px): a body is not rigid
  double coast_s = 0.3;  // without an accepted measurement this long, the head holds still
                         // and the Kalman velocity is zeroed (the person has stopped)
  bool Check() const;
};

// What the tracker measured on a frame (for the snapshot, the report and the GUI).
struct PersonTrack {
  AttentionEstimate left, right;
  std::optional<Eigen::Vector3d> raw_m;  // triangulated from the centroids, world
  // The Kalman estimate once the filter is confirmed (confirm_updates measurements agreed): what
  // the tracker reports as the person's position. Before that it is tentative: a first fix on two
  // centroids that lie on different things is common (4.5 m off on wave_and_walk seed 1), and the
  // head steers by it but nothing reports it as the person.
  std::optional<Eigen::Vector3d> filtered_m;
  std::optional<Eigen::Vector3d> tentative_m;  // the Kalman estimate before it is confirmed
  std::optional<Eigen::Vector3d> bearing_m;    // before a 3-D fix: one camera's ray, assumed depth
  std::vector<Eigen::Vector2d> left_particles, right_particles;
  // The evidence grids of the last frame (CV_32F, the flow grid: 80x60 at 320x240): p_s and p_m.
  cv::Mat left_skin, right_skin, left_motion, right_motion;
};

class PersonTracker {
 public:
  PersonTracker(const HeadKinematics& kinematics, const StereoZoomCamera& cameras,
                const SkinChart& chart, const PersonTrackerOptions& options);
  ~PersonTracker();

  // Runs the attention pipeline of both cameras on the frame (ego-motion from the joints'
  // change since the previous frame; the Kalman prediction, projected, as each filter's focus)
  // and, once tracking, the 3-D estimate and the Kalman filter.
  void Observe(const StereoFrame& frame, bool tracking);
  // Both cameras see a person (p_o above the threshold).
  bool Present() const { return track_.left.present && track_.right.present; }
  // At least one camera sees a person (attention may start from one: a hand waved at the edge of
  // the view is often in only one image).
  bool SeenByEither() const { return track_.left.present || track_.right.present; }
  // While tracking: a 3-D measurement was accepted on the last frame.
  bool Measured() const { return track_.raw_m.has_value(); }
  // While tracking, before the filter is confirmed: both cameras still see weak evidence (p_o
  // above the keep threshold) that triangulates within the gate of the filter's position. A
  // still person's p_o (0.04-0.05) stays below the presence threshold; such a measurement is
  // too unreliable to update the filter with (the two centroids may lie on different things),
  // but it says the person is still there.
  bool WeaklySeen() const { return weakly_seen_; }
  // The joint command for the frame while tracking (nullopt before a 3-D estimate exists).
  std::optional<JointTarget> Command(const StereoFrame& frame) const;
  void ResetTracking();
  const PersonTrack& Track() const { return track_; }

 private:
  HeadKinematics kinematics_;
  StereoZoomCamera cameras_;
  PersonTrackerOptions options_;
  std::unique_ptr<AttentionTracker> left_, right_;
  // Each camera's intrinsics at a frame's zoom, by eye.
  using Intrinsics = std::array<CameraIntrinsics, 2>;
  std::optional<Eigen::Vector2d> Projection(const StereoFrame& frame, const CameraIntrinsics& k,
                                            Eye eye, const Eigen::Vector3d& world) const;
  ConstantVelocityKalman3 kalman_;
  void Estimate(const StereoFrame& frame, const Intrinsics& k);
  void UpdateVelocityFromFlow(const StereoFrame& frame, const Intrinsics& k);
  std::optional<StereoFrame> previous_;  // joints and time only (images dropped)
  double last_kalman_t_s_ = 0.0;
  double last_measurement_t_s_ = -1e9;
  double bearing_t_s_ = -1e9;  // when track_.bearing_m was seen
  int rejected_in_a_row_ = 0;
  int updates_ = 0;  // measurements the current filter has taken
  bool weakly_seen_ = false;
  // The 3-D point the two centroids triangulate to, when they meet within max_ray_gap_m at a
  // plausible depth.
  std::optional<Eigen::Vector3d> Triangulate(const StereoFrame& frame, const Intrinsics& k) const;
  PersonTrack track_;
};

}  // namespace ag
