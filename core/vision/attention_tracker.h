// One camera's attention pipeline (active-gaze paper section 3, per camera): Bayesian optical flow
// between consecutive frames, ego-motion compensation from the camera's angular velocity (when
// the head moves), skin probability from the chrominance chart on the same grid, and the particle
// filter that fuses them. Feed frames in order; not thread-safe (one per camera).
#pragma once

#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/geometry/camera_model.h"
#include "core/vision/attention_filter.h"
#include "core/vision/optical_flow.h"
#include "core/vision/skin_colour.h"

namespace ag {

struct AttentionOptions {
  FlowOptions flow;
  AttentionFilterOptions filter;
  double k_v = 1.0;        // ego-motion gain (section 3.1.1; 1 = no delay to make up for)
  double v_min_px = 0.5;   // object flow below this (px/frame at 320 px; scaled) is background
  bool compensate_ego_motion = true;
  bool Check() const;
};

// How the camera moved during the frame interval (for ego-motion compensation).
struct CameraMotion {
  CameraIntrinsics intrinsics;
  Eigen::Vector3d omega_camera = Eigen::Vector3d::Zero();  // rad/s, optical frame
  double dt_s = 1.0 / 30;
};

class AttentionTracker {
 public:
  AttentionTracker(int width, int height, SkinChart chart, const AttentionOptions& options = {});

  // One frame (BGR 8-bit, the size given at construction). Throws CheckError on a wrong size.
  AttentionEstimate Process(const cv::Mat& frame_bgr,
                            const std::optional<CameraMotion>& motion = std::nullopt);

  const FlowField& Flow() const { return flow_; }
  const cv::Mat& SkinGrid() const { return skin_grid_; }
  const AttentionFilter& Filter() const { return filter_; }
  SkinChart& Chart() { return chart_; }
  void Reset();

 private:
  int width_, height_;
  SkinChart chart_;
  AttentionOptions options_;
  AttentionFilter filter_;
  cv::Mat previous_;
  FlowField flow_;
  cv::Mat skin_grid_;
};

}  // namespace ag
