// The fast search's hypotheses: which places along the gaze line are worth fixating to confirm.
// The line scoring from one wide stereo pair (the paper's 100 px fovea covers most of a 320x240
// image) gives a low, broad curve on which the looked-at object and the surfaces around it (the
// table beside and behind it, the person's own chest) score within a few hundredths of each other;
// it ranks places, it does not decide between them. So the search keeps the few best separated
// peaks and lets a zoomed-in fixation of each decide (docs/report.md). Pure functions.
#pragma once

#include <optional>
#include <utility>
#include <vector>

namespace ag {

struct LinePeak {
  double d_m = 0.0;    // distance along the gaze line
  double score = 0.0;  // its score on the curve
};

struct HypothesisOptions {
  int max_count = 4;           // at most this many hypotheses
  double margin = 0.05;        // peaks scoring within this of the best
  double separation_m = 0.08;  // a peak closer than this to a better one is looked at with it
  bool Check() const { return max_count >= 1 && margin >= 0 && separation_m >= 0; }
};

// The interior local maxima of a (d, score) curve sorted by d (a point at least as high as both
// neighbours, finite), in the curve's order.
std::vector<LinePeak> InteriorPeaks(const std::vector<std::pair<double, double>>& curve);

// The interior local maxima of a (d, score) curve sorted by d, best first, within options.margin
// of the best interior peak, each at least options.separation_m from every better one kept, at
// most options.max_count. A maximum at either end of the curve is not a peak (it is the start of
// something outside the segment) unless the curve has no interior peak at all; then the best
// point is the only hypothesis. Empty for an empty curve.
std::vector<LinePeak> SearchHypotheses(const std::vector<std::pair<double, double>>& curve,
                                       const HypothesisOptions& options);

// The best of a curve's points (the first of equal scores); nullopt-free: {0, -2} when empty.
LinePeak BestOnCurve(const std::vector<std::pair<double, double>>& curve);

// The first stretch of [lo, hi] (nearest lo) that none of the intervals covers and that is at
// least min_len long; nullopt when there is none. The intervals may overlap, be unsorted or reach
// outside [lo, hi].
std::optional<std::pair<double, double>> FirstGap(std::vector<std::pair<double, double>> covered,
                                                  double lo, double hi, double min_len);

}  // namespace ag
