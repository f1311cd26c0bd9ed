#include "core/estimation/gaze_smoother.h"

#include <cmath>

namespace ag {

const char* GazeSmoothingName(GazeSmoothing s) {
  switch (s) {
    case GazeSmoothing::kNone:
      return "none";
    case GazeSmoothing::kMovingAverage5x2:
      return "moving_average_5x2";
    case GazeSmoothing::kOneEuro:
      return "one_euro";
  }
  return "?";
}

GazeSmoother::GazeSmoother(const GazeSmootherOptions& options) : options_(options) {}

void GazeSmoother::Reset() {
  raw_.clear();
  first_.clear();
  last_.reset();
  velocity_.setZero();
}

namespace {

GazeSample Mean(const std::deque<GazeSample>& window, const GazeSample& latest) {
  GazeSample out = latest;
  Eigen::Vector3d d = Eigen::Vector3d::Zero(), o = Eigen::Vector3d::Zero();
  double c = 0;
  for (const GazeSample& s : window) {
    d += s.direction;
    o += s.origin_m;
    c += s.confidence;
  }
  out.direction = d.normalized();
  out.origin_m = o / static_cast<double>(window.size());
  out.confidence = c / static_cast<double>(window.size());
  return out;
}

double Alpha(double cutoff_hz, double dt) {
  const double tau = 1.0 / (2 * M_PI * cutoff_hz);
  return 1.0 / (1.0 + tau / dt);
}

}  // namespace

GazeSample GazeSmoother::Add(const GazeSample& s) {
  switch (options_.method) {
    case GazeSmoothing::kNone:
      return s;
    case GazeSmoothing::kMovingAverage5x2: {
      raw_.push_back(s);
      if (raw_.size() > 5) raw_.pop_front();
      first_.push_back(Mean(raw_, s));
      if (first_.size() > 5) first_.pop_front();
      return Mean(first_, s);
    }
    case GazeSmoothing::kOneEuro: {
      if (!last_ || !(s.t_s > last_->t_s)) {
        last_ = s;
        velocity_.setZero();
        return s;
      }
      const double dt = s.t_s - last_->t_s;
      const Eigen::Vector3d raw_velocity = (s.direction - last_->direction) / dt;
      velocity_ += Alpha(options_.derivative_cutoff_hz, dt) * (raw_velocity - velocity_);
      const double cutoff = options_.min_cutoff_hz + options_.beta * velocity_.norm();
      const double a = Alpha(cutoff, dt);
      GazeSample out = s;
      out.direction = (last_->direction + a * (s.direction - last_->direction)).normalized();
      out.origin_m = last_->origin_m + a * (s.origin_m - last_->origin_m);
      last_ = out;
      return out;
    }
  }
  return s;
}

}  // namespace ag
