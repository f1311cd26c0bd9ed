// Camera model with zoom.
//
// CameraIntrinsics is a pinhole camera at one zoom setting with one radial distortion term k1, the
// model of the CV-head paper (eq 8) and of Zhang's calibration:
//   ideal normalised coordinates  x_u = X/Z, y_u = Y/Z          (camera frame: x right, y down, z
//   forward) distorted                     x_d = x_u (1 + k1 r_u^2),  r_u^2 = x_u^2 + y_u^2 pixel
//   u = fx x_d + cx,  v = fy y_d + cy
// ZoomCameraModel gives the intrinsics as functions of the zoom factor z: focal lengths linear in z
// (the CV-head paper, Fig. 5), the principal point fixed at the zoom centre, and k1 interpolated
// piecewise-linearly over calibrated zoom samples. Both are plain values; thread-safe to share.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace ag {

struct CameraIntrinsics {
  int width = 320;      // image width, px
  int height = 240;     // image height, px
  double fx = 277.128;  // focal length in x, px
  double fy = 277.128;  // focal length in y, px
  double cx = 160.0;    // principal point x, px
  double cy = 120.0;    // principal point y, px
  double k1 = 0.0;      // radial distortion, 1/(normalised unit)^2

  bool Check() const;

  // Pixel of a point in the camera frame; nullopt if the point is not in front of the camera
  // (Z <= 0) or lies beyond the radius where the distortion folds back.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_in_camera) const;
  // Unit ray direction (camera frame) through a pixel; nullopt if the pixel cannot be undistorted.
  std::optional<Eigen::Vector3d> Unproject(const Eigen::Vector2d& pixel) const;

  // Normalised ideal <-> distorted coordinates (eq 8).
  Eigen::Vector2d Distort(const Eigen::Vector2d& ideal) const;
  // Inverse of Distort by Newton's method on the radius; nullopt outside the invertible region.
  std::optional<Eigen::Vector2d> Undistort(const Eigen::Vector2d& distorted) const;
  // Largest ideal radius for which Distort is monotonic (infinite for k1 >= 0).
  double MaxIdealRadius() const;

  Eigen::Vector2d NormalisedToPixel(const Eigen::Vector2d& distorted) const;
  Eigen::Vector2d PixelToNormalised(const Eigen::Vector2d& pixel) const;
  // Jacobian d(pixel)/d(ideal normalised coordinates) at an ideal point.
  Eigen::Matrix2d PixelJacobian(const Eigen::Vector2d& ideal) const;

  double HorizontalFovDeg() const;
  double VerticalFovDeg() const;
  bool InImage(const Eigen::Vector2d& pixel) const;
};

// One calibrated zoom setting (from a per-zoom Zhang calibration).
struct ZoomSample {
  double zoom = 1.0;  // zoom factor, 1 = widest
  double fx = 0.0;    // px
  double fy = 0.0;    // px
  double k1 = 0.0;
};

struct ZoomCameraModel {
  int width = 320;               // image width, px
  int height = 240;              // image height, px
  double zoom_centre_x = 160.0;  // the zoom centre = principal point at every zoom, px
  double zoom_centre_y = 120.0;  // px
  double zoom_min = 1.0;         // smallest zoom factor
  double zoom_max = 9.5;         // largest zoom factor (CV-head's SONY FCB-IX11A: 9.5x)
  double fx_intercept_px = 0.0;  // fx(z) = fx_intercept_px + fx_slope_px * z
  double fx_slope_px = 277.128;  // px per unit zoom
  double fy_intercept_px = 0.0;  // fy(z) = fy_intercept_px + fy_slope_px * z
  double fy_slope_px = 277.128;  // px per unit zoom
  // k1 at calibrated zooms, sorted by zoom; interpolated linearly, held constant outside.
  // Empty means no distortion.
  std::vector<std::pair<double, double>> k1_by_zoom;

  // Finite and within physical bounds (camera_model.cc): image 1-4096 px, zoom centre in the
  // image, zoom 0.1-100x, fx 0.04-250 image widths, fx/fy 0.5-2, k1_by_zoom increasing.
  bool Check() const;
  // Throws CheckError if z is outside [zoom_min, zoom_max] (beyond a 1e-9 tolerance) or not finite.
  CameraIntrinsics AtZoom(double zoom) const;
  double K1AtZoom(double zoom) const;
  // Same model for images scaled by `factor` (e.g. 2 for 640x480 from 320x240).
  ZoomCameraModel Scaled(double factor) const;

  // Least-squares fit of the linear focal lengths to calibrated samples, each weighted by 1/fx
  // (relative errors count alike at every zoom); k1 samples are kept.
  // The zoom centre, image size and range come from the arguments. Throws on fewer than 2 zooms.
  static ZoomCameraModel FitFromSamples(const std::vector<ZoomSample>& samples, int width,
                                        int height, double zoom_centre_x, double zoom_centre_y);
  // A camera at one fixed zoom (zoom_min = zoom_max = 1), e.g. from a plain OpenCV calibration.
  static ZoomCameraModel Fixed(const CameraIntrinsics& intrinsics);
};

// The default camera: 320x240, 60.0 deg horizontal field of view at 1x (46.8 deg vertical),
// square pixels, principal point at the image centre, focal length proportional to zoom over
// 1x..9.5x (6.96 deg horizontal at 9.5x), no distortion.
ZoomCameraModel DefaultZoomCamera();

}  // namespace ag
