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

namespace {

// Sub-pixel offset of a correlation peak: the Newton step of the quadratic through the 3 x 3
// neighbourhood (central differences, with the cross term, so a peak elongated along a diagonal
// is located too), within half a pixel; on the response's border, or when the neighbourhood is not
// a maximum, the 1-D parabolas.
Eigen::Vector2d PeakOffset(const cv::Mat& r, const cv::Point& p) {
  const auto at = [&](int dx, int dy) {
    return static_cast<double>(r.at<float>(p.y + dy, p.x + dx));
  };
  const bool x_in = (p.x > 0) && (p.x < r.cols - 1);
  const bool y_in = (p.y > 0) && (p.y < r.rows - 1);
  Eigen::Vector2d d(x_in ? ParabolaPeak(at(-1, 0), at(0, 0), at(1, 0)) : 0.0,
                    y_in ? ParabolaPeak(at(0, -1), at(0, 0), at(0, 1)) : 0.0);
  if (!x_in || !y_in) return d;
  Eigen::Matrix2d h;
  h(0, 0) = at(1, 0) - 2 * at(0, 0) + at(-1, 0);
  h(1, 1) = at(0, 1) - 2 * at(0, 0) + at(0, -1);
  h(0, 1) = h(1, 0) = 0.25 * (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1));
  const Eigen::Vector2d g(0.5 * (at(1, 0) - at(-1, 0)), 0.5 * (at(0, 1) - at(0, -1)));
  const double det = h.determinant();
  if (!(h(0, 0) < 0) || !(det > 0)) return d;
  const Eigen::Vector2d newton = -h.inverse() * g;
  if (!(newton.cwiseAbs().maxCoeff() <= 0.75)) return d;
  return newton.cwiseMax(-0.5).cwiseMin(0.5);
}

// The correlation of the template centred on each integer centre in `centres` (clipped to where
// the template fits in the image), and the rectangle of centres it covers.
std::optional<std::pair<cv::Mat, cv::Rect>> ResponseAt(const cv::Mat& image, const cv::Mat& templ,
                                                       const cv::Mat& mask,
                                                       const cv::Rect& centres) {
  const int hx = templ.cols / 2, hy = templ.rows / 2;
  cv::Rect roi(centres.x - hx, centres.y - hy, centres.width + 2 * hx, centres.height + 2 * hy);
  roi &= cv::Rect(0, 0, image.cols, image.rows);
  if (roi.width < templ.cols || roi.height < templ.rows) return std::nullopt;
  cv::Mat response = CorrelationMap(image(roi), templ, mask);
  return std::make_pair(response, cv::Rect(roi.x + hx, roi.y + hy, response.cols, response.rows));
}

// The best template centre among the integer centres in `centres` (a rectangle of centres, in
// image px), refined to sub-pixel. A peak on the rectangle's edge gets its missing neighbours
// computed, so it is refined like one inside (the vertex then lies at most half a pixel beyond the
// rectangle). nullopt when nothing could be correlated.
std::optional<TemplateMatch> BestInCentres(const cv::Mat& image, const cv::Mat& templ,
                                           const cv::Mat& mask, const cv::Rect& centres) {
  const auto r = ResponseAt(image, templ, mask, centres);
  if (!r || r->first.cols < 1 || r->first.rows < 1) return std::nullopt;
  const cv::Mat& response = r->first;
  double max_v = 0;
  cv::Point max_p;
  cv::minMaxLoc(response, nullptr, &max_v, nullptr, &max_p);
  if (!(max_v > -1.5) || !std::isfinite(max_v)) return std::nullopt;
  const cv::Point at(r->second.x + max_p.x, r->second.y + max_p.y);  // image px
  Eigen::Vector2d d;
  if (max_p.x > 0 && max_p.y > 0 && max_p.x < response.cols - 1 && max_p.y < response.rows - 1) {
    d = PeakOffset(response, max_p);
  } else {
    const auto ring = ResponseAt(image, templ, mask, cv::Rect(at.x - 1, at.y - 1, 3, 3));
    d = ring ? PeakOffset(ring->first, cv::Point(at.x - ring->second.x, at.y - ring->second.y))
             : Eigen::Vector2d::Zero();
  }
  TemplateMatch m;
  m.centre_px = Eigen::Vector2d(at.x + d.x(), at.y + d.y());
  m.ncc = std::min(1.0, max_v);
  return m;
}

cv::Rect CentresAround(const cv::Point& c, int radius) {
  return cv::Rect(c.x - radius, c.y - radius, 2 * radius + 1, 2 * radius + 1);
}

cv::Point Rounded(const Eigen::Vector2d& p) {
  return cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
}

}  // namespace

std::optional<TemplateMatch> MatchNear(const cv::Mat& image, const cv::Mat& templ,
                                       const Eigen::Vector2d& predicted_px, int radius_px,
                                       const cv::Mat& mask) {
  if (image.empty() || templ.empty() || templ.cols % 2 == 0 || templ.rows % 2 == 0 ||
      radius_px < 1 || !predicted_px.allFinite())
    return std::nullopt;
  const cv::Rect window = CentresAround(Rounded(predicted_px), radius_px);
  if (radius_px <= kCoarseAbove || templ.cols < 11 || image.type() != CV_8UC1)
    return BestInCentres(image, templ, mask, window);
  // Coarse to fine: the window at half resolution, then +-2 px at full resolution around the
  // winner. A quarter of the pixels at a quarter of the positions. The template is cut to an
  // even size (2 hx x 2 hy) first, so that it and the image halve by exactly the same factor.
  const int hx = templ.cols / 2, hy = templ.rows / 2;
  cv::Rect roi(window.x - hx, window.y - hy, window.width + 2 * hx, window.height + 2 * hy);
  roi &= cv::Rect(0, 0, image.cols, image.rows);
  const cv::Rect even(0, 0, 2 * hx, 2 * hy);
  cv::Mat small_image, small_templ, small_mask;
  if (roi.width >= 2 * hx + 4 && roi.height >= 2 * hy + 4) {
    cv::resize(image(roi), small_image, cv::Size(roi.width / 2, roi.height / 2), 0, 0,
               cv::INTER_AREA);
    cv::resize(templ(even), small_templ, cv::Size(hx, hy), 0, 0, cv::INTER_AREA);
    if (!mask.empty())
      cv::resize(mask(even), small_mask, small_templ.size(), 0, 0, cv::INTER_NEAREST);
  }
  if (small_image.empty() || small_image.cols <= small_templ.cols ||
      small_image.rows <= small_templ.rows ||
      (!small_mask.empty() && cv::countNonZero(small_mask) < 4))
    return BestInCentres(image, templ, mask, window);
  const cv::Mat coarse = CorrelationMap(small_image, small_templ, small_mask);
  double v = 0;
  cv::Point p;
  cv::minMaxLoc(coarse, nullptr, &v, nullptr, &p);
  if (!(v > -1.5)) return BestInCentres(image, templ, mask, window);
  const Eigen::Vector2d d = PeakOffset(coarse, p);
  // Coarse pixel q covers roi px 2q and 2q + 1; template px u (of the even cut) then lies on roi
  // px u + 2 p, so the template's centre column hx lands on roi.x + 2 p.x + hx.
  Eigen::Vector2d centre(roi.x + 2 * (p.x + d.x()) + hx, roi.y + 2 * (p.y + d.y()) + hy);
  // The fine search: +-2 px around the coarse peak, within the window; a peak on the edge of the
  // fine window (not the window's) moves the fine window there, at most twice.
  std::optional<TemplateMatch> best;
  for (int step = 0; step < 3; ++step) {
    const cv::Rect fine = CentresAround(Rounded(centre), 2) & window;
    if (fine.empty()) break;
    const auto m = BestInCentres(image, templ, mask, fine);
    if (!m) break;
    if (!best || m->ncc > best->ncc) best = m;
    const cv::Point at = Rounded(m->centre_px);
    const bool on_edge =
        (at.x <= fine.x && fine.x > window.x) ||
        (at.x >= fine.x + fine.width - 1 && fine.x + fine.width < window.x + window.width) ||
        (at.y <= fine.y && fine.y > window.y) ||
        (at.y >= fine.y + fine.height - 1 && fine.y + fine.height < window.y + window.height);
    if (!on_edge || m->ncc < best->ncc) break;
    centre = m->centre_px;
  }
  return best ? best : BestInCentres(image, templ, mask, window);
}

std::optional<Eigen::Vector2d> RefineTranslation(const cv::Mat& image, const cv::Mat& templ,
                                                 const cv::Mat& mask,
                                                 const Eigen::Vector2d& start_px,
                                                 double max_shift_px, int iterations) {
  if (image.empty() || image.type() != CV_8UC1 || templ.empty() || templ.channels() != 1 ||
      templ.cols % 2 == 0 || templ.rows % 2 == 0 || !start_px.allFinite() || !(max_shift_px > 0) ||
      (!mask.empty() && mask.size() != templ.size()))
    return std::nullopt;
  cv::Mat t;
  templ.convertTo(t, CV_32F);
  const int hx = templ.cols / 2, hy = templ.rows / 2;
  // The image around the start as float: the template, the largest shift and a 1 px gradient ring.
  const int margin = static_cast<int>(std::ceil(max_shift_px)) + 2;
  const cv::Rect roi(static_cast<int>(std::floor(start_px.x())) - hx - margin,
                     static_cast<int>(std::floor(start_px.y())) - hy - margin,
                     templ.cols + 2 * margin + 1, templ.rows + 2 * margin + 1);
  if ((roi & cv::Rect(0, 0, image.cols, image.rows)) != roi) return std::nullopt;
  cv::Mat f;
  image(roi).convertTo(f, CV_32F);
  Eigen::Vector2d p = start_px;
  double gain = 1.0, offset = 0.0;
  bool photometric_set = false;
  cv::Mat sampled;
  for (int it = 0; it < iterations; ++it) {
    // sampled(v + 1, u + 1) = image at p + (u - hx, v - hy), with a ring for the gradients.
    // A translation has the same bilinear weights at every pixel (exact; warpAffine would round
    // the position to 1/32 px).
    const double x0 = p.x() - roi.x - hx - 1, y0 = p.y() - roi.y - hy - 1;
    const int ix = static_cast<int>(std::floor(x0)), iy = static_cast<int>(std::floor(y0));
    if (ix < 0 || iy < 0 || ix + templ.cols + 2 >= f.cols || iy + templ.rows + 2 >= f.rows)
      return std::nullopt;
    const float ax = static_cast<float>(x0 - ix), ay = static_cast<float>(y0 - iy);
    const float w00 = (1 - ax) * (1 - ay), w01 = ax * (1 - ay), w10 = (1 - ax) * ay, w11 = ax * ay;
    sampled.create(templ.rows + 2, templ.cols + 2, CV_32F);
    for (int v = 0; v < sampled.rows; ++v) {
      const float* r0 = f.ptr<float>(iy + v) + ix;
      const float* r1 = f.ptr<float>(iy + v + 1) + ix;
      float* out = sampled.ptr<float>(v);
      for (int u = 0; u < sampled.cols; ++u)
        out[u] = w00 * r0[u] + w01 * r0[u + 1] + w10 * r1[u] + w11 * r1[u + 1];
    }
    if (!photometric_set) {  // start the gain and offset at the least-squares fit
      double st = 0, si = 0, stt = 0, sti = 0, n = 0;
      for (int v = 0; v < templ.rows; ++v)
        for (int u = 0; u < templ.cols; ++u) {
          if (!mask.empty() && !mask.at<std::uint8_t>(v, u)) continue;
          const double tv = t.at<float>(v, u), iv = sampled.at<float>(v + 1, u + 1);
          st += tv, si += iv, stt += tv * tv, sti += tv * iv, n += 1;
        }
      const double var = stt - st * st / std::max(n, 1.0);
      if (n < 6 || !(var > 1e-6 * std::max(n, 1.0))) return std::nullopt;
      gain = (sti - st * si / n) / var;
      offset = (si - gain * st) / n;
      photometric_set = true;
    }
    Eigen::Matrix4d h = Eigen::Matrix4d::Zero();
    Eigen::Vector4d b = Eigen::Vector4d::Zero();
    for (int v = 0; v < templ.rows; ++v) {
      const float* row = sampled.ptr<float>(v + 1);
      const float* up = sampled.ptr<float>(v);
      const float* down = sampled.ptr<float>(v + 2);
      const float* tr = t.ptr<float>(v);
      const std::uint8_t* mr = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(v);
      for (int u = 0; u < templ.cols; ++u) {
        if (mr && !mr[u]) continue;
        const double gx = 0.5 * (row[u + 2] - row[u]), gy = 0.5 * (down[u + 1] - up[u + 1]);
        const Eigen::Vector4d j(gx, gy, -tr[u], -1.0);
        const double e = row[u + 1] - gain * tr[u] - offset;
        h += j * j.transpose();
        b += j * e;
      }
    }
    const Eigen::FullPivLU<Eigen::Matrix4d> lu(h);
    if (!lu.isInvertible()) return std::nullopt;
    const Eigen::Vector4d d = -lu.solve(b);
    if (!d.allFinite()) return std::nullopt;
    p += d.head<2>();
    gain += d(2);
    offset += d(3);
    if ((p - start_px).cwiseAbs().maxCoeff() > max_shift_px) return std::nullopt;
    if (d.head<2>().norm() < 1e-3) break;
  }
  return p;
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

cv::Mat SamplePatchFloat(const cv::Mat& image, const Eigen::Vector2d& centre_px,
                         const Eigen::Matrix2d& a, int side) {
  // Only the image the patch can reach (its corners, and a pixel for the interpolation), as float.
  const double c = (side - 1) / 2.0;
  const double reach = (a.cwiseAbs() * Eigen::Vector2d(c, c)).maxCoeff() + 2.0;
  cv::Rect roi(static_cast<int>(std::floor(centre_px.x() - reach)),
               static_cast<int>(std::floor(centre_px.y() - reach)),
               static_cast<int>(std::ceil(2 * reach)) + 2,
               static_cast<int>(std::ceil(2 * reach)) + 2);
  roi &= cv::Rect(0, 0, image.cols, image.rows);
  if (roi.empty()) return cv::Mat(side, side, CV_32F, cv::Scalar(0));
  cv::Mat f;
  image(roi).convertTo(f, CV_32F);
  return SamplePatch(f, centre_px - Eigen::Vector2d(roi.x, roi.y), a, side);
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
