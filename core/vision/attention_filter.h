// The attention particle filter of the active-gaze paper (section 3.3, eq 9-11): N particles over
// image positions, predicted with the object flow at each particle (constant velocity) plus
// uniform noise w px wide; weighted by motion and skin, pi = (p_m (1 - a_m) + a_m)(p_s (1 - a_s)
// + a_s) (eq 10); p_o = the mean weight, a person is present when p_o > 0.1; the centroid is the
// weighted mean (eq 11). With two people in view the particles split and eq 11's mean falls
// between them, on nobody; so the centroid reported is the weighted mean of the heavier mode (a
// mean shift from the densest cell), and eq 11's mean is kept beside it. Each cycle resamples 90%
// of the particles by weight and re-seeds 10% uniformly over the image, so the filter cannot be
// trapped on a skin-coloured fixture. One filter per camera. Deterministic for a seed; not
// thread-safe.
#pragma once

#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/vision/optical_flow.h"

namespace ag {

struct AttentionFilterOptions {
  int particles = 500;              // N (paper: 500)
  double noise_px = 24.0;           // w: the uniform prediction noise's width, at 320 px; scaled
  double alpha_m = 0.1;             // paper: 0.1
  double alpha_s = 0.1;             // paper: 0.1
  double resample_fraction = 0.9;   // paper: 90% resampled, 10% re-seeded
  double presence_threshold = 0.1;  // p_o above this: a person (paper: 0.1)
  unsigned seed = 1;
  bool Check() const;
};

struct AttentionParticle {
  Eigen::Vector2d position_px = Eigen::Vector2d::Zero();
  double weight = 0.0;  // eq 10, before normalisation
};

struct AttentionEstimate {
  Eigen::Vector2d centroid_px = Eigen::Vector2d::Zero();  // the heavier mode's weighted mean
  Eigen::Vector2d mean_px = Eigen::Vector2d::Zero();      // eq 11 over all particles
  double p_o = 0.0;                                       // mean weight
  bool present = false;
};

class AttentionFilter {
 public:
  AttentionFilter(int width, int height, const AttentionFilterOptions& options = {});

  // One cycle: select, predict with the flow (px per frame, over `frames` frames), weight with
  // p_m (the flow field's) and p_s (a grid of the same shape, CV_32F in [0, 1]).
  AttentionEstimate Update(const FlowField& flow, const cv::Mat& skin_grid, double frames = 1.0) {
    return Update(flow, flow, skin_grid, frames);
  }
  // The same with the two roles apart: `motion` moves the particles (the image flow from the
  // previous frame, anchored there, where the particles are), `evidence` weights them (p_m on the
  // new frame's grid, like skin_grid).
  AttentionEstimate Update(const FlowField& motion, const FlowField& evidence,
                           const cv::Mat& skin_grid, double frames = 1.0);
  // Where a tracker expects the target on the next Update (px), or nullopt: the centroid is then
  // the mode reached from there (mean shift) when particles carry weight near it, rather than the
  // heaviest mode; with two people in view it stays on the one being tracked.
  void SetFocus(const std::optional<Eigen::Vector2d>& focus_px) { focus_ = focus_px; }

  const std::vector<AttentionParticle>& Particles() const { return particles_; }
  const AttentionEstimate& Estimate() const { return estimate_; }
  void Reset();

 private:
  void Select();
  Eigen::Vector2d Mode(double radius_px) const;
  Eigen::Vector2d MeanShift(Eigen::Vector2d centre, double radius_px) const;
  double MassNear(const Eigen::Vector2d& centre, double radius_px) const;

  int width_, height_;
  AttentionFilterOptions options_;
  std::mt19937 rng_;
  std::vector<AttentionParticle> particles_;
  AttentionEstimate estimate_;
  std::optional<Eigen::Vector2d> focus_;
};

}  // namespace ag
