#include "core/vision/eye_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <opencv2/imgproc.hpp>

#include "core/vision/template_match.h"

namespace ag {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The unit normal of the sphere point a ray sees (nearest hit), or nullopt when it misses.
std::optional<Eigen::Vector3d> SphereNormal(const Ray& ray, const Eigen::Vector3d& centre,
                                            double radius) {
  const Eigen::Vector3d oc = ray.origin - centre;
  const double b = oc.dot(ray.direction);
  const double disc = b * b - (oc.squaredNorm() - radius * radius);
  if (disc < 0) return std::nullopt;
  const double t = -b - std::sqrt(disc);
  if (!(t > 0)) return std::nullopt;
  return ((ray.origin + t * ray.direction - centre) / radius).normalized();
}

Eigen::Vector3d Direction(const Eigen::Matrix3d& axes, double yaw, double pitch) {
  return (std::cos(pitch) * std::sin(yaw) * axes.col(0) + std::sin(pitch) * axes.col(1) +
          std::cos(pitch) * std::cos(yaw) * axes.col(2))
      .normalized();
}

}  // namespace

bool EyeFitOptions::Check() const {
  return eyeball_radius_m > 0.005 && eyeball_radius_m < 0.02 && max_yaw_deg > 0 &&
         max_yaw_deg <= 80 && max_pitch_deg > 0 && max_pitch_deg <= 80 && coarse_step_deg > 0.1 &&
         coarse_step_deg <= 10 && inset_px >= 0 && inset_px < 5 && min_pixels >= 3 &&
         min_score >= 0 && min_score < 1;
}

EyeViewPixels TraceEyePixels(const cv::Mat& grey, const StereoCameras& cameras, Eye cam,
                             const std::vector<Eigen::Vector2d>& opening_px,
                             const Eigen::Vector3d& centre, double radius, double inset_px) {
  EyeViewPixels out;
  if (grey.empty() || grey.type() != CV_8UC1 || opening_px.size() < 3) return out;
  std::vector<cv::Point2f> contour;
  Eigen::Vector2d lo = opening_px[0], hi = opening_px[0];
  for (const auto& p : opening_px) {
    if (!p.allFinite()) return out;
    contour.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // An opening larger than a quarter of the image is not an eye (a broken pose).
  if ((hi - lo).maxCoeff() > 0.25 * std::max(grey.cols, grey.rows)) return out;
  const int x0 = std::max(0, static_cast<int>(std::floor(lo.x())));
  const int y0 = std::max(0, static_cast<int>(std::floor(lo.y())));
  const int x1 = std::min(grey.cols - 1, static_cast<int>(std::ceil(hi.x())));
  const int y1 = std::min(grey.rows - 1, static_cast<int>(std::ceil(hi.y())));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const cv::Point2f pt(static_cast<float>(x), static_cast<float>(y));
      if (cv::pointPolygonTest(contour, pt, true) < inset_px) continue;
      const auto ray = cameras.RayThrough(cam, Eigen::Vector2d(x, y));
      const auto rx = cameras.RayThrough(cam, Eigen::Vector2d(x + 1, y));
      const auto ry = cameras.RayThrough(cam, Eigen::Vector2d(x, y + 1));
      if (!ray || !rx || !ry) continue;
      const auto n = SphereNormal(*ray, centre, radius);
      if (!n) continue;
      // The footprint: how far the seen normal moves over one pixel (grazing pixels see more).
      double fp = 0;
      for (const Ray* r : {&*rx, &*ry}) {
        const auto m = SphereNormal(*r, centre, radius);
        fp = std::max(fp, m ? std::acos(std::clamp(n->dot(*m), -1.0, 1.0)) : 0.0);
      }
      if (!(fp > 0)) continue;
      out.grey.push_back(grey.at<std::uint8_t>(y, x));
      out.normal.push_back(*n);
      out.footprint_rad.push_back(fp);
    }
  }
  return out;
}

std::optional<double> IrisScore(const std::vector<const EyeViewPixels*>& views,
                                const Eigen::Vector3d& g, double iris_angle_rad) {
  const double cos_a = std::cos(iris_angle_rad), sin_a = std::sin(iris_angle_rad);
  double total_w = 0, total_score = 0, iris_px = 0, sclera_px = 0;
  for (const EyeViewPixels* v : views) {
    const std::size_t n = v->grey.size();
    if (n < 3) continue;
    double su = 0, sg = 0, suu = 0, sgg = 0, sug = 0;
    for (std::size_t i = 0; i < n; ++i) {
      // Coverage: the signed angular distance inside the iris' rim over the pixel's footprint.
      const double inside = (v->normal[i].dot(g) - cos_a) / (sin_a * v->footprint_rad[i]);
      const double u = std::clamp(inside + 0.5, 0.0, 1.0);
      const double gr = v->grey[i];
      su += u;
      sg += gr;
      suu += u * u;
      sgg += gr * gr;
      sug += u * gr;
    }
    iris_px += su;
    sclera_px += static_cast<double>(n) - su;
    const double nn = static_cast<double>(n);
    const double vu = suu - su * su / nn, vg = sgg - sg * sg / nn, cug = sug - su * sg / nn;
    const double r = vu > 1e-9 && vg > 1e-9 ? -cug / std::sqrt(vu * vg) : 0.0;
    total_score += nn * r;
    total_w += nn;
  }
  if (total_w <= 0 || iris_px < 2.0 || sclera_px < 2.0) return std::nullopt;
  return total_score / total_w;
}

EyeFit FitEyeDirection(const std::vector<const EyeViewPixels*>& views,
                       const Eigen::Matrix3d& world_from_head, double iris_angle_rad,
                       const EyeFitOptions& options) {
  EyeFit out;
  for (const EyeViewPixels* v : views) out.pixels += static_cast<int>(v->grey.size());
  if (out.pixels < options.min_pixels || !(iris_angle_rad > 0.1 && iris_angle_rad < 1.2))
    return out;
  double best = -2, by = 0, bp = 0;
  auto consider = [&](double yaw, double pitch) {
    const auto s = IrisScore(views, Direction(world_from_head, yaw, pitch), iris_angle_rad);
    if (s && *s > best) {
      best = *s;
      by = yaw;
      bp = pitch;
    }
    return s ? *s : -2.0;
  };
  const double step = options.coarse_step_deg * kDeg;
  const int ny = static_cast<int>(std::floor(options.max_yaw_deg / options.coarse_step_deg));
  const int np = static_cast<int>(std::floor(options.max_pitch_deg / options.coarse_step_deg));
  for (int i = -ny; i <= ny; ++i)
    for (int j = -np; j <= np; ++j) consider(i * step, j * step);
  if (best < -1) return out;
  // A finer grid around the best, then a parabola through its neighbours on each axis.
  const double fine = step / 5.0;
  const double cy = by, cp = bp;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j) consider(cy + i * fine, cp + j * fine);
  const double y0 = by, p0 = bp, s0 = best;
  auto at = [&](double yaw, double pitch) {
    const auto s = IrisScore(views, Direction(world_from_head, yaw, pitch), iris_angle_rad);
    return s ? *s : s0;
  };
  const double dy = ParabolaPeak(at(y0 - fine, p0), s0, at(y0 + fine, p0));
  const double dp = ParabolaPeak(at(y0, p0 - fine), s0, at(y0, p0 + fine));
  out.direction = Direction(world_from_head, y0 + dy * fine, p0 + dp * fine);
  out.score = s0;
  out.valid = s0 >= options.min_score;
  return out;
}

EyeCalibration CalibrateEye(const std::vector<EyeCalibrationInput>& inputs,
                            const StereoCameras& cameras, const Eigen::Vector3d& guess,
                            const Eigen::Vector3d& g_in, double max_shift_m, double min_angle,
                            double max_angle, const EyeFitOptions& options) {
  EyeCalibration out;
  const Eigen::Vector3d g = g_in.normalized();
  if (!g.allFinite() || !guess.allFinite() || !(max_shift_m > 0) || !(max_angle > min_angle) ||
      inputs.empty())
    return out;
  // Two axes across the gaze.
  const Eigen::Vector3d e1 = g.unitOrthogonal(), e2 = g.cross(e1).normalized();
  auto score_at = [&](const Eigen::Vector3d& c, double angle) -> std::optional<double> {
    std::vector<EyeViewPixels> traced;
    traced.reserve(inputs.size());
    for (const auto& in : inputs)
      traced.push_back(TraceEyePixels(*in.grey, cameras, in.cam, in.opening_px, c,
                                      options.eyeball_radius_m, options.inset_px));
    std::vector<const EyeViewPixels*> views;
    int pixels = 0;
    for (const auto& t : traced) {
      views.push_back(&t);
      pixels += static_cast<int>(t.grey.size());
    }
    if (pixels < options.min_pixels) return std::nullopt;
    return IrisScore(views, g, angle);
  };
  Eigen::Vector3d centre = guess;
  double angle = 0.5 * (min_angle + max_angle), best = -2;
  auto search_centre = [&](const Eigen::Vector3d& about, double half, double step) {
    const int n = static_cast<int>(std::round(half / step));
    Eigen::Vector3d best_c = about;
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j) {
        const Eigen::Vector3d c = about + i * step * e1 + j * step * e2;
        const auto s = score_at(c, angle);
        if (s && *s > best) {
          best = *s;
          best_c = c;
        }
      }
    centre = best_c;
  };
  search_centre(guess, max_shift_m, 0.0005);
  if (best < -1) return out;
  search_centre(centre, 0.0005, 0.0001);
  // The iris size, then the centre once more at that size.
  for (double a = min_angle; a <= max_angle + 1e-9; a += 0.005) {
    const auto s = score_at(centre, a);
    if (s && *s > best) {
      best = *s;
      angle = a;
    }
  }
  search_centre(centre, 0.0005, 0.0001);
  out.centre_m = centre;
  out.iris_angle_rad = angle;
  out.score = best;
  out.valid = best >= options.min_score;
  return out;
}

}  // namespace ag
