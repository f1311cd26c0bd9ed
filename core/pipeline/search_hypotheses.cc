#include "core/pipeline/search_hypotheses.h"

#include <algorithm>
#include <cmath>

#include "core/util/check.h"

namespace ag {

LinePeak BestOnCurve(const std::vector<std::pair<double, double>>& curve) {
  LinePeak best{0.0, -2.0};
  for (const auto& [d, s] : curve)
    if (s > best.score) best = {d, s};
  return best;
}

std::vector<LinePeak> InteriorPeaks(const std::vector<std::pair<double, double>>& curve) {
  std::vector<LinePeak> peaks;
  for (std::size_t i = 1; i + 1 < curve.size(); ++i) {
    const double s = curve[i].second;
    if (std::isfinite(s) && s >= curve[i - 1].second && s >= curve[i + 1].second)
      peaks.push_back({curve[i].first, s});
  }
  return peaks;
}

std::vector<LinePeak> SearchHypotheses(const std::vector<std::pair<double, double>>& curve,
                                       const HypothesisOptions& options) {
  THROW_CHECK_MSG(options.Check(), "invalid search hypothesis options");
  std::vector<LinePeak> peaks = InteriorPeaks(curve);
  if (peaks.empty()) {
    if (curve.empty()) return {};
    return {BestOnCurve(curve)};
  }
  // Best first; of equal scores the nearer to the person first.
  std::stable_sort(peaks.begin(), peaks.end(),
                   [](const LinePeak& a, const LinePeak& b) { return a.score > b.score; });
  std::vector<LinePeak> out;
  for (const LinePeak& p : peaks) {
    if (p.score < peaks.front().score - options.margin) break;
    const bool separate = std::all_of(out.begin(), out.end(), [&](const LinePeak& q) {
      return std::abs(q.d_m - p.d_m) >= options.separation_m;
    });
    if (separate) out.push_back(p);
    if (static_cast<int>(out.size()) == options.max_count) break;
  }
  return out;
}

std::optional<std::pair<double, double>> FirstGap(std::vector<std::pair<double, double>> covered,
                                                  double lo, double hi, double min_len) {
  std::sort(covered.begin(), covered.end());
  double from = lo;
  for (const auto& [a, b] : covered) {
    if (std::min(a, hi) - from >= min_len) return std::make_pair(from, std::min(a, hi));
    from = std::max(from, b);
    if (from >= hi) return std::nullopt;
  }
  if (hi - from >= min_len) return std::make_pair(from, hi);
  return std::nullopt;
}

}  // namespace ag
