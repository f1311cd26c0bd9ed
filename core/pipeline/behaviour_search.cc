// Behaviour, part 3: the fast search's confirmation. The line scoring from one wide pair ranks
// places along the gaze line; each of its best separated peaks (SearchHypotheses) is then fixated
// zoomed in, where a small fovea sees the object rather than the table and the person around it,
// and the candidates around it are scored from that pair. The best candidate wins; the head
// fixates it and measures its true ZDF (eq 7 at the image centres).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/pipeline/behaviour.h"

namespace ag {
namespace {
constexpr std::size_t kHalf = 2;  // the confirm score is averaged over 2 kHalf + 1 candidates

constexpr double kMinGapSteps = 3;  // a stretch of the line this many steps long counts as a gap

// The confirmation's fovea scoring plain NCC (its disparity contrast off).
ZdfOptions PlainNcc(ZdfOptions o) {
  o.contrast_shift_px = 0.0;
  return o;
}

}  // namespace

bool Behaviour::ZoomedConfirmation() const {
  return options_.confirm_zoom > 0 && !searches_.empty() &&
         searches_.back().method == SearchMethod::kFast;
}

void Behaviour::StartConfirmation(const StereoFrame& frame, const cv::Mat& left,
                                  const cv::Mat& right) {
  SearchRecord& rec = searches_.back();
  const CameraIntrinsics kl = cameras_.AtZoom(Eye::kLeft, frame.zoom);
  const CameraIntrinsics kr = cameras_.AtZoom(Eye::kRight, frame.zoom);
  const auto scores = ScoreGazeLine(
      left, right, kinematics_, frame.joints, kl, kr, rec.line,
      LineDistances(options_.fast_line_start_m, options_.fast_line_end_m), options_.zdf);
  for (const auto& c : scores)
    if (c.ncc && Reachable(c.point_m)) rec.ncc_curve.emplace_back(c.d_m, *c.ncc);
  std::vector<LinePeak> peaks = SearchHypotheses(rec.ncc_curve, options_.hypotheses);
  if (peaks.empty()) peaks.push_back({options_.fast_view_d_m, -2.0});  // nothing seen: look there
  // The next best peaks, whatever their score, in case none of these is confirmed.
  HypothesisOptions wider = options_.hypotheses;
  wider.margin = 2.0;
  wider.max_count = options_.hypotheses.max_count + options_.spare_hypotheses;
  spare_hypotheses_.clear();
  for (const LinePeak& p : SearchHypotheses(rec.ncc_curve, wider)) {
    const bool taken = std::any_of(peaks.begin(), peaks.end(), [&](const LinePeak& q) {
      return std::abs(q.d_m - p.d_m) < options_.hypotheses.separation_m;
    });
    if (!taken && static_cast<int>(spare_hypotheses_.size()) < options_.spare_hypotheses)
      spare_hypotheses_.push_back(p);
  }
  // Visit them in order along the line: the shortest path.
  std::sort(peaks.begin(), peaks.end(),
            [](const LinePeak& a, const LinePeak& b) { return a.d_m < b.d_m; });
  rec.hypotheses.clear();
  step_distances_.clear();
  covered_.clear();
  covers_left_ = options_.confirm_max_cover;
  for (const LinePeak& p : peaks) {
    rec.hypotheses.push_back({p, {p.d_m, -2.0}});
    step_distances_.push_back(p.d_m);
  }
  rec.confirm_zoom =
      ZoomedConfirmation()
          ? std::clamp(options_.confirm_zoom, cameras_.left.zoom_min, cameras_.left.zoom_max)
          : frame.zoom;
  confirming_ = true;
  final_d_.reset();
}

std::optional<JointState> Behaviour::ConfirmStep(const StereoFrame& frame, const cv::Mat& left,
                                                 const cv::Mat& right) {
  SearchRecord& rec = searches_.back();
  const double t = frame.t_s;
  const bool same_images = options_.confirm_zdf.gradient == options_.zdf.gradient;
  const cv::Mat cl = same_images ? left : PrepareZdfImage(frame.left, options_.confirm_zdf);
  const cv::Mat cr = same_images ? right : PrepareZdfImage(frame.right, options_.confirm_zdf);
  if (final_d_) {
    // Fixating the winner: its true ZDF.
    const auto zdf = CentreZdf(cl, cr, PlainNcc(options_.confirm_zdf));
    confirming_ = false;
    FinishSearch(t, *final_d_, zdf.value_or(-2.0));
    return Fixate(rec.found_point_m, t);
  }
  // Settled on the hypothesis step_distances_.front(): score the candidates around it.
  const double d0 = step_distances_.front();
  step_distances_.erase(step_distances_.begin());
  auto it = std::find_if(rec.hypotheses.begin(), rec.hypotheses.end(),
                         [&](const SearchRecord::Hypothesis& h) { return h.peak.d_m == d0; });
  const double lo = std::max(options_.fast_line_start_m, d0 - options_.confirm_window_m);
  const double hi = std::min(options_.fast_line_end_m, d0 + options_.confirm_window_far_m);
  const CameraIntrinsics kl = cameras_.AtZoom(Eye::kLeft, frame.zoom);
  const CameraIntrinsics kr = cameras_.AtZoom(Eye::kRight, frame.zoom);
  const std::vector<double> ds = LineDistances(lo, hi);
  covered_.emplace_back(lo, hi);
  const auto ncc = ScoreGazeLine(cl, cr, kinematics_, frame.joints, kl, kr, rec.line, ds,
                                 PlainNcc(options_.confirm_zdf));
  const auto contrast =
      ScoreGazeLine(cl, cr, kinematics_, frame.joints, kl, kr, rec.line, ds, options_.confirm_zdf);
  // Per candidate: how well the foveas correlate, plus how much better at zero disparity than
  // beside it (a smooth surface, the shirt, correlates at any disparity), and whether the surface
  // seen there lies at the candidate's own disparity.
  struct Seen {
    double d, ncc, contrast;
    bool surface;
    double shift;
  };
  const ZdfOptions plain = PlainNcc(options_.confirm_zdf);
  const int range = static_cast<int>(std::lround(options_.surface_range_px * cl.cols / 320.0));
  std::vector<Seen> seen;
  for (std::size_t i = 0; i < ncc.size(); ++i) {
    if (!ncc[i].ncc || !contrast[i].ncc || !Reachable(ncc[i].point_m)) continue;
    Seen c{ncc[i].d_m, *ncc[i].ncc, *contrast[i].ncc, false, 0.0};
    if (options_.confirm_surface) {
      // Half the change of the candidate's own disparity to its neighbours: a surface between two
      // candidates is at most that far from the nearer one's.
      double step_px = 0.0;
      const auto own = [&](std::size_t j) { return ncc[j].right_px.x() - ncc[j].left_px.x(); };
      for (std::size_t j : {i - 1, i + 1})
        if (j < ncc.size() && ncc[j].ncc) step_px = std::max(step_px, std::abs(own(j) - own(i)));
      const auto peak = FoveaDisparityPeak(cl, cr, ncc[i].left_px, ncc[i].right_px, plain, range);
      const double tol = 0.5 * step_px + options_.surface_shift_tol_px * cl.cols / 320.0;
      if (peak) {
        c.shift = peak->shift_px;
        c.surface = peak->interior && std::abs(peak->shift_px) <= tol &&
                    peak->ncc >= options_.surface_min_ncc &&
                    peak->ncc - peak->second_ncc >= options_.surface_min_uniqueness;
      }
    }
    seen.push_back(c);
  }
  for (const auto& c : seen) rec.confirm_curve.emplace_back(c.d, c.ncc + c.contrast);
  if (it != rec.hypotheses.end() && options_.confirm_surface) {
    // The surface at the candidates: of a run of neighbouring candidates that pass, the one
    // nearest zero disparity; of the runs, the first along the line (surface_first) or the best.
    for (std::size_t i = 0; i < seen.size(); ++i) {
      if (!seen[i].surface) continue;
      std::size_t best = i, j = i;
      for (; j < seen.size() && seen[j].surface; ++j)
        if (std::abs(seen[j].shift) < std::abs(seen[best].shift)) best = j;
      if (!it->surface || seen[best].ncc > it->surface_point.score)
        it->surface_point = {seen[best].d, seen[best].ncc};
      it->surface = true;
      if (options_.surface_first) break;
      i = j;
    }
  }
  // The best of the score averaged over the 2 kHalf + 1 candidates around each (a surface at zero
  // disparity holds its score over a few steps, a chance match of the small fovea does not), of
  // those with a confirming contrast among them if there are any.
  if (it != rec.hypotheses.end()) {
    std::vector<double> means(seen.size()), peaks(seen.size());
    for (std::size_t i = 0; i < seen.size(); ++i) {
      const std::size_t a = i >= kHalf ? i - kHalf : 0, b = std::min(seen.size() - 1, i + kHalf);
      double sum = 0, peak_contrast = -2.0;
      for (std::size_t j = a; j <= b; ++j) {
        sum += seen[j].ncc + seen[j].contrast;
        peak_contrast = std::max(peak_contrast, seen[j].contrast);
      }
      means[i] = sum / static_cast<double>(b - a + 1);
      peaks[i] = peak_contrast;
    }
    bool best_confirmed = false, first_taken = false;
    for (std::size_t i = 0; i < seen.size() && options_.confirm_first; ++i) {
      // The first local maximum of the score along the line that counts.
      const bool local = (i == 0 || means[i] >= means[i - 1]) &&
                         (i + 1 == seen.size() || means[i] >= means[i + 1]);
      if (local && peaks[i] >= options_.confirm_min_contrast &&
          means[i] >= options_.confirm_min_score) {
        it->confirmed = {seen[i].d, means[i]};
        it->contrast = peaks[i];
        first_taken = true;
        break;
      }
    }
    for (std::size_t i = 0; i < seen.size() && !first_taken; ++i) {
      const bool ok = peaks[i] >= options_.confirm_min_contrast;
      if ((ok && !best_confirmed) || (ok == best_confirmed && means[i] > it->confirmed.score)) {
        it->confirmed = {seen[i].d, means[i]};
        it->contrast = peaks[i];
        best_confirmed = ok;
      }
    }
  }
  const auto by_contrast = [&](const SearchRecord::Hypothesis& h) {
    return h.contrast >= options_.confirm_min_contrast &&
           h.confirmed.score >= options_.confirm_min_score;
  };
  if (step_distances_.empty() && !spare_hypotheses_.empty() &&
      std::none_of(rec.hypotheses.begin(), rec.hypotheses.end(), by_contrast)) {
    // None confirmed: look at the next best peaks too.
    for (const LinePeak& p : spare_hypotheses_) {
      rec.hypotheses.push_back({p, {p.d_m, -2.0}});
      step_distances_.push_back(p.d_m);
    }
    spare_hypotheses_.clear();
  }
  if (step_distances_.empty() && covers_left_ > 0 &&
      std::none_of(rec.hypotheses.begin(), rec.hypotheses.end(), by_contrast)) {
    // Still none: the nearest part of the segment no window has covered.
    if (const auto gap = FirstGap(covered_, options_.fast_line_start_m, options_.fast_line_end_m,
                                  kMinGapSteps * options_.line_step_m)) {
      const double d = std::min(gap->first + options_.confirm_window_m, gap->second);
      rec.hypotheses.push_back({{d, -2.0}, {d, -2.0}});
      step_distances_.push_back(d);
      --covers_left_;
    }
  }
  if (!step_distances_.empty()) return Fixate(rec.line.PointAt(step_distances_.front()), t);
  // All visited: the best candidate confirmed by its contrast wins (of equal scores the nearer to
  // the person); without one, the surface test's (the first or the best surface); without one,
  // the best zoomed score below the thresholds (fallback_best_zoomed); then the line scoring.
  const SearchRecord::Hypothesis* best = nullptr;
  for (const auto& h : rec.hypotheses)
    if (by_contrast(h) &&
        (!best || (options_.confirm_first ? h.confirmed.d_m < best->confirmed.d_m
                                          : h.confirmed.score > best->confirmed.score)))
      best = &h;
  const char* rule = "contrast";
  if (best) {
    final_d_ = best->confirmed.d_m;
  } else {
    for (const auto& h : rec.hypotheses)
      if (h.surface &&
          (!best || (options_.surface_first ? h.surface_point.d_m < best->surface_point.d_m
                                            : h.surface_point.score > best->surface_point.score)))
        best = &h;
    if (best) final_d_ = best->surface_point.d_m, rule = "surface";
  }
  if (!best && options_.fallback_best_zoomed) {
    // The best zoomed score, below the thresholds.
    for (const auto& h : rec.hypotheses)
      if (h.confirmed.score > -2 && (!best || h.confirmed.score > best->confirmed.score)) best = &h;
    if (best) final_d_ = best->confirmed.d_m, rule = "zoomed score";
  }
  if (!best) {
    rule = "line scoring";
    // None confirmed: the line scoring alone decides. The person sees the first surface along the
    // line, so of the interior peaks within first_peak_margin of the best, the nearest.
    const LinePeak top = BestOnCurve(rec.ncc_curve);
    final_d_ = top.score > -2 ? top.d_m : options_.fast_view_d_m;
    for (const LinePeak& p : InteriorPeaks(rec.ncc_curve))
      if (p.score >= top.score - options_.first_peak_margin) {
        final_d_ = p.d_m;
        break;
      }
  }
  rec.confirmed_by = rule;
  std::ostringstream detail;
  detail << rec.hypotheses.size() << " hypotheses; the best at d = " << *final_d_ << " m (by "
         << rule << ")";
  AddEvent(t, "hypotheses_confirmed", detail.str());
  return Fixate(rec.line.PointAt(*final_d_), t);
}

}  // namespace ag
