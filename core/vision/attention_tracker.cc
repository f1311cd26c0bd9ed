#include "core/vision/attention_tracker.h"

#include <cmath>

#include "core/util/check.h"

namespace ag {

bool AttentionOptions::Check() const {
  return flow.Check() && filter.Check() && std::isfinite(k_v) && v_min_px >= 0;
}

AttentionTracker::AttentionTracker(int width, int height, SkinChart chart,
                                   const AttentionOptions& options)
    : width_(width), height_(height), chart_(std::move(chart)), options_(options),
      filter_(width, height, options.filter) {
  THROW_CHECK_MSG(options_.Check(), "invalid attention options");
}

void AttentionTracker::Reset() {
  previous_.release();
  filter_.Reset();
}

AttentionEstimate AttentionTracker::Process(const cv::Mat& frame,
                                            const std::optional<CameraMotion>& motion) {
  THROW_CHECK_MSG(frame.cols == width_ && frame.rows == height_ && frame.type() == CV_8UC3,
                  "attention: expected a " << width_ << "x" << height_ << " BGR frame, got "
                                           << frame.cols << "x" << frame.rows);
  const double scale = width_ / 320.0;
  if (previous_.empty()) {
    // No motion yet: a zero-confidence field on the grid.
    flow_ = ComputeBayesianFlow(frame, frame, options_.flow);
    for (FlowPatch& p : flow_.patches) p.p_m = 0.0;
  } else {
    flow_ = ComputeBayesianFlow(previous_, frame, options_.flow);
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
  return filter_.Update(flow_, skin_grid_);
}

}  // namespace ag
