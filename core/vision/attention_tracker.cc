#include "core/vision/attention_tracker.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

#include "core/util/check.h"

namespace ag {

bool AttentionOptions::Check() const {
  return flow.Check() && filter.Check() && std::isfinite(k_v) && v_min_px >= 0 &&
         std::isfinite(forward_backward_px) && forward_backward_px >= 0 &&
         std::isfinite(background_skin_frames) && background_skin_frames >= 0 &&
         background_skin_min >= 0 && background_skin_min <= 1;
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
  previous_skin_.release();
  has_flow_ = false;
  background_skin_.release();
  background_frames_.release();
  filter_.Reset();
}

// The skin evidence of each cell from the pixels that moved with the cell's flow: a pixel counts
// as skin if it is skin now and was skin where the flow says it came from. On the outline of a
// moving object in front of a skin-coloured surface the cell takes the object's flow, and the
// surface pixels in it came from where the object was: no skin. A moving hand is skin in both.
void AttentionTracker::MotionConsistentSkin(const cv::Mat& skin_map) {
  skin_grid_.create(flow_.rows, flow_.cols, CV_32F);
  const double s = flow_.spacing_px;
  for (int r = 0; r < flow_.rows; ++r)
    for (int c = 0; c < flow_.cols; ++c) {
      const Eigen::Vector2d v = flow_.At(c, r).flow_px;  // the image flow, before compensation
      const int x0 = static_cast<int>(c * s), x1 = std::min(width_, static_cast<int>((c + 1) * s));
      const int y0 = static_cast<int>(r * s), y1 = std::min(height_, static_cast<int>((r + 1) * s));
      double sum = 0;
      int n = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const int px = std::clamp(static_cast<int>(std::lround(x - v.x())), 0, width_ - 1);
          const int py = std::clamp(static_cast<int>(std::lround(y - v.y())), 0, height_ - 1);
          sum += std::min(skin_map.at<float>(y, x), previous_skin_.at<float>(py, px));
          ++n;
        }
      skin_grid_.at<float>(r, c) = n > 0 ? static_cast<float>(sum / n) : 0.0f;
    }
}

void AttentionTracker::SetStillBackground(bool still) {
  if (!still) {
    background_skin_.release();
    background_frames_.release();
  }
  still_background_ = still;
}

// Each cell with no motion evidence on a real flow adds its skin to the cell's running mean (1/n
// for the first frames, then 1/background_skin_frames); where that mean is clearly skin
// (background_skin_min and above), the cell's skin is what exceeds it. A moving object's cells keep
// the background they had before it came; a cell not yet seen still (under something that moved
// from the first frame on) has no skin to give.
void AttentionTracker::SubtractStillSkin() {
  if (background_skin_.size() != skin_grid_.size()) {
    background_skin_ = cv::Mat::zeros(skin_grid_.size(), CV_32F);
    background_frames_ = cv::Mat::zeros(skin_grid_.size(), CV_32F);
  }
  const float window = static_cast<float>(options_.background_skin_frames);
  const float strong = static_cast<float>(options_.background_skin_min);
  for (int r = 0; r < skin_grid_.rows; ++r)
    for (int c = 0; c < skin_grid_.cols; ++c) {
      float& b = background_skin_.at<float>(r, c);
      float& n = background_frames_.at<float>(r, c);
      const float s = skin_grid_.at<float>(r, c);
      if (has_flow_ && !(flow_.At(c, r).p_m > 0)) {
        n += 1.0f;
        b += (s - b) / std::min(n, window);
      }
      skin_grid_.at<float>(r, c) = n > 0 ? (b >= strong ? std::max(0.0f, s - b) : s) : 0.0f;
    }
}

std::optional<TargetFlow> AttentionTracker::FlowAt(const Eigen::Vector2d& centre, double radius,
                                                   double min_support) const {
  if (!has_flow_ || skin_grid_.rows != flow_.rows || skin_grid_.cols != flow_.cols ||
      !centre.allFinite() || !(radius > 0))
    return std::nullopt;
  const double outlier_px = 1.0 * width_ / 320.0;
  std::optional<Eigen::Vector2d> first;
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
    Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
    double support = 0;
    const double s = flow_.spacing_px, reach = 3 * radius;
    const int c0 = std::max(0, static_cast<int>((centre.x() - reach) / s) - 1);
    const int c1 = std::min(flow_.cols, static_cast<int>((centre.x() + reach) / s) + 2);
    const int r0 = std::max(0, static_cast<int>((centre.y() - reach) / s) - 1);
    const int r1 = std::min(flow_.rows, static_cast<int>((centre.y() + reach) / s) + 2);
    for (int r = r0; r < r1; ++r)
      for (int c = c0; c < c1; ++c) {
        const FlowPatch& p = flow_.At(c, r);
        const double d2 = (p.centre_px - centre).squaredNorm();
        if (d2 > reach * reach) continue;
        const double skin = skin_grid_.at<float>(r, c);
        if (!(skin >= 0.5)) continue;  // more likely skin than not (grey is 0.2 in the chart)
        const double w = skin * std::exp(-0.5 * d2 / (radius * radius));
        if (!(w > 0.05) || !p.flow_px.allFinite() || !p.covariance.allFinite()) continue;
        if (first && (p.flow_px - *first).norm() > outlier_px) continue;
        const Eigen::Matrix2d cell = w * p.covariance.inverse();
        if (!cell.allFinite()) continue;
        information += cell;
        weighted += cell * p.flow_px;
        support += w;
      }
    if (support < min_support || std::abs(information.determinant()) < 1e-12) return std::nullopt;
    TargetFlow out;
    out.covariance = information.inverse();
    out.flow_px = out.covariance * weighted;
    out.support = support;
    if (pass == 1) return out;
    first = out.flow_px;
  }
  return std::nullopt;
}

AttentionEstimate AttentionTracker::Process(const cv::Mat& frame,
                                            const std::optional<CameraMotion>& motion,
                                            const std::optional<Eigen::Vector2d>& focus_px) {
  THROW_CHECK_MSG(frame.cols == width_ && frame.rows == height_ && frame.type() == CV_8UC3,
                  "attention: expected a " << width_ << "x" << height_ << " BGR frame, got "
                                           << frame.cols << "x" << frame.rows);
  const double scale = width_ / 320.0;
  const cv::Mat skin_map = chart_.ProbabilityMap(frame);
  if (previous_.empty()) {
    // No motion yet: a zero-confidence field on the grid.
    flow_ = ComputeBayesianFlow(frame, frame, options_.flow);
    for (FlowPatch& p : flow_.patches) p.p_m = 0.0;
    motion_ = flow_;
    has_flow_ = false;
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
    if (options_.motion_consistent_skin) MotionConsistentSkin(skin_map);
    has_flow_ = true;
    if (motion && options_.compensate_ego_motion) {
      CompensateEgoMotion(motion->intrinsics, motion->omega_camera, motion->dt_s, options_.k_v,
                          options_.v_min_px * scale, &flow_);
    } else {
      CompensateEgoMotion(CameraIntrinsics(), Eigen::Vector3d::Zero(), 1.0, 0.0,
                          options_.v_min_px * scale, &flow_);  // only the v_min gate
    }
  }
  if (!options_.motion_consistent_skin || previous_skin_.empty()) {
    cv::resize(skin_map, skin_grid_, cv::Size(flow_.cols, flow_.rows), 0, 0, cv::INTER_AREA);
  }
  if (still_background_ && options_.background_skin_frames > 0) SubtractStillSkin();
  previous_ = frame.clone();
  // Where the pixels came from, with 2 px of slack for the flow's error (a max filter).
  cv::dilate(skin_map, previous_skin_, cv::Mat::ones(5, 5, CV_8U));
  filter_.SetFocus(focus_px);
  return filter_.Update(motion_, flow_, skin_grid_);
}

}  // namespace ag
