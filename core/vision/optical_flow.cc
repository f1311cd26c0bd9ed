#include "core/vision/optical_flow.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include "core/geometry/ego_motion.h"
#include "core/util/check.h"

namespace ag {

bool FlowOptions::Check() const {
  return patch_px >= 1.0 && window_sigma_px > 0.3 && pyramid_levels >= 1 && pyramid_levels <= 6 &&
         finest_level >= 0 && finest_level < pyramid_levels && noise_sigma > 0 &&
         prior_sigma_px > 0 && full_information > 0;
}

const FlowPatch& FlowField::Nearest(double x, double y) const {
  const int c = std::clamp(static_cast<int>(std::floor(x / spacing_px)), 0, cols - 1);
  const int r = std::clamp(static_cast<int>(std::floor(y / spacing_px)), 0, rows - 1);
  return At(c, r);
}

namespace {

cv::Mat ToGreyFloat(const cv::Mat& image) {
  cv::Mat grey, out;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = image;
  }
  grey.convertTo(out, CV_32F);
  return out;
}

// The windowed sums of one level: A = sum_w g g^T, b = sum_w g I_t (per pixel, Gaussian window).
struct Sums {
  cv::Mat xx, xy, yy, xt, yt;
};

Sums WindowedSums(const cv::Mat& prev, const cv::Mat& warped, double sigma) {
  cv::Mat mean = 0.5f * (prev + warped);
  cv::Mat ix, iy;
  cv::Sobel(mean, ix, CV_32F, 1, 0, 3, 1.0 / 8.0);  // grey levels per px
  cv::Sobel(mean, iy, CV_32F, 0, 1, 3, 1.0 / 8.0);
  const cv::Mat it = warped - prev;
  Sums s;
  const cv::Size k(0, 0);
  cv::GaussianBlur(ix.mul(ix), s.xx, k, sigma);
  cv::GaussianBlur(ix.mul(iy), s.xy, k, sigma);
  cv::GaussianBlur(iy.mul(iy), s.yy, k, sigma);
  cv::GaussianBlur(ix.mul(it), s.xt, k, sigma);
  cv::GaussianBlur(iy.mul(it), s.yt, k, sigma);
  return s;
}

cv::Mat Warp(const cv::Mat& image, const cv::Mat& u, const cv::Mat& v) {
  cv::Mat map_x(image.size(), CV_32F), map_y(image.size(), CV_32F);
  for (int y = 0; y < image.rows; ++y) {
    const float* pu = u.ptr<float>(y);
    const float* pv = v.ptr<float>(y);
    float* mx = map_x.ptr<float>(y);
    float* my = map_y.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x) {
      mx[x] = x + pu[x];
      my[x] = y + pv[x];
    }
  }
  cv::Mat out;
  cv::remap(image, out, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

}  // namespace

FlowField ComputeBayesianFlow(const cv::Mat& previous, const cv::Mat& next,
                              const FlowOptions& options) {
  THROW_CHECK_MSG(options.Check(), "invalid flow options");
  THROW_CHECK_MSG(!previous.empty() && previous.size() == next.size() &&
                      previous.type() == next.type() && previous.depth() == CV_8U,
                  "flow needs two 8-bit images of the same size and type");
  const double scale = previous.cols / 320.0;
  const double inv_noise2 = 1.0 / (options.noise_sigma * options.noise_sigma);
  // Pyramids (level 0 = full resolution).
  std::vector<cv::Mat> p0{ToGreyFloat(previous)}, p1{ToGreyFloat(next)};
  for (int l = 1; l < options.pyramid_levels; ++l) {
    if (p0.back().cols < 16 || p0.back().rows < 16) break;
    cv::Mat a, b;
    cv::pyrDown(p0.back(), a);
    cv::pyrDown(p1.back(), b);
    p0.push_back(a);
    p1.push_back(b);
  }
  cv::Mat u, v;  // flow at the current level, px of that level
  Sums last;
  double last_prior = 0.0;
  cv::Mat change_unexplained_zero, change_unexplained_flow;
  const int finest = std::min(options.finest_level, static_cast<int>(p0.size()) - 1);
  for (int l = static_cast<int>(p0.size()) - 1; l >= finest; --l) {
    const cv::Mat& a = p0[l];
    if (u.empty()) {
      u = cv::Mat::zeros(a.size(), CV_32F);
      v = cv::Mat::zeros(a.size(), CV_32F);
    } else {
      cv::resize(u, u, a.size(), 0, 0, cv::INTER_LINEAR);
      cv::resize(v, v, a.size(), 0, 0, cv::INTER_LINEAR);
      u *= 2.0;
      v *= 2.0;
    }
    const double sigma_w = options.window_sigma_px * scale;  // the same window at every level
    // The prior is a weak regulariser at every level (the same px of that level), so the coarse
    // levels can find large motions; at level 0 it is the prior of the covariance.
    const double prior_px = options.prior_sigma_px * scale;
    const double inv_prior2 = 1.0 / (prior_px * prior_px);
    const int iterations = 2;
    for (int it = 0; it < iterations; ++it) {
      const Sums s = WindowedSums(a, Warp(p1[l], u, v), sigma_w);
      for (int y = 0; y < a.rows; ++y) {
        const float *xx = s.xx.ptr<float>(y), *xy = s.xy.ptr<float>(y), *yy = s.yy.ptr<float>(y);
        const float *xt = s.xt.ptr<float>(y), *yt = s.yt.ptr<float>(y);
        float *pu = u.ptr<float>(y), *pv = v.ptr<float>(y);
        for (int x = 0; x < a.cols; ++x) {
          // The prior pulls the total velocity (u + du) toward zero.
          const double a11 = xx[x] * inv_noise2 + inv_prior2, a12 = xy[x] * inv_noise2;
          const double a22 = yy[x] * inv_noise2 + inv_prior2;
          const double b1 = xt[x] * inv_noise2 + inv_prior2 * pu[x];
          const double b2 = yt[x] * inv_noise2 + inv_prior2 * pv[x];
          const double det = a11 * a22 - a12 * a12;
          pu[x] += static_cast<float>(-(a22 * b1 - a12 * b2) / det);
          pv[x] += static_cast<float>(-(a11 * b2 - a12 * b1) / det);
        }
      }
      if (l == finest && it == iterations - 1) {
        const cv::Mat warped = Warp(p1[l], u, v);
        last = WindowedSums(a, warped, sigma_w);
        last_prior = inv_prior2;
        // How much of the frame-to-frame change the flow explains: windowed mean squared
        // differences without and with the warp. A static patch next to a moving one inherits
        // the motion from the coarse levels, but its image did not change: no motion evidence.
        const cv::Mat d0 = p1[l] - a, d1 = warped - a;
        cv::GaussianBlur(d0.mul(d0), change_unexplained_zero, cv::Size(0, 0), sigma_w);
        cv::GaussianBlur(d1.mul(d1), change_unexplained_flow, cv::Size(0, 0), sigma_w);
      }
    }
  }
  // Sample the grid at the patch centres.
  FlowField field;
  field.spacing_px = options.patch_px * scale;
  field.cols = std::max(1, static_cast<int>(std::lround(previous.cols / field.spacing_px)));
  field.rows = std::max(1, static_cast<int>(std::lround(previous.rows / field.spacing_px)));
  field.patches.resize(static_cast<std::size_t>(field.cols) * field.rows);
  const double full = options.full_information / (scale * scale);
  // The finest level solved is 2^finest px per full-resolution px: flows scale up by that factor,
  // information (1/px^2) down by its square.
  const double level_px = std::ldexp(1.0, finest);
  const double info_scale = 1.0 / (level_px * level_px);
  for (int r = 0; r < field.rows; ++r) {
    for (int c = 0; c < field.cols; ++c) {
      FlowPatch& p = field.At(c, r);
      p.centre_px = Eigen::Vector2d((c + 0.5) * field.spacing_px, (r + 0.5) * field.spacing_px);
      const int x = std::clamp(static_cast<int>(p.centre_px.x() / level_px), 0, u.cols - 1);
      const int y = std::clamp(static_cast<int>(p.centre_px.y() / level_px), 0, u.rows - 1);
      p.flow_px = level_px * Eigen::Vector2d(u.at<float>(y, x), v.at<float>(y, x));
      Eigen::Matrix2d info;
      info << last.xx.at<float>(y, x) * inv_noise2, last.xy.at<float>(y, x) * inv_noise2,
          last.xy.at<float>(y, x) * inv_noise2, last.yy.at<float>(y, x) * inv_noise2;
      const Eigen::Matrix2d posterior_info =
          info_scale * (info + last_prior * Eigen::Matrix2d::Identity());
      p.covariance = posterior_info.inverse();
      // lambda_min of Lambda_v^-1 less the prior's part: what the image itself says.
      const double lambda_min =
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(posterior_info).eigenvalues()(0) -
          info_scale * last_prior;
      p.p_m = std::clamp(lambda_min / full, 0.0, 1.0);
      if (options.require_explained_change) {
        // Evidence from 1 to 2 sigma_n^2 of explained squared change (mean over the window).
        const double explained =
            change_unexplained_zero.at<float>(y, x) - change_unexplained_flow.at<float>(y, x);
        p.p_m *= std::clamp(explained * inv_noise2 - 1.0, 0.0, 1.0);
      }
      // Near the border the window reaches past the image (replicated pixels): no evidence there.
      const double margin = 2.0 * options.window_sigma_px * scale;
      if (p.centre_px.x() < margin || p.centre_px.y() < margin ||
          p.centre_px.x() > previous.cols - margin || p.centre_px.y() > previous.rows - margin)
        p.p_m = 0.0;
      if (!p.flow_px.allFinite()) {
        p.flow_px.setZero();
        p.p_m = 0.0;
      }
    }
  }
  return field;
}

void CompensateEgoMotion(const CameraIntrinsics& intrinsics, const Eigen::Vector3d& omega_camera,
                         double frame_dt_s, double k_v, double v_min_px, FlowField* field) {
  THROW_CHECK_MSG(field != nullptr && frame_dt_s > 0 && std::isfinite(k_v) && v_min_px >= 0,
                  "invalid ego-motion compensation arguments");
  for (FlowPatch& p : field->patches) {
    Eigen::Vector2d vs = Eigen::Vector2d::Zero();
    if (omega_camera.allFinite() && omega_camera.squaredNorm() > 0) {
      vs = RotationalImageFlow(intrinsics, p.centre_px, omega_camera) * frame_dt_s;
      if (!vs.allFinite()) vs.setZero();
    }
    p.flow_px -= k_v * vs;
    if (p.flow_px.norm() < v_min_px) p.p_m = 0.0;
    // Where the head's turn brings new scene into view, a patch has no match in the previous frame:
    // its flow is noise however textured the image is. Drop the strip the rotation uncovers.
    const double strip = vs.norm() + 2.0;
    if (vs.norm() > 0.1 &&
        (p.centre_px.x() < strip || p.centre_px.y() < strip ||
         p.centre_px.x() > intrinsics.width - strip || p.centre_px.y() > intrinsics.height - strip))
      p.p_m = 0.0;
  }
}

}  // namespace ag
