#include "core/vision/attention_filter.h"

#include <algorithm>
#include <cmath>

#include "core/util/check.h"

namespace ag {

bool AttentionFilterOptions::Check() const {
  return particles >= 10 && noise_px >= 0 && alpha_m > 0 && alpha_m < 1 && alpha_s > 0 &&
         alpha_s < 1 && resample_fraction >= 0 && resample_fraction <= 1 &&
         presence_threshold > 0 && presence_threshold < 1;
}

AttentionFilter::AttentionFilter(int width, int height, const AttentionFilterOptions& options)
    : width_(width), height_(height), options_(options), rng_(options.seed) {
  THROW_CHECK_MSG(width > 0 && height > 0, "the attention filter needs an image size");
  THROW_CHECK_MSG(options_.Check(), "invalid attention filter options");
  Reset();
}

void AttentionFilter::Reset() {
  std::uniform_real_distribution<double> ux(0, width_), uy(0, height_);
  particles_.assign(options_.particles, AttentionParticle());
  for (auto& p : particles_) {
    p.position_px = Eigen::Vector2d(ux(rng_), uy(rng_));
    p.weight = 1.0;
  }
  estimate_ = AttentionEstimate();
}

// Systematic resampling of resample_fraction of the particles by weight; the rest uniform.
void AttentionFilter::Select() {
  const int n = static_cast<int>(particles_.size());
  const int kept = static_cast<int>(std::lround(options_.resample_fraction * n));
  double total = 0;
  for (const auto& p : particles_) total += p.weight;
  std::vector<AttentionParticle> next;
  next.reserve(n);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  if (total > 0 && kept > 0) {
    const double step = total / kept;
    double target = u01(rng_) * step, cumulative = 0;
    std::size_t i = 0;
    for (int k = 0; k < kept; ++k, target += step) {
      while (i + 1 < particles_.size() && cumulative + particles_[i].weight < target)
        cumulative += particles_[i++].weight;
      next.push_back(particles_[i]);
    }
  }
  std::uniform_real_distribution<double> ux(0, width_), uy(0, height_);
  while (static_cast<int>(next.size()) < n) {
    AttentionParticle p;
    p.position_px = Eigen::Vector2d(ux(rng_), uy(rng_));
    next.push_back(p);
  }
  particles_ = std::move(next);
}

// The densest cell of a weighted histogram (cells radius_px wide), then mean shift with a flat
// kernel of that radius: the weighted mean of the heavier cluster of particles.
Eigen::Vector2d AttentionFilter::Mode(double radius_px) const {
  const int cols = std::max(1, static_cast<int>(std::ceil(width_ / radius_px)));
  const int rows = std::max(1, static_cast<int>(std::ceil(height_ / radius_px)));
  std::vector<double> cells(static_cast<std::size_t>(cols) * rows, 0.0);
  for (const auto& p : particles_) {
    const int c = std::min(cols - 1, static_cast<int>(p.position_px.x() / radius_px));
    const int r = std::min(rows - 1, static_cast<int>(p.position_px.y() / radius_px));
    cells[r * cols + c] += p.weight;
  }
  const auto best = std::max_element(cells.begin(), cells.end()) - cells.begin();
  return MeanShift(
      Eigen::Vector2d(((best % cols) + 0.5) * radius_px, ((best / cols) + 0.5) * radius_px),
      radius_px);
}

Eigen::Vector2d AttentionFilter::MeanShift(Eigen::Vector2d centre, double radius_px) const {
  for (int iteration = 0; iteration < 10; ++iteration) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double weight = 0;
    for (const auto& p : particles_) {
      if ((p.position_px - centre).squaredNorm() > radius_px * radius_px) continue;
      sum += p.weight * p.position_px;
      weight += p.weight;
    }
    if (weight <= 0) break;
    const Eigen::Vector2d next = sum / weight;
    const bool converged = (next - centre).norm() < 0.05;
    centre = next;
    if (converged) break;
  }
  return centre;
}

double AttentionFilter::MassNear(const Eigen::Vector2d& centre, double radius_px) const {
  double weight = 0;
  for (const auto& p : particles_)
    if ((p.position_px - centre).squaredNorm() <= radius_px * radius_px) weight += p.weight;
  return weight;
}

AttentionEstimate AttentionFilter::Update(const FlowField& motion, const FlowField& flow,
                                          const cv::Mat& skin_grid, double frames) {
  THROW_CHECK_MSG(flow.cols > 0 && skin_grid.type() == CV_32F && skin_grid.cols == flow.cols &&
                      skin_grid.rows == flow.rows && motion.cols > 0,
                  "the skin grid must match the flow grid");
  THROW_CHECK_MSG(std::isfinite(frames) && frames > 0, "frames must be positive");
  Select();
  const double w = options_.noise_px * width_ / 320.0;
  std::uniform_real_distribution<double> noise(-w / 2, w / 2);
  double sum = 0, sx = 0, sy = 0;
  for (auto& p : particles_) {
    // Eq 9: constant velocity from the flow where the particle is, plus uniform noise.
    const FlowPatch& at = motion.Nearest(p.position_px.x(), p.position_px.y());
    p.position_px += at.flow_px * frames + Eigen::Vector2d(noise(rng_), noise(rng_));
    // A particle that leaves the image is re-seeded uniformly (clamping would pile particles up on
    // the border and make a mode there).
    if (p.position_px.x() < 0 || p.position_px.x() >= width_ || p.position_px.y() < 0 ||
        p.position_px.y() >= height_) {
      std::uniform_real_distribution<double> ux(0, width_), uy(0, height_);
      p.position_px = Eigen::Vector2d(ux(rng_), uy(rng_));
    }
    // Eq 10 at the particle's new position.
    const FlowPatch& here = flow.Nearest(p.position_px.x(), p.position_px.y());
    const int c =
        std::clamp(static_cast<int>(p.position_px.x() / flow.spacing_px), 0, flow.cols - 1);
    const int r =
        std::clamp(static_cast<int>(p.position_px.y() / flow.spacing_px), 0, flow.rows - 1);
    double ps = skin_grid.at<float>(r, c);
    double pm = here.p_m;
    if (!std::isfinite(ps)) ps = 0;  // a NaN measurement counts as no evidence
    if (!std::isfinite(pm)) pm = 0;
    ps = std::clamp(ps, 0.0, 1.0);
    pm = std::clamp(pm, 0.0, 1.0);
    p.weight = (pm * (1 - options_.alpha_m) + options_.alpha_m) *
               (ps * (1 - options_.alpha_s) + options_.alpha_s);
    sum += p.weight;
    sx += p.weight * p.position_px.x();
    sy += p.weight * p.position_px.y();
  }
  estimate_.p_o = sum / particles_.size();
  estimate_.mean_px = Eigen::Vector2d(sx / sum, sy / sum);  // eq 11, weights normalised
  const double radius = std::max(4.0, w);
  estimate_.centroid_px = Mode(radius);
  // A focus with at least a quarter of the heavier mode's weight around it wins.
  if (focus_ && focus_->allFinite() &&
      MassNear(*focus_, 2 * radius) >= 0.25 * MassNear(estimate_.centroid_px, radius)) {
    estimate_.centroid_px = MeanShift(*focus_, 2 * radius);
    estimate_.centroid_px = MeanShift(estimate_.centroid_px, radius);
  }
  focus_.reset();
  estimate_.present = estimate_.p_o > options_.presence_threshold;
  return estimate_;
}

}  // namespace ag
