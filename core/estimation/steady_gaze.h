// Steady-gaze detection, the active-gaze paper's eq 6: sigma_yaw and sigma_pitch are the
// confidence-weighted standard deviations (weights normalised to sum 1) of the gaze yaw and pitch
// over the last t0 seconds; the gaze is steady when both are at or below their thresholds and the
// window is (nearly) full. Also gives the weighted mean gaze line of the window, which the search
// follows. Not thread-safe (one owner: the behaviour).
#pragma once

#include <deque>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/gaze_line.h"

namespace ag {

struct GazeSample {
  double t_s = 0.0;
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();     // head origin, world
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();  // unit, world
  double confidence = 1.0;                                // 0..1
};

struct SteadyGazeOptions {
  double window_s = 3.0;             // t0 (paper: 3 s)
  double yaw_threshold_deg = 5.0;    // sigma_y0 (paper: 5 deg)
  double pitch_threshold_deg = 5.0;  // sigma_p0 (paper: 5 deg)
  double min_coverage = 0.98;        // the samples must span the window (less sampling gaps)
  bool Check() const;
};

struct SteadyGazeStatus {
  double t_s = 0.0;
  double sigma_yaw_deg = 0.0;
  double sigma_pitch_deg = 0.0;
  bool steady = false;
  std::size_t samples = 0;
  double span_s = 0.0;  // time covered by the window's samples
  bool full = false;    // span_s covers the window (min_coverage)
};

class SteadyGazeDetector {
 public:
  explicit SteadyGazeDetector(const SteadyGazeOptions& options = {});

  // Adds a sample (time must not go backwards; NaN or zero-confidence samples are ignored) and
  // returns the status after it.
  SteadyGazeStatus Add(const GazeSample& sample);
  const SteadyGazeStatus& Status() const { return status_; }
  // Confidence-weighted mean gaze line of the current window; nullopt when empty.
  std::optional<GazeLine> MeanLine() const;
  void Reset();

 private:
  void Recompute();
  SteadyGazeOptions options_;
  std::deque<GazeSample> window_;
  SteadyGazeStatus status_;
};

}  // namespace ag
