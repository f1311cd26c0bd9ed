#include "core/estimation/steady_gaze.h"

#include <cmath>

#include "core/geometry/rotation.h"
#include "core/util/check.h"

namespace ag {

bool SteadyGazeOptions::Check() const {
  return window_s > 0 && yaw_threshold_deg > 0 && pitch_threshold_deg > 0 && min_coverage >= 0 &&
         min_coverage <= 1;
}

SteadyGazeDetector::SteadyGazeDetector(const SteadyGazeOptions& options) : options_(options) {
  THROW_CHECK_MSG(options_.Check(), "invalid steady-gaze options");
}

void SteadyGazeDetector::Reset() {
  window_.clear();
  status_ = SteadyGazeStatus();
}

SteadyGazeStatus SteadyGazeDetector::Add(const GazeSample& s) {
  const bool finite = std::isfinite(s.t_s) && s.origin_m.allFinite() && s.direction.allFinite() &&
                      std::isfinite(s.confidence) && s.direction.norm() > 1e-9;
  if (!finite || s.confidence <= 0.0 || (!window_.empty() && s.t_s < window_.back().t_s))
    return status_;
  GazeSample sample = s;
  sample.direction.normalize();
  window_.push_back(sample);
  while (!window_.empty() && window_.front().t_s < s.t_s - options_.window_s) window_.pop_front();
  status_.t_s = s.t_s;
  Recompute();
  return status_;
}

void SteadyGazeDetector::Recompute() {
  double wsum = 0, my = 0, mp = 0;
  std::vector<double> yaw(window_.size()), pitch(window_.size());
  for (std::size_t i = 0; i < window_.size(); ++i) {
    YawPitchFromGazeDirection(window_[i].direction, &yaw[i], &pitch[i]);
    if (i > 0) yaw[i] = yaw[0] + std::remainder(yaw[i] - yaw[0], 2 * kPi);  // unwrap around +-180
    wsum += window_[i].confidence;
  }
  for (std::size_t i = 0; i < window_.size(); ++i) {
    const double w = window_[i].confidence / wsum;
    my += w * yaw[i];
    mp += w * pitch[i];
  }
  double vy = 0, vp = 0;
  for (std::size_t i = 0; i < window_.size(); ++i) {
    const double w = window_[i].confidence / wsum;
    vy += w * (yaw[i] - my) * (yaw[i] - my);
    vp += w * (pitch[i] - mp) * (pitch[i] - mp);
  }
  status_.sigma_yaw_deg = RadToDeg(std::sqrt(vy));
  status_.sigma_pitch_deg = RadToDeg(std::sqrt(vp));
  status_.samples = window_.size();
  const double span = window_.empty() ? 0.0 : window_.back().t_s - window_.front().t_s;
  status_.span_s = span;
  status_.full = window_.size() >= 2 && span >= options_.min_coverage * options_.window_s;
  status_.steady = status_.full && status_.sigma_yaw_deg <= options_.yaw_threshold_deg &&
                   status_.sigma_pitch_deg <= options_.pitch_threshold_deg;
}

std::optional<GazeLine> SteadyGazeDetector::MeanLine() const {
  if (window_.empty()) return std::nullopt;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(), direction = Eigen::Vector3d::Zero();
  double wsum = 0;
  for (const auto& s : window_) {
    origin += s.confidence * s.origin_m;
    direction += s.confidence * s.direction;
    wsum += s.confidence;
  }
  return GazeLine{origin / wsum, direction.normalized()};
}

}  // namespace ag
