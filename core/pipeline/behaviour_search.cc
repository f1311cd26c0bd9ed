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
  const auto ncc = ScoreGazeLine(cl, cr, kinematics_, frame.joints, kl, kr, rec.line, ds,
                                 PlainNcc(options_.confirm_zdf));
  const auto contrast =
      ScoreGazeLine(cl, cr, kinematics_, frame.joints, kl, kr, rec.line, ds, options_.confirm_zdf);
  // Per candidate: how well the foveas correlate, plus how much better at zero disparity than
  // beside it (a smooth surface, the shirt, correlates at any disparity).
  struct Seen {
    double d, ncc, contrast;
  };
  std::vector<Seen> seen;
  for (std::size_t i = 0; i < ncc.size(); ++i)
    if (ncc[i].ncc && contrast[i].ncc && Reachable(ncc[i].point_m))
      seen.push_back({ncc[i].d_m, *ncc[i].ncc, *contrast[i].ncc});
  for (const auto& c : seen) rec.confirm_curve.emplace_back(c.d, c.ncc + c.contrast);
  // The best of the score averaged over the 2 kHalf + 1 candidates around each (a surface at zero
  // disparity holds its score over a few steps, a chance match of the small fovea does not), of
  // those with a confirming contrast among them if there are any.
  if (it != rec.hypotheses.end()) {
    bool best_confirmed = false;
    for (std::size_t i = 0; i < seen.size(); ++i) {
      const std::size_t a = i >= kHalf ? i - kHalf : 0, b = std::min(seen.size() - 1, i + kHalf);
      double sum = 0, peak_contrast = -2.0;
      for (std::size_t j = a; j <= b; ++j) {
        sum += seen[j].ncc + seen[j].contrast;
        peak_contrast = std::max(peak_contrast, seen[j].contrast);
      }
      const double mean = sum / static_cast<double>(b - a + 1);
      const bool ok = peak_contrast >= options_.confirm_min_contrast;
      if ((ok && !best_confirmed) || (ok == best_confirmed && mean > it->confirmed.score)) {
        it->confirmed = {seen[i].d, mean};
        it->contrast = peak_contrast;
        best_confirmed = ok;
      }
    }
  }
  const auto confirmed = [&](const SearchRecord::Hypothesis& h) {
    return h.contrast >= options_.confirm_min_contrast &&
           h.confirmed.score >= options_.confirm_min_score;
  };
  if (step_distances_.empty() && !spare_hypotheses_.empty() &&
      std::none_of(rec.hypotheses.begin(), rec.hypotheses.end(), confirmed)) {
    // None confirmed: look at the next best peaks too.
    for (const LinePeak& p : spare_hypotheses_) {
      rec.hypotheses.push_back({p, {p.d_m, -2.0}});
      step_distances_.push_back(p.d_m);
    }
    spare_hypotheses_.clear();
  }
  if (!step_distances_.empty()) return Fixate(rec.line.PointAt(step_distances_.front()), t);
  // All visited: the best confirmed candidate wins (of equal scores the nearer to the person: it
  // is the first surface the gaze meets).
  const SearchRecord::Hypothesis* best = nullptr;
  for (const auto& h : rec.hypotheses)
    if (confirmed(h) && (!best || h.confirmed.score > best->confirmed.score)) best = &h;
  if (best) {
    final_d_ = best->confirmed.d_m;
  } else {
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
  std::ostringstream detail;
  detail << rec.hypotheses.size() << " hypotheses; the best at d = " << *final_d_ << " m";
  AddEvent(t, "hypotheses_confirmed", detail.str());
  return Fixate(rec.line.PointAt(*final_d_), t);
}

}  // namespace ag
