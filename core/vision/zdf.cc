#include "core/vision/zdf.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/util/check.h"

namespace ag {

cv::Mat PrepareZdfImage(const cv::Mat& image, const ZdfOptions& options) {
  THROW_CHECK_MSG(!image.empty() && image.depth() == CV_8U, "the ZDF needs an 8-bit image");
  cv::Mat grey, out;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = image;
  }
  if (options.gradient) {
    cv::Sobel(grey, out, CV_32F, 1, 0, 3);
  } else {
    grey.convertTo(out, CV_32F);
  }
  return out;
}

std::optional<double> FoveaNcc(const cv::Mat& l, const cv::Mat& r, const Eigen::Vector2d& cl,
                               const Eigen::Vector2d& cr, double radius,
                               const ZdfOptions& options) {
  THROW_CHECK_MSG(l.type() == CV_32FC1 && r.type() == CV_32FC1,
                  "the ZDF needs prepared CV_32F images");
  if (!cl.allFinite() || !cr.allFinite() || !(radius > 0)) return std::nullopt;
  const int lx = static_cast<int>(std::lround(cl.x())), ly = static_cast<int>(std::lround(cl.y()));
  const int rx = static_cast<int>(std::lround(cr.x())), ry = static_cast<int>(std::lround(cr.y()));
  const int ri = static_cast<int>(std::floor(radius));
  const double r2 = radius * radius;
  const double s = options.weight_sigma * radius;
  const double inv_2s2 = s > 0 ? 1.0 / (2.0 * s * s) : 0.0;
  double w_sum = 0, w_total = 0, sl = 0, sr = 0, sll = 0, srr = 0, slr = 0;
  for (int dy = -ri; dy <= ri; ++dy) {
    const int half = static_cast<int>(std::floor(std::sqrt(std::max(0.0, r2 - dy * dy))));
    const int yl = ly + dy, yr = ry + dy;
    const bool row_ok = yl >= 0 && yl < l.rows && yr >= 0 && yr < r.rows;
    const int lo = std::max({-half, -lx, -rx}),
              hi = std::min({half, l.cols - 1 - lx, r.cols - 1 - rx});
    const float* pl = row_ok ? l.ptr<float>(yl) + lx : nullptr;
    const float* pr = row_ok ? r.ptr<float>(yr) + rx : nullptr;
    for (int dx = -half; dx <= half; ++dx) {
      const double w = inv_2s2 > 0 ? std::exp(-(dx * dx + dy * dy) * inv_2s2) : 1.0;
      w_total += w;
      if (!row_ok || dx < lo || dx > hi) continue;
      const double u = pl[dx], v = pr[dx];
      w_sum += w, sl += w * u, sr += w * v, sll += w * u * u, srr += w * v * v, slr += w * u * v;
    }
  }
  if (w_sum < 16 * (inv_2s2 > 0 ? 0.0 : 1.0) || w_sum < options.min_coverage * w_total)
    return std::nullopt;
  const double cov = slr - sl * sr / w_sum, vl = sll - sl * sl / w_sum, vr = srr - sr * sr / w_sum;
  if (vl <= 1e-9 * w_sum || vr <= 1e-9 * w_sum)
    return std::nullopt;  // flat: no evidence either way
  return cov / std::sqrt(vl * vr);
}

std::optional<double> ZdfScore(const cv::Mat& l, const cv::Mat& r, const Eigen::Vector2d& cl,
                               const Eigen::Vector2d& cr, const ZdfOptions& options) {
  const double radius = options.RadiusFor(l.cols);
  const auto at_zero = FoveaNcc(l, r, cl, cr, radius, options);
  if (!at_zero || options.contrast_shift_px <= 0) return at_zero;
  const double shift = options.contrast_shift_px * l.cols / 320.0;
  double worst = -1.0;
  for (double s : {-shift, shift}) {
    const auto off = FoveaNcc(l, r, cl, cr + Eigen::Vector2d(s, 0), radius, options);
    if (off) worst = std::max(worst, *off);
  }
  return *at_zero - worst;
}

std::optional<DisparityPeak> FoveaDisparityPeak(const cv::Mat& l, const cv::Mat& r,
                                                const Eigen::Vector2d& cl,
                                                const Eigen::Vector2d& cr,
                                                const ZdfOptions& options, int range_px) {
  if (range_px < 2) return std::nullopt;
  const double radius = options.RadiusFor(l.cols);
  const std::size_t n = 2 * static_cast<std::size_t>(range_px) + 1;
  std::vector<double> profile(n, -2.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) - range_px;
    profile[i] = FoveaNcc(l, r, cl, cr + Eigen::Vector2d(s, 0), radius, options).value_or(-2.0);
  }
  const std::size_t zero = static_cast<std::size_t>(range_px);
  if (profile[zero] <= -2.0) return std::nullopt;
  std::size_t best = zero;
  for (std::size_t i = 0; i < n; ++i)
    if (profile[i] > profile[best]) best = i;
  DisparityPeak peak;
  peak.ncc = profile[best];
  peak.interior = best > 0 && best + 1 < n && profile[best - 1] > -2.0 && profile[best + 1] > -2.0;
  peak.shift_px = static_cast<double>(best) - range_px;
  if (peak.interior) {
    const double a = profile[best - 1], b = profile[best], c = profile[best + 1];
    const double den = a - 2 * b + c;
    if (den < 0) peak.shift_px += std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const bool far = i + 3 <= best || i >= best + 3;
    const bool local_max =
        (i == 0 || profile[i] >= profile[i - 1]) && (i + 1 == n || profile[i] >= profile[i + 1]);
    if (far && local_max && profile[i] > -2.0)
      peak.second_ncc = std::max(peak.second_ncc, profile[i]);
  }
  return peak;
}

std::optional<double> CentreZdf(const cv::Mat& l, const cv::Mat& r, const ZdfOptions& options) {
  const Eigen::Vector2d cl((l.cols - 1) / 2.0, (l.rows - 1) / 2.0),
      cr((r.cols - 1) / 2.0, (r.rows - 1) / 2.0);
  return ZdfScore(l, r, cl, cr, options);
}

std::vector<CandidateScore> ScoreGazeLine(const cv::Mat& lg, const cv::Mat& rg,
                                          const HeadKinematics& kin, const JointState& q,
                                          const CameraIntrinsics& kl, const CameraIntrinsics& kr,
                                          const GazeLine& line,
                                          const std::vector<double>& distances,
                                          const ZdfOptions& options) {
  THROW_CHECK_MSG(options.Check(), "invalid ZDF options");
  const Eigen::Isometry3d left_from_world = kin.WorldFromCamera(q, Eye::kLeft).inverse();
  const Eigen::Isometry3d right_from_world = kin.WorldFromCamera(q, Eye::kRight).inverse();
  std::vector<CandidateScore> out;
  out.reserve(distances.size());
  for (double d : distances) {
    CandidateScore c;
    c.d_m = d;
    c.point_m = line.PointAt(d);
    const auto pl = kl.Project(left_from_world * c.point_m);
    const auto pr = kr.Project(right_from_world * c.point_m);
    if (pl && pr && kl.InImage(*pl) && kr.InImage(*pr)) {
      c.left_px = *pl;
      c.right_px = *pr;
      c.ncc = ZdfScore(lg, rg, *pl, *pr, options);
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace ag
