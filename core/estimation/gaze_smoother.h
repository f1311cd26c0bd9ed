// Gaze smoothing. The HRI gaze thesis smooths the gaze with a moving average of 5 samples applied
// twice (a triangular window over 9 samples, 4 samples of lag). The alternative here adapts: a
// one-euro filter (Casiez et al. 2012) on the direction, whose cut-off rises with the speed, so a
// fixation is smoothed hard while a gaze shift passes with little lag. Both work on the unit
// direction and renormalise; the origin is smoothed the same way. Not thread-safe.
#pragma once

#include <deque>
#include <optional>

#include "core/estimation/steady_gaze.h"

namespace ag {

enum class GazeSmoothing { kNone, kMovingAverage5x2, kOneEuro };
const char* GazeSmoothingName(GazeSmoothing smoothing);

struct GazeSmootherOptions {
  GazeSmoothing method = GazeSmoothing::kOneEuro;
  double min_cutoff_hz = 1.0;  // one-euro: the cut-off during a fixation
  double beta = 0.7;           // one-euro: cut-off increase per (rad/s) of gaze speed
  double derivative_cutoff_hz = 1.0;
  bool Check() const { return min_cutoff_hz > 0 && beta >= 0 && derivative_cutoff_hz > 0; }
};

class GazeSmoother {
 public:
  explicit GazeSmoother(const GazeSmootherOptions& options = {});
  // The smoothed sample for this one (the moving average lags: its output is dated like its
  // input, the lag shows as delay).
  GazeSample Add(const GazeSample& sample);
  void Reset();

 private:
  GazeSmootherOptions options_;
  std::deque<GazeSample> raw_, first_;  // moving average: the inputs and the first pass
  std::optional<GazeSample> last_;      // one-euro: the previous output
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
};

}  // namespace ag
