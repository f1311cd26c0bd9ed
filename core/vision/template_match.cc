#include "core/vision/template_match.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

namespace ag {

namespace {

// Windows wider than this (px) are searched coarse to fine.
constexpr int kCoarseAbove = 4;

}  // namespace

double ParabolaPeak(double a, double b, double c) {
  const double denom = a - 2 * b + c;
  if (!(denom < 0)) return 0.0;
  return std::clamp(0.5 * (a - c) / denom, -0.5, 0.5);
}

namespace {

// Masked TM_CCOEFF_NORMED computed directly: for the tracker's small windows (tens of positions,
// a few hundred template pixels) this is several times faster than OpenCV's masked path, which
// runs several full DFT correlations.
cv::Mat MaskedCorrelationDirect(const cv::Mat& image, const cv::Mat& templ, const cv::Mat& mask) {
  const int tw = templ.cols, th = templ.rows;
  const int rw = image.cols - tw + 1, rh = image.rows - th + 1;
  cv::Mat response(rh, rw, CV_32F, cv::Scalar(-2.0f));
  std::vector<float> t(static_cast<std::size_t>(tw) * th), m(t.size());
  double n = 0, sum_t = 0;
  for (int y = 0; y < th; ++y)
    for (int x = 0; x < tw; ++x) {
      const bool on = mask.at<std::uint8_t>(y, x) != 0;
      m[y * tw + x] = on ? 1.0f : 0.0f;
      if (on) {
        n += 1;
        sum_t += templ.at<std::uint8_t>(y, x);
      }
    }
  if (n < 4) return response;
  const double mean_t = sum_t / n;
  double tt = 0;
  for (int i = 0; i < tw * th; ++i) {
    const int y = i / tw, x = i % tw;
    t[i] = m[i] > 0 ? static_cast<float>(templ.at<std::uint8_t>(y, x) - mean_t) : 0.0f;
    tt += static_cast<double>(t[i]) * t[i];
  }
  if (tt <= 1e-6) return response;
  for (int oy = 0; oy < rh; ++oy) {
    float* out = response.ptr<float>(oy);
    for (int ox = 0; ox < rw; ++ox) {
      float s_i = 0, s_ii = 0, s_it = 0;
      for (int y = 0; y < th; ++y) {
        const std::uint8_t* row = image.ptr<std::uint8_t>(oy + y) + ox;
        const float* mr = &m[y * tw];
        const float* tr = &t[y * tw];
        for (int x = 0; x < tw; ++x) {
          const float v = row[x];
          s_i += mr[x] * v;
          s_ii += mr[x] * v * v;
          s_it += tr[x] * v;
        }
      }
      const double var = s_ii - static_cast<double>(s_i) * s_i / n;
      if (var > 1e-6) out[ox] = static_cast<float>(s_it / std::sqrt(tt * var));
    }
  }
  return response;
}

}  // namespace

cv::Mat CorrelationMap(const cv::Mat& image, const cv::Mat& templ, const cv::Mat& mask) {
  cv::Mat response;
  const long positions =
      static_cast<long>(image.cols - templ.cols + 1) * (image.rows - templ.rows + 1);
  if (!mask.empty() && image.type() == CV_8UC1 && templ.type() == CV_8UC1 && positions <= 1600) {
    response = MaskedCorrelationDirect(image, templ, mask);
  } else if (mask.empty()) {
    cv::matchTemplate(image, templ, response, cv::TM_CCOEFF_NORMED);
  } else {
    cv::matchTemplate(image, templ, response, cv::TM_CCOEFF_NORMED, mask);
  }
  // A flat template or window gives NaN or infinities; those never win.
  cv::patchNaNs(response, -2.0);
  cv::threshold(response, response, 1.0, 1.0, cv::THRESH_TRUNC);
  cv::max(response, -2.0, response);
  return response;
}

std::optional<TemplateMatch> MatchNear(const cv::Mat& image, const cv::Mat& templ,
                                       const Eigen::Vector2d& predicted_px, int radius_px,
                                       const cv::Mat& mask) {
  if (image.empty() || templ.empty() || templ.cols % 2 == 0 || templ.rows % 2 == 0 ||
      radius_px < 1 || !predicted_px.allFinite())
    return std::nullopt;
  const int hx = templ.cols / 2, hy = templ.rows / 2;
  const int cx = static_cast<int>(std::lround(predicted_px.x()));
  const int cy = static_cast<int>(std::lround(predicted_px.y()));
  // Template centres cx-r..cx+r need image columns cx-r-hx..cx+r+hx.
  cv::Rect roi(cx - radius_px - hx, cy - radius_px - hy, 2 * (radius_px + hx) + 1,
               2 * (radius_px + hy) + 1);
  roi &= cv::Rect(0, 0, image.cols, image.rows);
  if (roi.width < templ.cols + 2 || roi.height < templ.rows + 2) return std::nullopt;
  if (radius_px > kCoarseAbove && templ.cols >= 11 && image.type() == CV_8UC1) {
    // Coarse to fine: the window at half resolution, then +-2 px at full resolution around the
    // winner. A quarter of the pixels at a quarter of the positions.
    cv::Mat small_image, small_templ, small_mask;
    cv::resize(image(roi), small_image, cv::Size(roi.width / 2, roi.height / 2), 0, 0,
               cv::INTER_AREA);
    cv::resize(templ, small_templ, cv::Size(templ.cols / 2, templ.rows / 2), 0, 0, cv::INTER_AREA);
    if (!mask.empty()) cv::resize(mask, small_mask, small_templ.size(), 0, 0, cv::INTER_NEAREST);
    if (small_image.cols > small_templ.cols && small_image.rows > small_templ.rows &&
        (small_mask.empty() || cv::countNonZero(small_mask) >= 4)) {
      const cv::Mat coarse = CorrelationMap(small_image, small_templ, small_mask);
      double v = 0;
      cv::Point p;
      cv::minMaxLoc(coarse, nullptr, &v, nullptr, &p);
      if (v > -1.5) {
        // Coarse pixel (x, y) covers full-resolution x 2x .. 2x+1; its template centre lies
        // (templ.cols - 1) / 2 beyond the window's corner.
        const Eigen::Vector2d centre(roi.x + 2 * p.x + 0.5 + (templ.cols - 1) / 2.0,
                                     roi.y + 2 * p.y + 0.5 + (templ.rows - 1) / 2.0);
        return MatchNear(image, templ, centre, 2, mask);
      }
    }
  }
  const cv::Mat response = CorrelationMap(image(roi), templ, mask);
  double max_v = 0;
  cv::Point max_p;
  cv::minMaxLoc(response, nullptr, &max_v, nullptr, &max_p);
  if (!(max_v > -1.5) || !std::isfinite(max_v)) return std::nullopt;
  double dx = 0, dy = 0;
  if (max_p.x > 0 && max_p.x < response.cols - 1)
    dx = ParabolaPeak(response.at<float>(max_p.y, max_p.x - 1), max_v,
                      response.at<float>(max_p.y, max_p.x + 1));
  if (max_p.y > 0 && max_p.y < response.rows - 1)
    dy = ParabolaPeak(response.at<float>(max_p.y - 1, max_p.x), max_v,
                      response.at<float>(max_p.y + 1, max_p.x));
  TemplateMatch m;
  m.centre_px = Eigen::Vector2d(roi.x + max_p.x + hx + dx, roi.y + max_p.y + hy + dy);
  m.ncc = std::min(1.0, max_v);
  return m;
}

cv::Mat SamplePatch(const cv::Mat& image, const Eigen::Vector2d& centre_px,
                    const Eigen::Matrix2d& a, int side) {
  const double c = (side - 1) / 2.0;
  // dst(u, v) = image(M (u, v, 1)) with M = [a | centre - a (c, c)].
  const Eigen::Vector2d t = centre_px - a * Eigen::Vector2d(c, c);
  const cv::Matx23d m(a(0, 0), a(0, 1), t.x(), a(1, 0), a(1, 1), t.y());
  cv::Mat out;
  cv::warpAffine(image, out, m, cv::Size(side, side), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REPLICATE);
  return out;
}

cv::Mat SampleMask(const cv::Mat& mask, const Eigen::Vector2d& centre_px, const Eigen::Matrix2d& a,
                   int side) {
  if (mask.empty()) return mask;
  const double c = (side - 1) / 2.0;
  const Eigen::Vector2d t = centre_px - a * Eigen::Vector2d(c, c);
  const cv::Matx23d m(a(0, 0), a(0, 1), t.x(), a(1, 0), a(1, 1), t.y());
  cv::Mat out;
  cv::warpAffine(mask, out, m, cv::Size(side, side), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP,
                 cv::BORDER_CONSTANT, cv::Scalar(0));
  return out;
}

int WarpedSide(int side, const Eigen::Matrix2d& a) {
  const double scale = std::sqrt(std::abs(a.determinant()));
  int s = static_cast<int>(std::lround(side * scale));
  if (s % 2 == 0) ++s;
  return std::max(5, s);
}

}  // namespace ag
