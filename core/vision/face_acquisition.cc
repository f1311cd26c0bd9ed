#include "core/vision/face_acquisition.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "core/vision/template_match.h"

namespace ag {

namespace {

int OddClamp(double v, int lo, int hi) {
  int s = static_cast<int>(std::lround(v));
  if (s % 2 == 0) ++s;
  return std::clamp(s, lo, hi);
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Searches `templ` (the left patch as the right camera should see it) along the epipolar line of
// left_px between two depths (along the left optical axis), within epipolar_band_px of the line.
StereoFeature EpipolarSearch(const cv::Mat& right_grey, const StereoCameras& cameras,
                             const Eigen::Vector2d& left_px, const cv::Mat& templ,
                             const cv::Mat& mask, double min_depth_m, double max_depth_m,
                             const FaceAcquisitionOptions& options) {
  StereoFeature out;
  out.left_px = left_px;
  out.left_ncc = 1.0;
  const auto ray = cameras.RayThrough(Eye::kLeft, left_px);
  if (!ray) return out;
  const Eigen::Vector3d axis = cameras.world_from_left.linear().col(2);
  const double cos_a = ray->direction.dot(axis);
  if (!(cos_a > 0.1)) return out;
  const auto near =
      cameras.Project(Eye::kRight, ray->origin + ray->direction * min_depth_m / cos_a);
  const auto far = cameras.Project(Eye::kRight, ray->origin + ray->direction * max_depth_m / cos_a);
  if (!near || !far) return out;
  const int h = templ.cols / 2;
  const Eigen::Vector2d lo = near->cwiseMin(*far), hi = near->cwiseMax(*far);
  const int band = static_cast<int>(std::ceil(options.epipolar_band_px)) + 1;
  cv::Rect roi(static_cast<int>(std::floor(lo.x())) - h - band,
               static_cast<int>(std::floor(lo.y())) - h - band,
               static_cast<int>(std::ceil(hi.x() - lo.x())) + 2 * (h + band) + 2,
               static_cast<int>(std::ceil(hi.y() - lo.y())) + 2 * (h + band) + 2);
  roi &= cv::Rect(0, 0, right_grey.cols, right_grey.rows);
  if (roi.width < templ.cols + 2 || roi.height < templ.rows + 2) return out;
  const cv::Mat response = CorrelationMap(right_grey(roi), templ, mask);
  double best = -2.0;
  cv::Point best_p(-1, -1);
  for (int y = 0; y < response.rows; ++y) {
    const float* row = response.ptr<float>(y);
    for (int x = 0; x < response.cols; ++x) {
      if (row[x] <= best) continue;
      const Eigen::Vector2d c(roi.x + x + h, roi.y + y + h);
      if (DistanceToSegment(c, *near, *far) > options.epipolar_band_px) continue;
      best = row[x];
      best_p = cv::Point(x, y);
    }
  }
  if (best_p.x < 0) return out;
  // Sub-pixel: a parabola through the neighbours of the winner in x and y.
  auto at = [&](int x, int y) {
    x = std::clamp(x, 0, response.cols - 1);
    y = std::clamp(y, 0, response.rows - 1);
    return static_cast<double>(response.at<float>(y, x));
  };
  const double dx = ParabolaPeak(at(best_p.x - 1, best_p.y), best, at(best_p.x + 1, best_p.y));
  const double dy = ParabolaPeak(at(best_p.x, best_p.y - 1), best, at(best_p.x, best_p.y + 1));
  out.right_px = Eigen::Vector2d(roi.x + best_p.x + h + dx, roi.y + best_p.y + h + dy);
  out.right_ncc = std::min(1.0, best);
  const auto tri = cameras.Triangulate(left_px, out.right_px);
  if (!tri) return out;
  out.point_m = tri->point;
  out.ray_gap_m = tri->max_ray_distance_m;
  out.valid = out.right_ncc >= options.min_stereo_ncc && out.ray_gap_m <= options.max_ray_gap_m;
  return out;
}

}  // namespace

cv::Mat EyeMask(const std::array<Eigen::Vector2d, kNumFaceFeatures>& left_px, int feature, int side,
                const FaceAcquisitionOptions& options) {
  if (feature == kMouthRight || feature == kMouthLeft || options.eye_opening_height <= 0)
    return cv::Mat();
  const bool right_eye = feature == kRightEyeOuter || feature == kRightEyeInner;
  const Eigen::Vector2d a = left_px[right_eye ? kRightEyeOuter : kLeftEyeOuter];
  const Eigen::Vector2d b = left_px[right_eye ? kRightEyeInner : kLeftEyeInner];
  const Eigen::Vector2d centre = 0.5 * (a + b);
  const double width = (b - a).norm();
  if (!(width > 1)) return cv::Mat();
  // The eye opening as an ellipse between the corners, in patch coordinates.
  const Eigen::Vector2d origin =
      left_px[feature] - Eigen::Vector2d((side - 1) / 2.0, (side - 1) / 2.0);
  cv::Mat mask(side, side, CV_8UC1, cv::Scalar(255));
  const double angle = std::atan2(b.y() - a.y(), b.x() - a.x()) * 180.0 / M_PI;
  cv::ellipse(mask,
              cv::Point2f(static_cast<float>(centre.x() - origin.x()),
                          static_cast<float>(centre.y() - origin.y())),
              cv::Size2f(static_cast<float>(width * 0.5 * options.eye_opening_width),
                         static_cast<float>(width * 0.5 * options.eye_opening_height)),
              angle, 0, 360, cv::Scalar(0), cv::FILLED);
  if (cv::countNonZero(mask) < static_cast<int>(mask.total() / 3)) return cv::Mat();
  return mask;
}

std::optional<Eigen::Vector3d> PixelStepOnPlane(const StereoCameras& cameras, Eye eye,
                                                const Eigen::Vector2d& pixel,
                                                const Eigen::Vector2d& step,
                                                const Eigen::Vector3d& p,
                                                const Eigen::Vector3d& n) {
  // Both ends on the plane: p itself need not lie exactly on the pixel's ray (a triangulated
  // point sits between the two rays).
  auto hit = [&](const Eigen::Vector2d& px) -> std::optional<Eigen::Vector3d> {
    const auto ray = cameras.RayThrough(eye, px);
    if (!ray) return std::nullopt;
    const double denom = ray->direction.dot(n);
    if (std::abs(denom) < 0.2) return std::nullopt;  // grazing: the patch would smear
    const double t = (p - ray->origin).dot(n) / denom;
    if (!(t > 0)) return std::nullopt;
    return ray->origin + t * ray->direction;
  };
  const auto a = hit(pixel), b = hit(pixel + step);
  if (!a || !b) return std::nullopt;
  return *b - *a;
}

StereoFeature RefineStereoMatch(const cv::Mat& left_grey, const cv::Mat& right_grey,
                                const StereoCameras& cameras, const StereoFeature& match,
                                const Eigen::Vector3d& normal, int side, const cv::Mat& mask,
                                int radius_px, const FaceAcquisitionOptions& options) {
  StereoFeature out = match;
  const auto du =
      PixelStepOnPlane(cameras, Eye::kLeft, match.left_px, {1, 0}, match.point_m, normal);
  const auto dv =
      PixelStepOnPlane(cameras, Eye::kLeft, match.left_px, {0, 1}, match.point_m, normal);
  const auto jr = cameras.ProjectionJacobian(Eye::kRight, match.point_m);
  if (!du || !dv || !jr) return out;
  Eigen::Matrix<double, 3, 2> step;
  step << *du, *dv;
  const Eigen::Matrix2d b = *jr * step;  // right px per left px
  if (!(std::abs(b.determinant()) > 1e-3)) return out;
  const Eigen::Matrix2d b_inv = b.inverse();
  const int right_side = WarpedSide(side, b);
  const cv::Mat templ = SamplePatch(left_grey, match.left_px, b_inv, right_side);
  const cv::Mat templ_mask =
      SampleMask(mask, Eigen::Vector2d((side - 1) / 2.0, (side - 1) / 2.0), b_inv, right_side);
  // Depth window: the current point's depth along the left optical axis +- radius_px of disparity.
  const Eigen::Vector3d axis = cameras.world_from_left.linear().col(2);
  const double depth = (match.point_m - cameras.world_from_left.translation()).dot(axis);
  const double disparity_px_per_m = jr->norm() * 0.3 / std::max(depth, 0.1);
  const double dz = radius_px / std::max(disparity_px_per_m, 1e-3);
  const StereoFeature m = EpipolarSearch(right_grey, cameras, match.left_px, templ, templ_mask,
                                         std::max(0.05, depth - dz), depth + dz, options);
  if (m.right_ncc <= -1.5) return out;
  out = m;
  out.left_ncc = match.left_ncc;
  return out;
}

bool FaceAcquisitionOptions::Check() const {
  return patch_eye_fraction > 0 && min_patch_side_px >= 5 && min_patch_side_px % 2 == 1 &&
         max_patch_side_px >= min_patch_side_px && max_patch_side_px % 2 == 1 &&
         max_patch_side_px <= 127 && face_template_width_px >= 8 && face_template_width_px <= 128 &&
         min_stereo_ncc > -1 && min_stereo_ncc < 1 && epipolar_band_px > 0 && min_depth_m > 0 &&
         max_depth_m > min_depth_m && max_ray_gap_m > 0 && eyeball_depth_m >= 0 &&
         eyeball_depth_m < 0.05 && max_upsample >= 0 && max_upsample <= 3 &&
         std::isfinite(weak_detection_score) && max_feature_depth_spread_m > 0;
}

const char* AcquisitionFailureName(AcquisitionFailure failure) {
  switch (failure) {
    case AcquisitionFailure::kNone:
      return "none";
    case AcquisitionFailure::kBadInput:
      return "bad_input";
    case AcquisitionFailure::kNoFace:
      return "no_face";
    case AcquisitionFailure::kWeakFace:
      return "weak_face";
    case AcquisitionFailure::kFaceTooSmall:
      return "face_too_small";
    case AcquisitionFailure::kStereo:
      return "stereo";
    case AcquisitionFailure::kImplausible:
      return "implausible";
  }
  return "none";
}

cv::Mat ToGrey(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

StereoFeature MatchAlongEpipolar(const cv::Mat& left_grey, const cv::Mat& right_grey,
                                 const StereoCameras& cameras, const Eigen::Vector2d& left_px,
                                 int side, const cv::Mat& mask, double min_depth_m,
                                 double max_depth_m, const FaceAcquisitionOptions& options) {
  const cv::Mat patch = SamplePatch(left_grey, left_px, Eigen::Matrix2d::Identity(), side);
  return EpipolarSearch(right_grey, cameras, left_px, patch, mask, min_depth_m, max_depth_m,
                        options);
}

std::optional<Eigen::Isometry3d> ModelFrameFromFeatures(
    const std::array<Eigen::Vector3d, kNumFaceFeatures>& p) {
  const Eigen::Vector3d right_eye = 0.5 * (p[kRightEyeOuter] + p[kRightEyeInner]);
  const Eigen::Vector3d left_eye = 0.5 * (p[kLeftEyeOuter] + p[kLeftEyeInner]);
  const Eigen::Vector3d mouth = 0.5 * (p[kMouthRight] + p[kMouthLeft]);
  const Eigen::Vector3d origin = 0.5 * (right_eye + left_eye);
  Eigen::Vector3d x = left_eye - right_eye;
  if (!(x.norm() > 1e-3)) return std::nullopt;
  x.normalize();
  Eigen::Vector3d y = origin - mouth;
  y -= y.dot(x) * x;
  if (!(y.norm() > 1e-3)) return std::nullopt;
  y.normalize();
  Eigen::Isometry3d world_from_model = Eigen::Isometry3d::Identity();
  world_from_model.linear().col(0) = x;
  world_from_model.linear().col(1) = y;
  world_from_model.linear().col(2) = x.cross(y);
  world_from_model.translation() = origin;
  return world_from_model;
}

FaceAcquisition AcquireFaceModelAt(
    const cv::Mat& left, const cv::Mat& right, const StereoCameras& cameras,
    const std::array<Eigen::Vector2d, kNumFaceFeatures>& left_px, cv::Rect box,
    const std::string& acquisition, const FaceAcquisitionOptions& options) {
  const std::array<std::vector<Eigen::Vector2d>, 2> no_outlines;
  return AcquireFaceModelAt(left, right, cameras, left_px, box, acquisition, options, no_outlines);
}

FaceAcquisition AcquireFaceModelAt(
    const cv::Mat& left, const cv::Mat& right, const StereoCameras& cameras,
    const std::array<Eigen::Vector2d, kNumFaceFeatures>& left_px, cv::Rect box,
    const std::string& acquisition, const FaceAcquisitionOptions& options,
    const std::array<std::vector<Eigen::Vector2d>, 2>& eye_outlines_left_px) {
  FaceAcquisition out;
  if (!options.Check()) {
    out.error = "invalid acquisition options";
    out.failure = AcquisitionFailure::kBadInput;
    return out;
  }
  if (left.empty() || right.empty() || left.depth() != CV_8U || right.depth() != CV_8U) {
    out.error = "acquisition needs two 8-bit images";
    out.failure = AcquisitionFailure::kBadInput;
    return out;
  }
  const cv::Mat lg = ToGrey(left), rg = ToGrey(right);
  for (const auto& p : left_px) {
    if (!p.allFinite() || p.x() < 0 || p.y() < 0 || p.x() > lg.cols - 1 || p.y() > lg.rows - 1) {
      out.error = "a feature point lies outside the left image";
      out.failure = AcquisitionFailure::kBadInput;
      return out;
    }
  }
  const double eye_px = (left_px[kLeftEyeOuter] - left_px[kRightEyeOuter]).norm();
  const int side = OddClamp(options.patch_eye_fraction * eye_px, options.min_patch_side_px,
                            options.max_patch_side_px);
  FaceAcquisitionOptions stereo = options;
  if (eye_px < options.small_face_eye_px) stereo.min_stereo_ncc = options.min_stereo_ncc_small;
  std::array<cv::Mat, kNumFaceFeatures> masks;
  for (int f = 0; f < kNumFaceFeatures; ++f) masks[f] = EyeMask(left_px, f, side, options);
  std::array<Eigen::Vector3d, kNumFaceFeatures> points;
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    out.features[f] = MatchAlongEpipolar(lg, rg, cameras, left_px[f], side, masks[f],
                                         options.min_depth_m, options.max_depth_m, stereo);
    // The unwarped patch only finds the match roughly (the views differ by the vergence angle);
    // the threshold applies after the warped refinement below.
    if (out.features[f].right_ncc <= -1.5 || out.features[f].ray_gap_m > options.max_ray_gap_m) {
      out.error = std::string(FaceFeatureName(f)) + ": no stereo match along the epipolar line";
      out.failure = AcquisitionFailure::kStereo;
      return out;
    }
    points[f] = out.features[f].point_m;
  }
  // One feature's best unwarped match can be another part of the face (a smiling mouth's corner
  // on the teeth, 30 px along the line at 1.1 m and zoom 2.7): 20 cm off, it also turns the model
  // frame that the warps below rely on, and every feature then matches worse. A face's six
  // features lie within a few centimetres of depth, so a feature farther than
  // max_feature_depth_spread_m from the median depth is searched again within that distance of it.
  // Depth as the epipolar search takes it: along the left optical axis, from the left camera.
  const Eigen::Vector3d left_axis = cameras.world_from_left.linear().col(2);
  std::array<double, kNumFaceFeatures> depth;
  for (int f = 0; f < kNumFaceFeatures; ++f)
    depth[f] = (points[f] - cameras.world_from_left.translation()).dot(left_axis);
  std::array<double, kNumFaceFeatures> sorted = depth;
  std::sort(sorted.begin(), sorted.end());
  const double median = 0.5 * (sorted[kNumFaceFeatures / 2 - 1] + sorted[kNumFaceFeatures / 2]);
  const double spread = options.max_feature_depth_spread_m;
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    if (std::abs(depth[f] - median) <= spread) continue;
    const StereoFeature again = MatchAlongEpipolar(
        lg, rg, cameras, left_px[f], side, masks[f], std::max(options.min_depth_m, median - spread),
        std::min(options.max_depth_m, median + spread), stereo);
    if (again.right_ncc <= -1.5 || again.ray_gap_m > options.max_ray_gap_m) {
      std::ostringstream why;
      why << FaceFeatureName(f) << ": no stereo match within " << spread * 100
          << " cm of the other features' depth (" << median << " m; its best match lies at "
          << depth[f] << " m)";
      out.error = why.str();
      out.failure = AcquisitionFailure::kStereo;
      return out;
    }
    out.features[f] = again;
    points[f] = again.point_m;
  }
  // Two refinement passes with the patch warped by the face plane: first facing the cameras'
  // midpoint, then the plane of the model frame the first pass gives.
  const Eigen::Vector3d cameras_mid = cameras.Midpoint();
  std::optional<Eigen::Isometry3d> frame;
  std::array<Eigen::Vector3d, kNumFaceFeatures> normals;
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::Vector3d normal;
    if (pass == 0) {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (const auto& p : points) centre += p / kNumFaceFeatures;
      normal = (cameras_mid - centre).normalized();
    } else {
      frame = ModelFrameFromFeatures(points);
      if (!frame) break;
      normal = frame->linear().col(2);
      normals.fill(normal);
    }
    for (int f = 0; f < kNumFaceFeatures; ++f) {
      if (pass == 0) {
        const StereoFeature refined =
            RefineStereoMatch(lg, rg, cameras, out.features[f], normal, side, masks[f], 2, stereo);
        if (refined.right_ncc > out.features[f].right_ncc) out.features[f] = refined;
      } else {
        // The baseline is horizontal, so the stereo match sees each patch's horizontal slant
        // (the temples beside the outer eye corners, the nose beside the inner ones): the plane
        // turned about the face's vertical axis that correlates best is the patch's plane.
        StereoFeature best = out.features[f];
        best.right_ncc = -2.0;
        for (double deg : options.slant_candidates_deg) {
          const Eigen::Vector3d n =
              Eigen::AngleAxisd(deg * M_PI / 180.0, frame->linear().col(1)) * normal;
          // A plane seen within 17 deg of edge-on would smear the patch.
          const Eigen::Vector3d view =
              (cameras.world_from_left.translation() - out.features[f].point_m).normalized();
          if (std::abs(view.dot(n)) < 0.3) continue;
          // ... and one whose image pixels would land on it as a strongly sheared footprint (a
          // slant about the face's vertical axis while the face is rolled or pitched in the
          // image): the model would fail its own check (FaceModel::Problem, the pixel axes more
          // than 60 deg from perpendicular).
          const auto du =
              PixelStepOnPlane(cameras, Eye::kLeft, left_px[f], {1, 0}, out.features[f].point_m, n);
          const auto dv =
              PixelStepOnPlane(cameras, Eye::kLeft, left_px[f], {0, 1}, out.features[f].point_m, n);
          if (!du || !dv || std::abs(du->normalized().dot(dv->normalized())) > 0.5) continue;
          const StereoFeature refined =
              RefineStereoMatch(lg, rg, cameras, out.features[f], n, side, masks[f], 2, stereo);
          if (refined.right_ncc > best.right_ncc) {
            best = refined;
            normals[f] = n;
          }
        }
        if (best.right_ncc > -1.5) out.features[f] = best;  // else no slant could be tried
      }
      points[f] = out.features[f].point_m;
    }
  }
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    if (!out.features[f].valid) {
      std::ostringstream why;
      why << FaceFeatureName(f) << ": no stereo match (correlation " << out.features[f].right_ncc
          << ", needs " << stereo.min_stereo_ncc << "; rays " << out.features[f].ray_gap_m * 1000
          << " mm apart)";
      out.error = why.str();
      out.failure = AcquisitionFailure::kStereo;
      return out;
    }
  }
  frame = ModelFrameFromFeatures(points);
  if (!frame) {
    out.error = "the triangulated features do not span a face";
    out.failure = AcquisitionFailure::kImplausible;
    return out;
  }
  out.world_from_model = *frame;
  const Eigen::Isometry3d model_from_world = frame->inverse();
  // Each patch lies on its slanted plane; the tracker refines the plane's tilt per feature from
  // the appearance once the head turns (face_tracker.h).
  FaceModel model;
  model.acquisition = acquisition;
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    FaceFeatureModel& m = model.features[f];
    m.position_m = model_from_world * points[f];
    m.patch = SamplePatch(lg, left_px[f], Eigen::Matrix2d::Identity(), side);
    m.mask = masks[f];
    const Eigen::Vector3d& normal = normals[f];
    const auto du = PixelStepOnPlane(cameras, Eye::kLeft, left_px[f], {1, 0}, points[f], normal);
    const auto dv = PixelStepOnPlane(cameras, Eye::kLeft, left_px[f], {0, 1}, points[f], normal);
    if (!du || !dv) {
      out.error = std::string(FaceFeatureName(f)) + ": the face is seen edge-on";
      out.failure = AcquisitionFailure::kImplausible;
      return out;
    }
    m.u_axis_m = model_from_world.linear() * *du;
    m.v_axis_m = model_from_world.linear() * *dv;
    m.view_m = model_from_world.linear() *
               (cameras.world_from_left.translation() - points[f]).normalized();
  }
  for (int eye = 0; eye < 2; ++eye) {
    const int a = eye == 0 ? kRightEyeOuter : kLeftEyeOuter;
    const int b = eye == 0 ? kRightEyeInner : kLeftEyeInner;
    const Eigen::Vector3d centre =
        0.5 * (model.features[a].position_m + model.features[b].position_m) -
        options.eyeball_depth_m * Eigen::Vector3d::UnitZ();
    (eye == 0 ? model.right_eyeball_m : model.left_eyeball_m) = centre;
  }
  // The eye openings, lifted from the left image onto each eye's corner plane.
  for (int e = 0; e < 2; ++e) {
    const int outer = e == 0 ? kRightEyeOuter : kLeftEyeOuter;
    const int inner = e == 0 ? kRightEyeInner : kLeftEyeInner;
    std::vector<Eigen::Vector2d> outline = eye_outlines_left_px[e];
    if (outline.size() < 3) {
      outline.clear();
      const Eigen::Vector2d a = left_px[outer], b = left_px[inner], c = 0.5 * (a + b);
      const Eigen::Vector2d along = 0.5 * (b - a), across(-along.y(), along.x());
      for (int i = 0; i < 8; ++i) {
        const double phi = 2 * M_PI * i / 8;
        // An eye opening is about a third as high as wide.
        outline.push_back(c + std::cos(phi) * along + std::sin(phi) * 0.35 * across);
      }
    }
    const Eigen::Vector3d on_plane = 0.5 * (points[outer] + points[inner]);
    const Eigen::Vector3d n = frame->linear().col(2);
    for (const Eigen::Vector2d& px : outline) {
      const auto ray = cameras.RayThrough(Eye::kLeft, px);
      if (!ray || std::abs(ray->direction.dot(n)) < 0.2) continue;
      const double t = (on_plane - ray->origin).dot(n) / ray->direction.dot(n);
      if (t > 0)
        model.eye_opening_m[e].push_back(model_from_world * (ray->origin + t * ray->direction));
    }
    if (model.eye_opening_m[e].size() < 3 || model.eye_opening_m[e].size() > 16)
      model.eye_opening_m[e].clear();
  }
  // The whole-face template: the face box, or a box around the features.
  if (box.area() <= 0) {
    Eigen::Vector2d lo = left_px[0], hi = left_px[0];
    for (const auto& p : left_px) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Eigen::Vector2d c = 0.5 * (lo + hi);
    const double w = 1.6 * eye_px;
    box = cv::Rect(static_cast<int>(c.x() - w / 2), static_cast<int>(c.y() - 0.45 * w),
                   static_cast<int>(w), static_cast<int>(w));
  }
  box &= cv::Rect(0, 0, lg.cols, lg.rows);
  if (box.width < 8 || box.height < 8) {
    out.error = "the face region is too small or outside the image";
    out.failure = AcquisitionFailure::kFaceTooSmall;
    return out;
  }
  out.face_box_left = box;
  const double scale = static_cast<double>(options.face_template_width_px) / box.width;
  const int th = std::max(8, static_cast<int>(std::lround(box.height * scale)));
  cv::resize(lg(box), model.face_template, cv::Size(options.face_template_width_px, th), 0, 0,
             cv::INTER_AREA);
  for (int f = 0; f < kNumFaceFeatures; ++f)
    model.face_template_features_px[f] = (left_px[f] - Eigen::Vector2d(box.x, box.y)) * scale;
  const std::string problem = model.Problem();
  if (!problem.empty()) {
    out.error = "not a plausible face: " + problem;
    out.failure = AcquisitionFailure::kImplausible;
    return out;
  }
  out.model = std::move(model);
  return out;
}

std::optional<DetectedFeatures> DetectFaceFeatures(const cv::Mat& image,
                                                   const FaceLandmarkDetector& detector,
                                                   const FaceAcquisitionOptions& options) {
  std::vector<DetectedFace> faces;
  // The last pass also keeps weak candidates (one detector run either way).
  for (int up = 0; up <= options.max_upsample && faces.empty(); ++up)
    faces = detector.Detect(
        image, up, up == options.max_upsample ? std::min(0.0, options.weak_detection_score) : 0.0);
  if (faces.empty()) return std::nullopt;
  DetectedFeatures out;
  out.weak = faces[0].score < 0;
  for (int f = 0; f < kNumFaceFeatures; ++f)
    out.px[f] = faces[0].landmarks[FaceFeatureIbugIndex(f)];
  for (int i = 36; i < 42; ++i) out.eye_outlines_px[0].push_back(faces[0].landmarks[i]);
  for (int i = 42; i < 48; ++i) out.eye_outlines_px[1].push_back(faces[0].landmarks[i]);
  out.box = faces[0].box;
  out.score = faces[0].score;
  return out;
}

FaceAcquisition AcquireFaceModel(const cv::Mat& left, const cv::Mat& right,
                                 const StereoCameras& cameras, const FaceLandmarkDetector& detector,
                                 const FaceAcquisitionOptions& options) {
  FaceAcquisition out;
  if (left.empty() || left.depth() != CV_8U) {
    out.error = "acquisition needs two 8-bit images";
    out.failure = AcquisitionFailure::kBadInput;
    return out;
  }
  const auto found = DetectFaceFeatures(left, detector, options);
  if (!found) {
    out.error = "no face found in the left image";
    out.failure = AcquisitionFailure::kNoFace;
    return out;
  }
  FaceAcquisition a = AcquireFaceModelAt(left, right, cameras, found->px, found->box, "automatic",
                                         options, found->eye_outlines_px);
  if (found->weak && !a.model) {
    // Still where the face is (the features that matched): the caller zooms in and tries again.
    std::ostringstream why;
    why << "only a weak face candidate in the left image (score " << found->score << ", box "
        << found->box.width << " px): " << a.error;
    a.error = why.str();
    a.failure = AcquisitionFailure::kWeakFace;
  }
  if (a.face_box_left.area() <= 0) a.face_box_left = found->box;
  return a;
}

}  // namespace ag
