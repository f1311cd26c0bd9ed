#include "core/vision/eye_gaze.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <opencv2/imgproc.hpp>

#include "core/vision/template_match.h"

namespace ag {

namespace {

struct EyeCorners {
  int outer, inner;
  const Eigen::Vector3d& Eyeball(const FaceModel& m, int eye) const {
    return eye == 0 ? m.right_eyeball_m : m.left_eyeball_m;
  }
};
constexpr EyeCorners kEyes[2] = {{kRightEyeOuter, kRightEyeInner}, {kLeftEyeOuter, kLeftEyeInner}};

// The image's iris radius for an eye at depth along the camera axis.
std::optional<double> IrisRadiusPx(const StereoCameras& cameras, Eye eye,
                                   const Eigen::Vector3d& centre, double radius_m) {
  const Eigen::Vector3d p = cameras.WorldFromCamera(eye).inverse() * centre;
  if (!(p.z() > 0.05)) return std::nullopt;
  return cameras.Intrinsics(eye).fx * radius_m / p.z();
}

// The point where the ray through `pixel` meets the sphere (nearest), or the sphere point
// nearest the ray when it misses.
std::optional<Eigen::Vector3d> RayOnSphere(const StereoCameras& cameras, Eye eye,
                                           const Eigen::Vector2d& pixel,
                                           const Eigen::Vector3d& centre, double radius) {
  const auto ray = cameras.RayThrough(eye, pixel);
  if (!ray) return std::nullopt;
  const Eigen::Vector3d oc = ray->origin - centre;
  const double b = oc.dot(ray->direction);
  const double c = oc.squaredNorm() - radius * radius;
  const double disc = b * b - c;
  if (disc >= 0) {
    const double t = -b - std::sqrt(disc);
    if (t > 0) return ray->origin + t * ray->direction;
  }
  const double t = std::max(0.0, -b);
  const Eigen::Vector3d closest = ray->origin + t * ray->direction;
  return centre + radius * (closest - centre).normalized();
}

}  // namespace

PupilFix LocateIrisInOpening(const cv::Mat& grey, const std::vector<Eigen::Vector2d>& opening,
                             double iris_radius_px, const EyeGazeOptions& options);

namespace {

// The model's eye opening `eye` projected into camera `cam`; empty when it has none or a point is
// behind the camera.
std::vector<Eigen::Vector2d> OpeningPx(const StereoCameras& cameras, Eye cam,
                                       const FaceModel& model,
                                       const Eigen::Isometry3d& world_from_model, int eye) {
  std::vector<Eigen::Vector2d> px;
  for (const auto& p : model.eye_opening_m[eye]) {
    const auto q = cameras.Project(cam, world_from_model * p);
    if (!q) return {};
    px.push_back(*q);
  }
  return px;
}

bool FitsModel(const FaceModel& model, int eye, const EyeGazeOptions& options) {
  return options.use_openings && options.fit_eye_model && model.eye_opening_m[eye].size() >= 3;
}

double IrisAngle(const FaceModel& model, int eye, const EyeGazeOptions& options) {
  return model.iris_angle_rad[eye] > 0
             ? model.iris_angle_rad[eye]
             : std::asin(std::min(0.95, options.iris_radius_m / options.eyeball_radius_m));
}

EyeFitOptions FitOptions(const EyeGazeOptions& options) {
  EyeFitOptions f = options.fit;
  f.eyeball_radius_m = options.eyeball_radius_m;
  return f;
}

// One eye's gaze by fitting the eyeball model in both images.
void FitEye(const cv::Mat& lg, const cv::Mat& rg, const StereoCameras& cameras,
            const FaceModel& model, const Eigen::Isometry3d& world_from_model, int e,
            const EyeGazeOptions& options, EyeRay* eye) {
  const EyeFitOptions fo = FitOptions(options);
  std::array<EyeViewPixels, 2> traced;
  std::vector<const EyeViewPixels*> views;
  for (Eye cam : {Eye::kLeft, Eye::kRight}) {
    const int k = cam == Eye::kLeft ? 0 : 1;
    const auto px = OpeningPx(cameras, cam, model, world_from_model, e);
    if (px.empty()) continue;
    traced[k] = TraceEyePixels(k == 0 ? lg : rg, cameras, cam, px, eye->centre_m,
                               fo.eyeball_radius_m, fo.inset_px);
    views.push_back(&traced[k]);
  }
  const EyeFit fit =
      FitEyeDirection(views, world_from_model.linear(), IrisAngle(model, e, options), fo);
  if (!fit.valid) return;
  eye->valid = true;
  eye->direction = fit.direction;
  eye->pupil_m = eye->centre_m + options.eyeball_radius_m * fit.direction;
  eye->confidence = std::clamp(fit.score, 0.0, 1.0);
  for (Eye cam : {Eye::kLeft, Eye::kRight}) {
    const auto q = cameras.Project(cam, eye->pupil_m);
    PupilFix& fix = eye->pupils[cam == Eye::kLeft ? 0 : 1];
    fix.found = q.has_value();
    if (q) fix.px = *q;
    fix.contrast = fit.score;
    fix.pupil = true;
  }
}

// The iris in one image: inside the model's eye opening when it has one, else between the corners.
PupilFix LocateEye(const cv::Mat& grey, const StereoCameras& cameras, Eye cam,
                   const FaceModel& model, const Eigen::Isometry3d& world_from_model, int eye,
                   const Eigen::Vector2d& outer_px, const Eigen::Vector2d& inner_px, double iris_px,
                   const EyeGazeOptions& options) {
  if (options.use_openings && model.eye_opening_m[eye].size() >= 3) {
    const auto px = OpeningPx(cameras, cam, model, world_from_model, eye);
    if (px.empty()) return {};
    return LocateIrisInOpening(grey, px, iris_px, options);
  }
  return LocatePupil(grey, outer_px, inner_px, iris_px, options);
}

// The mean of `image` (CV_32F) over a disc of radius r about every pixel.
cv::Mat DiscMean(const cv::Mat& image, double r) {
  const int k = 2 * static_cast<int>(std::ceil(r)) + 1;
  cv::Mat disc(k, k, CV_32F, cv::Scalar(0));
  cv::circle(disc, cv::Point(k / 2, k / 2), static_cast<int>(std::lround(r)), cv::Scalar(1), -1);
  disc /= cv::sum(disc)[0];
  cv::Mat mean;
  cv::filter2D(image, mean, CV_32F, disc, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  return mean;
}

}  // namespace

bool EyeGazeOptions::Check() const {
  return eyeball_radius_m > 0.005 && eyeball_radius_m < 0.02 && iris_radius_m > 0.002 &&
         iris_radius_m < eyeball_radius_m && opening_width > 0 && opening_width <= 1.5 &&
         opening_height > 0 && opening_height <= 1.0 && min_contrast >= 0 &&
         min_eye_width_px >= 2 && fit.Check();
}

PupilFix LocatePupil(const cv::Mat& grey, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     double iris_radius_px, const EyeGazeOptions& options) {
  PupilFix out;
  const double width = (b - a).norm();
  if (!(width >= options.min_eye_width_px) || !std::isfinite(iris_radius_px)) return out;
  const Eigen::Vector2d centre = 0.5 * (a + b);
  const Eigen::Vector2d along = (b - a) / width, across(-along.y(), along.x());
  const double ax = 0.5 * options.opening_width * width;  // ellipse semi-axes
  const double ay = 0.5 * options.opening_height * width;
  const double r = std::max(1.0, 0.8 * iris_radius_px);  // the disc averaged
  const int margin = static_cast<int>(std::ceil(2 * r)) + 1;
  const double ext = std::max(ax, ay);
  cv::Rect roi(static_cast<int>(std::floor(centre.x() - ext)) - margin,
               static_cast<int>(std::floor(centre.y() - ext)) - margin,
               static_cast<int>(2 * ext) + 2 * margin + 2,
               static_cast<int>(2 * ext) + 2 * margin + 2);
  roi &= cv::Rect(0, 0, grey.cols, grey.rows);
  if (roi.width < 2 * margin + 3 || roi.height < 2 * margin + 3) return out;
  cv::Mat region;
  grey(roi).convertTo(region, CV_32F);
  const cv::Mat dark = DiscMean(region, r);
  // The minimum inside the opening ellipse.
  double best = 1e9;
  cv::Point best_p(-1, -1);
  for (int y = 0; y < dark.rows; ++y) {
    for (int x = 0; x < dark.cols; ++x) {
      const Eigen::Vector2d d = Eigen::Vector2d(roi.x + x, roi.y + y) - centre;
      const double u = d.dot(along) / ax, v = d.dot(across) / ay;
      if (u * u + v * v > 1.0) continue;
      const float value = dark.at<float>(y, x);
      if (value < best) {
        best = value;
        best_p = cv::Point(x, y);
      }
    }
  }
  if (best_p.x < 0) return out;
  auto at = [&](int x, int y) {
    return static_cast<double>(
        dark.at<float>(std::clamp(y, 0, dark.rows - 1), std::clamp(x, 0, dark.cols - 1)));
  };
  // A minimum: the parabola through the negated values.
  auto peak = [](double l, double m, double h) { return ParabolaPeak(-l, -m, -h); };
  const double dx = peak(at(best_p.x - 1, best_p.y), best, at(best_p.x + 1, best_p.y));
  const double dy = peak(at(best_p.x, best_p.y - 1), best, at(best_p.x, best_p.y + 1));
  out.px = Eigen::Vector2d(roi.x + best_p.x + dx, roi.y + best_p.y + dy);
  // Contrast: the mean of the ring r..2r around it (inside the region) minus the disc.
  double ring = 0;
  int n = 0;
  const int r2 = static_cast<int>(std::ceil(2 * r));
  for (int y = -r2; y <= r2; ++y)
    for (int x = -r2; x <= r2; ++x) {
      const double d = std::hypot(x, y);
      const int px = best_p.x + x, py = best_p.y + y;
      if (d < r || d > 2 * r || px < 0 || py < 0 || px >= region.cols || py >= region.rows)
        continue;
      ring += region.at<float>(py, px);
      ++n;
    }
  out.contrast = n > 0 ? ring / n - best : 0.0;
  out.found = out.contrast >= options.min_contrast;
  if (!out.found || options.pupil_fraction <= 0) return out;
  // The pupil: the darkest pupil-sized disc within one iris radius of the iris' centre. When a
  // lid covers part of the iris (looking down) the dark disc's centre drifts toward the visible
  // part, while the pupil, darker still, shows where the eye points.
  const double rp = std::max(1.0, options.pupil_fraction * iris_radius_px);
  const cv::Mat pdark = DiscMean(region, rp);
  const Eigen::Vector2d c0 = out.px - Eigen::Vector2d(roi.x, roi.y);
  double pbest = 1e9;
  cv::Point pp(-1, -1);
  for (int y = 0; y < pdark.rows; ++y)
    for (int x = 0; x < pdark.cols; ++x) {
      // Not bounded by the opening: looking down, the pupil sits on the lower lid.
      if ((Eigen::Vector2d(x, y) - c0).norm() > iris_radius_px) continue;
      if (pdark.at<float>(y, x) < pbest) {
        pbest = pdark.at<float>(y, x);
        pp = cv::Point(x, y);
      }
    }
  // Only a clearly darker spot is a pupil (an evenly dark iris has none).
  if (pp.x < 0 || !(pbest < best - options.pupil_contrast)) return out;
  auto pat = [&](int x, int y) {
    return static_cast<double>(
        pdark.at<float>(std::clamp(y, 0, pdark.rows - 1), std::clamp(x, 0, pdark.cols - 1)));
  };
  const double pdx = peak(pat(pp.x - 1, pp.y), pbest, pat(pp.x + 1, pp.y));
  const double pdy = peak(pat(pp.x, pp.y - 1), pbest, pat(pp.x, pp.y + 1));
  out.px = Eigen::Vector2d(roi.x + pp.x + pdx, roi.y + pp.y + pdy);
  out.pupil = true;
  return out;
}

PupilFix LocateIrisInOpening(const cv::Mat& grey, const std::vector<Eigen::Vector2d>& opening,
                             double iris_radius_px, const EyeGazeOptions& options) {
  PupilFix out;
  if (opening.size() < 3 || !(iris_radius_px >= 1.0) || !std::isfinite(iris_radius_px)) return out;
  Eigen::Vector2d lo = opening[0], hi = opening[0];
  for (const auto& p : opening) {
    if (!p.allFinite()) return out;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (hi.x() - lo.x() < options.min_eye_width_px) return out;
  const double r = iris_radius_px;
  const int pad = static_cast<int>(std::ceil(r)) + 2;
  cv::Rect roi(static_cast<int>(std::floor(lo.x())) - pad,
               static_cast<int>(std::floor(lo.y())) - pad,
               static_cast<int>(std::ceil(hi.x() - lo.x())) + 2 * pad + 1,
               static_cast<int>(std::ceil(hi.y() - lo.y())) + 2 * pad + 1);
  roi &= cv::Rect(0, 0, grey.cols, grey.rows);
  if (roi.width < 5 || roi.height < 5) return out;
  cv::Mat mask(roi.size(), CV_8UC1, cv::Scalar(0));
  std::vector<cv::Point> poly;
  for (const auto& p : opening)
    poly.emplace_back(static_cast<int>(std::lround(p.x() - roi.x)),
                      static_cast<int>(std::lround(p.y() - roi.y)));
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255));
  std::vector<cv::Point> pixels;
  cv::findNonZero(mask, pixels);
  if (pixels.size() < 10) return out;
  std::vector<float> values;
  double total = 0;
  for (const cv::Point& p : pixels) {
    values.push_back(grey.at<std::uint8_t>(roi.y + p.y, roi.x + p.x));
    total += values.back();
  }
  const double n = static_cast<double>(pixels.size());
  const double min_inside = std::max(3.0, 0.1 * M_PI * r * r);
  cv::Mat score(roi.size(), CV_32F, cv::Scalar(-1e6));
  double best = -1e6;
  cv::Point best_c(-1, -1);
  const double r2 = r * r;
  for (int cy = 0; cy < roi.height; ++cy) {
    for (int cx = 0; cx < roi.width; ++cx) {
      double in_sum = 0;
      int in_n = 0;
      for (std::size_t i = 0; i < pixels.size(); ++i) {
        const double dx = pixels[i].x - cx, dy = pixels[i].y - cy;
        if (dx * dx + dy * dy <= r2) {
          in_sum += values[i];
          ++in_n;
        }
      }
      if (in_n < min_inside || n - in_n < 5) continue;
      const double s = (total - in_sum) / (n - in_n) - in_sum / in_n;
      score.at<float>(cy, cx) = static_cast<float>(s);
      if (s > best) {
        best = s;
        best_c = cv::Point(cx, cy);
      }
    }
  }
  if (best_c.x < 0) return out;
  auto at = [&](int x, int y) {
    const float v =
        score.at<float>(std::clamp(y, 0, score.rows - 1), std::clamp(x, 0, score.cols - 1));
    return v < -1e5f ? best : static_cast<double>(v);
  };
  const double dx = ParabolaPeak(at(best_c.x - 1, best_c.y), best, at(best_c.x + 1, best_c.y));
  const double dy = ParabolaPeak(at(best_c.x, best_c.y - 1), best, at(best_c.x, best_c.y + 1));
  out.px = Eigen::Vector2d(roi.x + best_c.x + dx, roi.y + best_c.y + dy);
  out.contrast = best;
  out.found = best >= options.min_contrast;
  return out;
}

GazeMeasurement MeasureGaze(const cv::Mat& lg, const cv::Mat& rg, const StereoCameras& cameras,
                            const FaceModel& model, const Eigen::Isometry3d& world_from_model,
                            const EyeGazeOptions& options) {
  GazeMeasurement out;
  out.head_direction = world_from_model.linear().col(2);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double weight = 0;
  for (int e = 0; e < 2; ++e) {
    EyeRay& eye = out.eyes[e];
    eye.centre_m = world_from_model * kEyes[e].Eyeball(model, e);
    if (FitsModel(model, e, options)) {
      // Too few pixels (a small face) or no fit: the dark-disc method below.
      FitEye(lg, rg, cameras, model, world_from_model, e, options, &eye);
      if (eye.valid) {
        sum += eye.confidence * eye.direction;
        weight += eye.confidence;
        continue;
      }
      eye = EyeRay();
      eye.centre_m = world_from_model * kEyes[e].Eyeball(model, e);
    }
    const Eigen::Vector3d outer = world_from_model * model.features[kEyes[e].outer].position_m;
    const Eigen::Vector3d inner = world_from_model * model.features[kEyes[e].inner].position_m;
    Eigen::Vector3d eye_sum = Eigen::Vector3d::Zero(), pupil_sum = Eigen::Vector3d::Zero();
    double eye_w = 0;
    for (Eye cam : {Eye::kLeft, Eye::kRight}) {
      const cv::Mat& grey = cam == Eye::kLeft ? lg : rg;
      const auto po = cameras.Project(cam, outer), pi = cameras.Project(cam, inner);
      const auto iris = IrisRadiusPx(cameras, cam, eye.centre_m, options.iris_radius_m);
      if (!po || !pi || !iris) continue;
      PupilFix& fix = eye.pupils[cam == Eye::kLeft ? 0 : 1];
      fix = LocateEye(grey, cameras, cam, model, world_from_model, e, *po, *pi, *iris, options);
      if (!fix.found) continue;
      const auto p = RayOnSphere(cameras, cam, fix.px, eye.centre_m, options.eyeball_radius_m);
      if (!p) continue;
      const double w = fix.contrast;
      eye_sum += w * (*p - eye.centre_m).normalized();
      pupil_sum += w * *p;
      eye_w += w;
    }
    if (eye_w <= 0 || !(eye_sum.norm() > 1e-9)) continue;
    eye.valid = true;
    eye.direction = eye_sum.normalized();
    eye.pupil_m = pupil_sum / eye_w;
    eye.confidence = std::min(1.0, eye_w / (4.0 * std::max(options.min_contrast, 1.0)));
    sum += eye.confidence * eye.direction;
    weight += eye.confidence;
  }
  out.origin_m = 0.5 * (out.eyes[0].centre_m + out.eyes[1].centre_m);
  if (weight <= 0 || !(sum.norm() > 1e-9)) return out;
  out.valid = true;
  out.direction = sum.normalized();
  out.confidence = std::min(1.0, weight / 2.0);
  return out;
}

bool CalibrateEyeballs(FaceModel* model, const cv::Mat& lg, const cv::Mat& rg,
                       const StereoCameras& cameras, const Eigen::Isometry3d& world_from_model,
                       const Eigen::Vector3d& target_m, const EyeGazeOptions& options) {
  std::array<Eigen::Vector3d, 2> centres;
  std::array<double, 2> angles = model->iris_angle_rad;
  for (int e = 0; e < 2; ++e) {
    if (FitsModel(*model, e, options)) {
      std::vector<EyeCalibrationInput> inputs;
      for (Eye cam : {Eye::kLeft, Eye::kRight}) {
        EyeCalibrationInput in;
        in.grey = cam == Eye::kLeft ? &lg : &rg;
        in.cam = cam;
        in.opening_px = OpeningPx(cameras, cam, *model, world_from_model, e);
        if (!in.opening_px.empty()) inputs.push_back(std::move(in));
      }
      const Eigen::Vector3d guess = world_from_model * kEyes[e].Eyeball(*model, e);
      const double a0 = IrisAngle(*model, e, options);
      const EyeCalibration cal =
          CalibrateEye(inputs, cameras, guess, (target_m - guess).normalized(), 0.004,
                       std::max(0.2, a0 - 0.15), std::min(1.0, a0 + 0.15), FitOptions(options));
      if (cal.valid) {
        centres[e] = cal.centre_m;
        angles[e] = cal.iris_angle_rad;
        continue;
      }
      // Too small to fit: the dark-disc calibration below.
    }
    const Eigen::Vector3d outer = world_from_model * model->features[kEyes[e].outer].position_m;
    const Eigen::Vector3d inner = world_from_model * model->features[kEyes[e].inner].position_m;
    const Eigen::Vector3d guess = world_from_model * kEyes[e].Eyeball(*model, e);
    std::array<Eigen::Vector2d, 2> px;
    for (Eye cam : {Eye::kLeft, Eye::kRight}) {
      const auto po = cameras.Project(cam, outer), pi = cameras.Project(cam, inner);
      const auto iris = IrisRadiusPx(cameras, cam, guess, options.iris_radius_m);
      if (!po || !pi || !iris) return false;
      const PupilFix fix = LocateEye(cam == Eye::kLeft ? lg : rg, cameras, cam, *model,
                                     world_from_model, e, *po, *pi, *iris, options);
      if (!fix.found) return false;
      px[cam == Eye::kLeft ? 0 : 1] = fix.px;
    }
    const auto pupil = cameras.Triangulate(px[0], px[1]);
    if (!pupil) return false;
    const Eigen::Vector3d from_target = (pupil->point - target_m).normalized();
    centres[e] = pupil->point + options.eyeball_radius_m * from_target;
  }
  const Eigen::Isometry3d model_from_world = world_from_model.inverse();
  model->right_eyeball_m = model_from_world * centres[0];
  model->left_eyeball_m = model_from_world * centres[1];
  model->iris_angle_rad = angles;
  return true;
}

}  // namespace ag
