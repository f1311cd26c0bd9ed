#include "core/vision/attention_tracker.h"

#include <cmath>

#include "core/util/check.h"

namespace ag {

bool AttentionOptions::Check() const {
  return flow.Check() && filter.Check() && std::isfinite(k_v) && v_min_px >= 0 &&
         std::isfinite(forward_backward_px) && forward_backward_px >= 0;
}

AttentionTracker::AttentionTracker(int width, int height, SkinChart chart,
                                   const AttentionOptions& options)
    : width_(width),
      height_(height),
      chart_(std::move(chart)),
      options_(options),
      filter_(width, height, options.filter) {
  THROW_CHECK_MSG(options_.Check(), "invalid attention options");
}

void AttentionTracker::Reset() {
  previous_.release();
  filter_.Reset();
}

AttentionEstimate AttentionTracker::Process(const cv::Mat& frame,
                                            const std::optional<CameraMotion>& motion,
                                            const std::optional<Eigen::Vector2d>& focus_px) {
  THROW_CHECK_MSG(frame.cols == width_ && frame.rows == height_ && frame.type() == CV_8UC3,
                  "attention: expected a " << width_ << "x" << height_ << " BGR frame, got "
                                           << frame.cols << "x" << frame.rows);
  const double scale = width_ / 320.0;
  if (previous_.empty()) {
    // No motion yet: a zero-confidence field on the grid.
    flow_ = ComputeBayesianFlow(frame, frame, options_.flow);
    for (FlowPatch& p : flow_.patches) p.p_m = 0.0;
    motion_ = flow_;
  } else {
    // The image flow from the previous frame moves the particles (eq 9: where the pixel under a
    // particle goes, the head's own motion included).
    motion_ = ComputeBayesianFlow(previous_, frame, options_.flow);
    if (options_.forward_backward_px > 0) {
      // The evidence lives on the new frame's grid, with the skin: the flow back to the previous
      // frame, turned round, and kept where the forward flow agrees with it.
      flow_ = ComputeBayesianFlow(frame, previous_, options_.flow);
      const double tolerance = options_.forward_backward_px * scale;
      for (FlowPatch& p : flow_.patches) {
        p.flow_px = -p.flow_px;
        const Eigen::Vector2d came_from = p.centre_px - p.flow_px;
        const FlowPatch& f = motion_.Nearest(came_from.x(), came_from.y());
        if ((f.flow_px - p.flow_px).norm() > tolerance) p.p_m = 0.0;
      }
    } else {
      flow_ = motion_;
    }
    if (motion && options_.compensate_ego_motion) {
      CompensateEgoMotion(motion->intrinsics, motion->omega_camera, motion->dt_s, options_.k_v,
                          options_.v_min_px * scale, &flow_);
    } else {
      CompensateEgoMotion(CameraIntrinsics(), Eigen::Vector3d::Zero(), 1.0, 0.0,
                          options_.v_min_px * scale, &flow_);  // only the v_min gate
    }
  }
  skin_grid_ = chart_.ProbabilityGrid(frame, flow_.spacing_px, flow_.cols, flow_.rows);
  previous_ = frame.clone();
  filter_.SetFocus(focus_px);
  return filter_.Update(motion_, flow_, skin_grid_);
}

}  // namespace ag
