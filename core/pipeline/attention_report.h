// The attention part of the run report (docs/report.md): per frame what the attention pipeline
// measured, and the scores against ground truth: t_attention_s, tracking_err_px per camera (the
// paper's measure: the tracked centroid's x against the image centre while tracking; and the
// truth's: the person's true head projected), false_attention, depth_rmse_m (the confirmed Kalman
// estimate), depth_tentative_rmse_m (the Kalman estimate before confirmation) and depth_raw_rmse_m
// (triangulated, unfiltered).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/stereo_zoom_camera.h"
#include "core/pipeline/snapshot.h"
#include "core/sim/world.h"
#include "core/util/running_stats.h"

namespace ag {

// One frame's attention measurements (kept by the session for the report and the telemetry).
struct AttentionSample {
  double t_s = 0.0;
  BehaviourState state = BehaviourState::kIdle;
  JointState joints;
  double zoom = 1.0;
  double p_o_left = 0.0, p_o_right = 0.0;
  Eigen::Vector2d left_px = Eigen::Vector2d::Zero(), right_px = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector3d> raw_m, filtered_m, tentative_m;
};

std::optional<AttentionSample> AttentionSampleOf(const Snapshot& snapshot);

struct MeanStd {
  double mean = 0.0, std = 0.0;
  int n = 0;
};

struct AttentionReport {
  bool evaluated = false;
  double t_attention_s = -1.0;  // first wave (or the person's entry) to TrackPerson; -1: never
  MeanStd tracking_err_left_px, tracking_err_right_px;  // centroid x - cx while tracking
  MeanStd truth_err_left_px, truth_err_right_px;        // true head x - cx while tracking
  int false_attention = 0;     // attention events with no person in the world
  double depth_rmse_m = -1.0;  // confirmed Kalman range to the head vs the true head range
  double depth_tentative_rmse_m = -1.0;  // the same before the filter is confirmed
  double depth_raw_rmse_m = -1.0;
  double tracking_fraction = 0.0;  // of the frames with a person, the share in TrackPerson
  // The smallest RMS tracking error, sqrt(mean^2 + std^2), any head with these pan motors could
  // reach on these frames (TrackingErrorFloorPx): -1 without tracked frames.
  double tracking_floor_left_px = -1.0, tracking_floor_right_px = -1.0;
};

// The pan motor's limits, for the tracking error's floor.
struct PanLimits {
  double max_velocity_rad_s = 0.0;
  double max_acceleration_rad_s2 = 0.0;
};

// A floor under the RMS of the x tracking error over n tracked frames, the first of them with
// error first_err_px and the head at rest (attention is gained with the head still): however it is
// steered, by frame k the pan has turned at most as far as accelerating flat out (then at full
// speed) takes it, so frame k's error is at least what is left of the first frame's angle; every
// later frame counts as zero. |mean| <= m and std <= s together need this floor <= sqrt(m^2 + s^2).
double TrackingErrorFloorPx(double first_err_px, double fx_px, const PanLimits& pan,
                            double frame_dt_s, int n);

// The attention report built frame by frame in constant memory (a long run keeps no per-frame
// list). Holds references to the world and kinematics: they must outlive it (the cameras are
// copied). Not thread-safe.
class AttentionAccumulator {
 public:
  AttentionAccumulator(const sim::World& world, const HeadKinematics& kinematics,
                       const StereoZoomCamera& cameras);
  void Add(const AttentionSample& sample);
  AttentionReport Report(const std::vector<EngineEvent>& events, const PanLimits& pan) const;

 private:
  const sim::World& world_;
  const HeadKinematics& kinematics_;
  StereoZoomCamera cameras_;
  int samples_ = 0, with_person_ = 0, tracking_ = 0;
  double fx_first_ = 0.0;  // at the first tracked frame
  RunningMeanStd err_left_, err_right_, truth_left_, truth_right_, depth_, depth_raw_,
      depth_tentative_;
};

// The same over a list of samples.
AttentionReport EvaluateAttention(const sim::World& world, const HeadKinematics& kinematics,
                                  const StereoZoomCamera& cameras,
                                  const std::vector<AttentionSample>& samples,
                                  const std::vector<EngineEvent>& events, const PanLimits& pan);

}  // namespace ag
