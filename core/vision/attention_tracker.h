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
  // Full resolution by default. finest_level = 1 (half resolution) is about 6x faster (measured
  // 51 -> 8 ms per camera frame at 320x240, two flows each) and loses small movers such as a
  // waving hand (docs/attention.md).
  FlowOptions flow;
  AttentionFilterOptions filter;
  double k_v = 1.0;       // ego-motion gain (section 3.1.1; 1 = no delay to make up for)
  double v_min_px = 0.5;  // object flow below this (px/frame at 320 px; scaled) is background
  bool compensate_ego_motion = true;
  // Forward-backward check: the flow back from the new frame, read where a patch's flow lands,
  // must return it within this many px (at 320 px; scaled); 0 turns it off. At an occluding edge
  // (the background a moving object uncovers or covers) the two disagree: without the check that
  // background borrows the object's motion and, if skin-coloured, looks like a person.
  double forward_backward_px = 1.0;
  // Skin evidence from the pixels that moved with each cell's flow (skin now and where they came
  // from), not from whatever lies in the cell: see AttentionTracker::MotionConsistentSkin.
  bool motion_consistent_skin = true;
  // While the camera is still and nothing is tracked (AttentionTracker::SetStillBackground), the
  // skin that stands still is learnt per cell (a running mean over about this many still frames;
  // 0 turns it off) and subtracted: a skin-coloured table is background, the hand waved in front
  // of it is not. With a moving head the grid does not hold the scene still, so the model is
  // dropped.
  double background_skin_frames = 60.0;
  // Only a background that is clearly skin (mean p_s at least this: a wooden table, a poster) is
  // subtracted; a weaker one (a beige floor) stays, or it takes the people's skin with it (vtest:
  // presence 43.9% subtracting all, 78.5% at 0.7, 82.9% without).
  double background_skin_min = 0.7;
  bool Check() const;
};

// How the camera moved during the frame interval (for ego-motion compensation).
struct CameraMotion {
  CameraIntrinsics intrinsics;
  Eigen::Vector3d omega_camera = Eigen::Vector3d::Zero();  // rad/s, optical frame
  double dt_s = 1.0 / 30;
};

// The image motion of a tracked target (the object flow, ego-motion removed) around a point.
struct TargetFlow {
  Eigen::Vector2d flow_px = Eigen::Vector2d::Zero();         // px per frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  // of the mean, px^2
  double support = 0.0;  // the cells' skin weight that went into it (cells)
};

class AttentionTracker {
 public:
  AttentionTracker(int width, int height, SkinChart chart, const AttentionOptions& options = {});

  // One frame (BGR 8-bit, the size given at construction). Throws CheckError on a wrong size.
  // `focus_px`: where a tracker expects the target (AttentionFilter::SetFocus).
  AttentionEstimate Process(const cv::Mat& frame_bgr,
                            const std::optional<CameraMotion>& motion = std::nullopt,
                            const std::optional<Eigen::Vector2d>& focus_px = std::nullopt);

  // The object flow on the new frame's grid (ego-motion removed; p_m is the motion evidence).
  const FlowField& Flow() const { return flow_; }
  // The target's own image motion on the last frame: the information-weighted mean of the object
  // flow over the skin cells (p_s >= 0.5) near `centre_px` (Gaussian falloff of sigma
  // `radius_px`, to 3 sigma), after dropping cells more than 1 px (at 320 px; scaled) off a first
  // mean. Still skin gives zero flow, which the motion evidence (p_m, gated by v_min) cannot say:
  // this is how a tracker learns at once that a walker stopped, or how fast one started. nullopt
  // without a flow yet or with less than `min_support` cells of skin.
  std::optional<TargetFlow> FlowAt(const Eigen::Vector2d& centre_px, double radius_px,
                                   double min_support = 3.0) const;
  const cv::Mat& SkinGrid() const { return skin_grid_; }
  const AttentionFilter& Filter() const { return filter_; }
  SkinChart& Chart() { return chart_; }
  // Whether the camera stands still with nothing tracked, from the next frame on: the still-skin
  // background is learnt and subtracted (AttentionOptions::background_skin_frames); false drops it.
  void SetStillBackground(bool still);
  void Reset();

 private:
  int width_, height_;
  SkinChart chart_;
  AttentionOptions options_;
  AttentionFilter filter_;
  void MotionConsistentSkin(const cv::Mat& skin_map);
  void SubtractStillSkin();

  cv::Mat previous_, previous_skin_;
  FlowField flow_, motion_;
  cv::Mat skin_grid_;
  bool has_flow_ = false;  // flow_ is a real flow between two frames
  bool still_background_ = false;
  cv::Mat background_skin_, background_frames_;  // per cell (CV_32F): still skin, frames seen
};

}  // namespace ag
