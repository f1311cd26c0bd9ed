#include "core/geometry/camera_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/rotation.h"
#include "core/util/check.h"

namespace ag {

bool CameraIntrinsics::Check() const {
  return width > 0 && height > 0 && std::isfinite(fx) && std::isfinite(fy) && fx > 0 && fy > 0 &&
         std::isfinite(cx) && std::isfinite(cy) && std::isfinite(k1) && std::abs(k1) < 100.0;
}

double CameraIntrinsics::MaxIdealRadius() const {
  // d/dr [r (1 + k1 r^2)] = 1 + 3 k1 r^2 > 0  <=>  r < sqrt(-1 / (3 k1)) for k1 < 0.
  if (k1 >= 0.0) return std::numeric_limits<double>::infinity();
  return std::sqrt(-1.0 / (3.0 * k1));
}

Eigen::Vector2d CameraIntrinsics::Distort(const Eigen::Vector2d& ideal) const {
  return ideal * (1.0 + k1 * ideal.squaredNorm());
}

std::optional<Eigen::Vector2d> CameraIntrinsics::Undistort(const Eigen::Vector2d& distorted) const {
  const double rd = distorted.norm();
  if (!std::isfinite(rd)) return std::nullopt;
  if (k1 == 0.0 || rd == 0.0) return distorted;
  // Solve ru (1 + k1 ru^2) = rd for ru in the monotonic branch.
  const double ru_max = MaxIdealRadius();
  if (k1 < 0.0 && rd > ru_max * (1.0 + k1 * ru_max * ru_max)) return std::nullopt;
  double ru = std::min(rd, 0.999 * ru_max);
  for (int i = 0; i < 50; ++i) {
    const double f = ru * (1.0 + k1 * ru * ru) - rd;
    const double df = 1.0 + 3.0 * k1 * ru * ru;
    if (df <= 0.0) return std::nullopt;
    const double step = f / df;
    ru -= step;
    if (std::abs(step) < 1e-15 * std::max(1.0, ru)) break;
  }
  if (!(ru >= 0.0) || ru > ru_max) return std::nullopt;
  return distorted * (ru / rd);
}

Eigen::Vector2d CameraIntrinsics::NormalisedToPixel(const Eigen::Vector2d& distorted) const {
  return {fx * distorted.x() + cx, fy * distorted.y() + cy};
}

Eigen::Vector2d CameraIntrinsics::PixelToNormalised(const Eigen::Vector2d& pixel) const {
  return {(pixel.x() - cx) / fx, (pixel.y() - cy) / fy};
}

std::optional<Eigen::Vector2d> CameraIntrinsics::Project(const Eigen::Vector3d& p_in_camera) const {
  if (!(p_in_camera.z() > 0.0) || !p_in_camera.allFinite()) return std::nullopt;
  const Eigen::Vector2d ideal = p_in_camera.head<2>() / p_in_camera.z();
  if (ideal.norm() > MaxIdealRadius()) return std::nullopt;
  return NormalisedToPixel(Distort(ideal));
}

std::optional<Eigen::Vector3d> CameraIntrinsics::Unproject(const Eigen::Vector2d& pixel) const {
  const auto ideal = Undistort(PixelToNormalised(pixel));
  if (!ideal) return std::nullopt;
  return Eigen::Vector3d(ideal->x(), ideal->y(), 1.0).normalized();
}

Eigen::Matrix2d CameraIntrinsics::PixelJacobian(const Eigen::Vector2d& ideal) const {
  // d/dx [x (1 + k1 r^2)] = (1 + k1 r^2) I + 2 k1 x x^T
  const double s = 1.0 + k1 * ideal.squaredNorm();
  Eigen::Matrix2d d_distort =
      s * Eigen::Matrix2d::Identity() + 2.0 * k1 * ideal * ideal.transpose();
  return Eigen::DiagonalMatrix<double, 2>(fx, fy) * d_distort;
}

double CameraIntrinsics::HorizontalFovDeg() const {
  return RadToDeg(std::atan(cx / fx) + std::atan((width - cx) / fx));
}

double CameraIntrinsics::VerticalFovDeg() const {
  return RadToDeg(std::atan(cy / fy) + std::atan((height - cy) / fy));
}

bool CameraIntrinsics::InImage(const Eigen::Vector2d& pixel) const {
  return pixel.x() >= 0.0 && pixel.y() >= 0.0 && pixel.x() < width && pixel.y() < height;
}

bool ZoomCameraModel::Check() const {
  // Physical bounds: a camera the head can carry. Images up to 4096 px a side; zoom 0.1-100x;
  // a horizontal field of view from 0.5 to 170 deg (fx from 0.04 to 250 image widths) and pixels
  // no more than 2:1 from square.
  if (width <= 0 || height <= 0 || width > 4096 || height > 4096) return false;
  if (!std::isfinite(zoom_centre_x) || !std::isfinite(zoom_centre_y)) return false;
  if (zoom_centre_x < 0 || zoom_centre_x > width || zoom_centre_y < 0 || zoom_centre_y > height)
    return false;
  if (!std::isfinite(zoom_min) || !std::isfinite(zoom_max) || zoom_min < 0.1 ||
      zoom_max < zoom_min || zoom_max > 100.0)
    return false;
  for (double f : {fx_intercept_px, fx_slope_px, fy_intercept_px, fy_slope_px})
    if (!std::isfinite(f)) return false;
  // Focal lengths must be positive over the whole zoom range (linear, so the ends suffice).
  for (double z : {zoom_min, zoom_max}) {
    const double fx = fx_intercept_px + fx_slope_px * z, fy = fy_intercept_px + fy_slope_px * z;
    if (!(fx >= 0.04 * width && fx <= 250.0 * width && fy > 0 && fx / fy >= 0.5 && fx / fy <= 2.0))
      return false;
  }
  double last_zoom = -std::numeric_limits<double>::infinity();
  for (const auto& [zoom, k1] : k1_by_zoom) {
    if (!std::isfinite(zoom) || !std::isfinite(k1) || zoom <= last_zoom || std::abs(k1) >= 100.0)
      return false;
    last_zoom = zoom;
  }
  return true;
}

double ZoomCameraModel::K1AtZoom(double zoom) const {
  if (k1_by_zoom.empty()) return 0.0;
  if (zoom <= k1_by_zoom.front().first) return k1_by_zoom.front().second;
  if (zoom >= k1_by_zoom.back().first) return k1_by_zoom.back().second;
  for (std::size_t i = 1; i < k1_by_zoom.size(); ++i) {
    const auto& [z1, k1b] = k1_by_zoom[i];
    if (zoom <= z1) {
      const auto& [z0, k1a] = k1_by_zoom[i - 1];
      const double t = (zoom - z0) / (z1 - z0);
      return k1a + t * (k1b - k1a);
    }
  }
  return k1_by_zoom.back().second;
}

CameraIntrinsics ZoomCameraModel::AtZoom(double zoom) const {
  THROW_CHECK_MSG(
      std::isfinite(zoom) && zoom >= zoom_min - 1e-9 && zoom <= zoom_max + 1e-9,
      "zoom " << zoom << " is outside the camera's range [" << zoom_min << ", " << zoom_max << "]");
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = fx_intercept_px + fx_slope_px * zoom;
  k.fy = fy_intercept_px + fy_slope_px * zoom;
  k.cx = zoom_centre_x;
  k.cy = zoom_centre_y;
  k.k1 = K1AtZoom(zoom);
  return k;
}

ZoomCameraModel ZoomCameraModel::Scaled(double factor) const {
  THROW_CHECK_MSG(factor > 0 && std::isfinite(factor), "bad image scale factor " << factor);
  ZoomCameraModel out = *this;
  out.width = static_cast<int>(std::lround(width * factor));
  out.height = static_cast<int>(std::lround(height * factor));
  out.zoom_centre_x *= factor;
  out.zoom_centre_y *= factor;
  out.fx_intercept_px *= factor;
  out.fx_slope_px *= factor;
  out.fy_intercept_px *= factor;
  out.fy_slope_px *= factor;
  return out;  // k1 acts on normalised coordinates: unchanged by image scaling
}

ZoomCameraModel ZoomCameraModel::FitFromSamples(const std::vector<ZoomSample>& samples, int width,
                                                int height, double zoom_centre_x,
                                                double zoom_centre_y) {
  THROW_CHECK_MSG(samples.size() >= 2,
                  "a zoom model needs at least 2 calibrated zooms, got " << samples.size());
  std::vector<ZoomSample> sorted = samples;
  std::sort(sorted.begin(), sorted.end(),
            [](const ZoomSample& a, const ZoomSample& b) { return a.zoom < b.zoom; });
  Eigen::MatrixXd a(sorted.size(), 2);
  Eigen::VectorXd bx(sorted.size()), by(sorted.size());
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    THROW_CHECK_MSG(std::isfinite(sorted[i].zoom) && std::isfinite(sorted[i].fx) &&
                        std::isfinite(sorted[i].fy) && std::isfinite(sorted[i].k1),
                    "zoom sample " << i << " has a non-finite value");
    // Weighted by 1/f: a calibrated focal length's error grows in proportion to it, so the fit
    // minimises relative errors and the wide zooms are not swamped by the narrow ones.
    const double w = 1.0 / std::max(1e-9, std::abs(sorted[i].fx));
    a(i, 0) = w;
    a(i, 1) = w * sorted[i].zoom;
    bx(i) = w * sorted[i].fx;
    by(i) = w * sorted[i].fy;
  }
  THROW_CHECK_MSG(sorted.back().zoom > sorted.front().zoom,
                  "zoom samples must span more than one zoom factor");
  const Eigen::Vector2d cx_fit = a.colPivHouseholderQr().solve(bx);
  const Eigen::Vector2d cy_fit = a.colPivHouseholderQr().solve(by);
  ZoomCameraModel m;
  m.width = width;
  m.height = height;
  m.zoom_centre_x = zoom_centre_x;
  m.zoom_centre_y = zoom_centre_y;
  m.zoom_min = sorted.front().zoom;
  m.zoom_max = sorted.back().zoom;
  m.fx_intercept_px = cx_fit(0);
  m.fx_slope_px = cx_fit(1);
  m.fy_intercept_px = cy_fit(0);
  m.fy_slope_px = cy_fit(1);
  m.k1_by_zoom.clear();
  for (const auto& s : sorted) {
    if (!m.k1_by_zoom.empty() && m.k1_by_zoom.back().first == s.zoom) continue;
    m.k1_by_zoom.emplace_back(s.zoom, s.k1);
  }
  THROW_CHECK_MSG(m.Check(), "the fitted zoom model is invalid (focal length not positive?)");
  return m;
}

ZoomCameraModel ZoomCameraModel::Fixed(const CameraIntrinsics& k) {
  THROW_CHECK_MSG(k.Check(), "invalid camera intrinsics");
  ZoomCameraModel m;
  m.width = k.width;
  m.height = k.height;
  m.zoom_centre_x = k.cx;
  m.zoom_centre_y = k.cy;
  m.zoom_min = m.zoom_max = 1.0;
  m.fx_intercept_px = k.fx;
  m.fy_intercept_px = k.fy;
  m.fx_slope_px = m.fy_slope_px = 0.0;
  m.k1_by_zoom = {{1.0, k.k1}};
  return m;
}

ZoomCameraModel DefaultZoomCamera() {
  ZoomCameraModel m;  // the field defaults are the default camera
  const double f1 = 160.0 / std::tan(DegToRad(30.0));
  m.fx_slope_px = m.fy_slope_px = f1;
  m.fx_intercept_px = m.fy_intercept_px = 0.0;
  return m;
}

}  // namespace ag
