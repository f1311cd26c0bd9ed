// Optical flow with uncertainty, the Bayesian gradient-based method the active-gaze paper uses
// (section 3.1, after Simoncelli): Lucas-Kanade with Gaussian window weights and a zero-mean
// Gaussian prior on the velocity, so each patch gets a mean flow and a 2x2 covariance
//   Lambda_v = (sum_w grad grad^T / sigma_n^2 + I / sigma_p^2)^-1,
//   mu_v     = -Lambda_v sum_w grad I_t / sigma_n^2,
// solved coarse to fine on an image pyramid (people move several pixels per frame). The confidence
// p_m comes from the smallest eigenvalue of Lambda_v^-1 (the information), less the prior's share,
// mapped to [0, 1] by a constant factor, and only where the flow explains the image change. The
// grid is 80x60 patches at 320x240, scaled with the image size. Ego-motion compensation
// (section 3.1.1) subtracts the rotational flow the head's own motion induces. Pure functions;
// thread-safe.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/geometry/camera_model.h"

namespace ag {

struct FlowOptions {
  double patch_px = 4.0;         // grid spacing at 320 px width (80x60 for 320x240); scaled
  double window_sigma_px = 2.0;  // Gaussian LK window at 320 px width; scaled
  int pyramid_levels = 3;        // coarse-to-fine levels (3: flows up to ~10 px/frame)
  // The finest level solved (0: full resolution). 1 stops at half resolution: about 4x faster,
  // the flow to about half a pixel; flows and covariances are still in full-resolution px.
  int finest_level = 0;
  double noise_sigma = 4.0;     // sigma_n: temporal-derivative noise, grey levels
  double prior_sigma_px = 8.0;  // sigma_p: prior velocity std dev, px/frame (at 320 px)
  // lambda_min (1/px^2) of the likelihood that maps to p_m = 1: the flow known to 1 px (std dev)
  // in its worst direction; p_m falls with the square of that uncertainty.
  double full_information = 1.0;
  // p_m only where the flow explains the change between the frames (the windowed squared
  // difference falls by more than sigma_n^2 when warped): coarse-to-fine spreads a moving
  // object's flow onto static neighbours, which then look like motion (e.g. a wooden table
  // beside a swinging ball would give motion and skin together).
  bool require_explained_change = true;
  bool Check() const;
};

struct FlowPatch {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d flow_px = Eigen::Vector2d::Zero();         // mean, px per frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  // px^2
  double p_m = 0.0;                                          // confidence in [0, 1]
};

// The flow on the patch grid, row-major.
struct FlowField {
  int cols = 0, rows = 0;
  double spacing_px = 4.0;
  std::vector<FlowPatch> patches;

  const FlowPatch& At(int col, int row) const { return patches[row * cols + col]; }
  FlowPatch& At(int col, int row) { return patches[row * cols + col]; }
  // The patch whose cell contains the pixel (clamped to the grid).
  const FlowPatch& Nearest(double x_px, double y_px) const;
};

// Flow from `previous` to `next` (same size; BGR or grey, 8-bit). Throws CheckError on a size or
// type mismatch.
FlowField ComputeBayesianFlow(const cv::Mat& previous, const cv::Mat& next,
                              const FlowOptions& options = {});

// Section 3.1.1: v_o = v - k_v * v_s with v_s the rotational flow (px/frame, over frame_dt_s) of a
// camera turning at omega_camera (rad/s, optical frame); |v_o| < v_min_px -> p_m = 0. The flow
// becomes the object flow.
void CompensateEgoMotion(const CameraIntrinsics& intrinsics, const Eigen::Vector3d& omega_camera,
                         double frame_dt_s, double k_v, double v_min_px, FlowField* field);

}  // namespace ag
