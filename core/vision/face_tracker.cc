#include "core/vision/face_tracker.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

#include "core/util/check.h"
#include "core/vision/template_match.h"

namespace ag {

namespace {

// AnchorModel moves a point at most this far (0.5 px of disparity is ~6 mm at 1.1 m and zoom 2.7).
constexpr double kMaxAnchorShiftM = 0.005;

Eigen::Vector2d PatchCentre(const cv::Mat& patch) {
  return Eigen::Vector2d((patch.cols - 1) / 2.0, (patch.rows - 1) / 2.0);
}

// The patch's pixel axes on the plane through the feature with normal n: the acquisition pixel
// steps slid along the patch's viewing ray onto that plane.
Eigen::Matrix<double, 3, 2> AxesOnPlane(const FaceFeatureModel& fm, const Eigen::Vector3d& n) {
  Eigen::Matrix<double, 3, 2> axes;
  const double vn = fm.view_m.dot(n);
  axes.col(0) = fm.u_axis_m - fm.view_m * (fm.u_axis_m.dot(n) / vn);
  axes.col(1) = fm.v_axis_m - fm.view_m * (fm.v_axis_m.dot(n) / vn);
  return axes;
}

Eigen::Vector3d PatchNormal(const FaceFeatureModel& fm) {
  Eigen::Vector3d n = fm.u_axis_m.cross(fm.v_axis_m).normalized();
  return n.dot(fm.view_m) < 0 ? -n : n;
}

bool Inside(const cv::Mat& image, const Eigen::Vector2d& p, double margin) {
  return p.x() >= margin && p.y() >= margin && p.x() <= image.cols - 1 - margin &&
         p.y() <= image.rows - 1 - margin;
}

}  // namespace

const char* FaceTrackStateName(FaceTrackState state) {
  switch (state) {
    case FaceTrackState::kInitialising:
      return "initialising";
    case FaceTrackState::kTracking:
      return "tracking";
    case FaceTrackState::kSearching:
      return "searching";
  }
  return "?";
}

bool FaceTrackerOptions::Check() const {
  return search_eye_fraction > 0 && search_eye_fraction < 1 && stereo_radius_px >= 1 &&
         min_feature_ncc > -1 && min_feature_ncc < 1 && lost_reliability >= 0 &&
         lost_reliability < 1 && max_ray_gap_m > 0 && max_turn_deg > 0 && robust.Check() &&
         recovery_min_eye_px > 4 && recovery_max_eye_px > recovery_min_eye_px &&
         recovery_scales >= 1 && recovery_min_ncc > -1 && recovery_min_ncc < 1 &&
         recovery_reliability >= lost_reliability && recovery_reliability < 1 && refine.Check();
}

FaceTracker::FaceTracker(FaceModel model, FaceTrackerOptions options)
    : model_(std::move(model)), options_(options) {
  const std::string problem = model_.Problem();
  THROW_CHECK_MSG(problem.empty(), "face tracker: invalid face model: " << problem);
  THROW_CHECK_MSG(options_.Check(), "face tracker: options out of range");
  for (const auto& f : model_.features) model_points_.push_back(f.position_m);
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    normals_[f] = PatchNormal(model_.features[f]);
    const FaceFeatureModel& fm = model_.features[f];
    masks_[f] = fm.mask.empty() ? cv::Mat(fm.patch.size(), CV_8UC1, cv::Scalar(255)) : fm.mask;
  }
  template_eye_px_ = (model_.face_template_features_px[kLeftEyeOuter] -
                      model_.face_template_features_px[kRightEyeOuter])
                         .norm();
  THROW_CHECK_MSG(template_eye_px_ > 2, "face tracker: the face template is too small");
}

void FaceTracker::ResetTilts() {
  for (int f = 0; f < kNumFaceFeatures; ++f) normals_[f] = PatchNormal(model_.features[f]);
}

void FaceTracker::StartAt(const Eigen::Isometry3d& world_from_model) {
  pose_ = world_from_model;
  pose_valid_once_ = true;
  ResetTilts();
  state_ = FaceTrackState::kTracking;
}

int FaceTracker::AnchorModel(const cv::Mat& left, const cv::Mat& right,
                             const StereoCameras& cameras) {
  THROW_CHECK_MSG(state_ == FaceTrackState::kTracking, "face tracker: AnchorModel before StartAt");
  const Eigen::Isometry3d start = pose_;
  const FaceTrackResult r = Track(ToGrey(left), ToGrey(right), cameras);
  pose_ = start;
  ResetTilts();
  if (!r.pose_valid) return 0;
  int moved = 0;
  const Eigen::Isometry3d model_from_world = start.inverse();
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    const FaceTrackFeature& t = r.features[f];
    if (!t.inlier || !(t.weight > 0)) continue;
    const Eigen::Vector3d p = model_from_world * t.match.point_m;
    // Farther than a sub-pixel bias can move it: a different spot, not the same one re-measured.
    if ((p - model_.features[f].position_m).norm() > kMaxAnchorShiftM) continue;
    model_.features[f].position_m = p;
    model_points_[f] = model_.features[f].position_m;
    ++moved;
  }
  return moved;
}

void FaceTracker::HintLastPose(const Eigen::Isometry3d& world_from_model) {
  if (state_ == FaceTrackState::kTracking) return;
  pose_ = world_from_model;
  pose_valid_once_ = true;
}

void FaceTracker::Lose() {
  if (state_ == FaceTrackState::kTracking) state_ = FaceTrackState::kSearching;
}

FaceTrackResult FaceTracker::Process(const cv::Mat& left, const cv::Mat& right,
                                     const StereoCameras& cameras) {
  THROW_CHECK_MSG(
      !left.empty() && !right.empty() && left.depth() == CV_8U && right.depth() == CV_8U,
      "face tracker: needs two 8-bit images");
  const cv::Mat lg = ToGrey(left), rg = ToGrey(right);
  if (state_ == FaceTrackState::kTracking) {
    FaceTrackResult r = Track(lg, rg, cameras);
    if (r.pose_valid) return r;
    state_ = FaceTrackState::kSearching;
    r.state = state_;
    return r;
  }
  return Recover(lg, rg, cameras);
}

bool FaceTracker::Fit(const StereoCameras& cameras, FaceTrackResult* r) const {
  std::vector<Eigen::Vector3d> measured(kNumFaceFeatures, Eigen::Vector3d::Zero());
  std::vector<double> weights(kNumFaceFeatures, 0.0);
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    FaceTrackFeature& feature = r->features[f];
    const StereoFeature& m = feature.match;
    const bool usable = feature.predicted && m.left_ncc >= options_.min_feature_ncc &&
                        m.right_ncc >= options_.min_feature_ncc &&
                        m.ray_gap_m <= options_.max_ray_gap_m && m.point_m.allFinite();
    feature.weight = usable ? m.left_ncc * m.right_ncc : 0.0;
    if (usable) measured[f] = m.point_m;
    weights[f] = feature.weight;
  }
  const auto fit = FitRigidPoseRobust(model_points_, measured, weights, options_.robust);
  r->reliability = 0.0;
  if (!fit) return false;
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    r->features[f].inlier = fit->inlier[f];
    if (fit->inlier[f]) r->reliability += r->features[f].weight / kNumFaceFeatures;
  }
  r->world_from_model = fit->fit.target_from_model;
  r->fit_rms_m = fit->fit.weighted_rms_m;
  if (options_.refine_on_pixels) {
    std::vector<StereoPoseObservation> obs;
    for (int f = 0; f < kNumFaceFeatures; ++f) {
      if (!fit->inlier[f] || !(r->features[f].weight > 0)) continue;
      const StereoFeature& m = r->features[f].match;
      obs.push_back({model_points_[f], m.left_px, m.right_px, r->features[f].weight});
    }
    if (const auto refined = RefinePoseStereo(cameras, obs, r->world_from_model, options_.refine))
      r->world_from_model = refined->world_from_model;
  }
  return true;
}

FaceTrackResult FaceTracker::Track(const cv::Mat& lg, const cv::Mat& rg,
                                   const StereoCameras& cameras) {
  FaceTrackResult r;
  r.state = FaceTrackState::kTracking;
  const Eigen::Matrix3d rot = pose_.linear();
  const auto eye_l = cameras.Project(Eye::kLeft, pose_ * model_points_[kLeftEyeOuter]);
  const auto eye_r = cameras.Project(Eye::kLeft, pose_ * model_points_[kRightEyeOuter]);
  const double eye_px = eye_l && eye_r ? (*eye_l - *eye_r).norm() : 0.0;
  const int radius =
      std::max(3, static_cast<int>(std::lround(options_.search_eye_fraction * eye_px)));
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    FaceTrackFeature& out = r.features[f];
    const FaceFeatureModel& fm = model_.features[f];
    const Eigen::Vector3d p = pose_ * fm.position_m;
    const auto lp = cameras.Project(Eye::kLeft, p);
    const auto rp = cameras.Project(Eye::kRight, p);
    const auto jl = cameras.ProjectionJacobian(Eye::kLeft, p);
    const auto jr = cameras.ProjectionJacobian(Eye::kRight, p);
    if (!lp || !rp || !jl || !jr || !Inside(lg, *lp, 2) || !Inside(rg, *rp, 2)) continue;
    out.predicted = true;
    out.left_predicted_px = *lp;
    out.right_predicted_px = *rp;
    // The patch warped into the left view on its current plane and on planes tilted about the
    // model's x and y axes; the best correlation wins (and keeps its tilt).
    const Eigen::Vector3d acquired = PatchNormal(fm);
    std::vector<Eigen::Vector3d> tilts = {normals_[f]};
    if (options_.tilt_step_deg > 0) {
      const double step = options_.tilt_step_deg * M_PI / 180.0;
      for (const Eigen::Vector3d& axis : {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()})
        for (double sign : {-1.0, 1.0}) {
          const Eigen::Vector3d n = Eigen::AngleAxisd(sign * step, axis) * normals_[f];
          if (std::acos(std::clamp(n.dot(acquired), -1.0, 1.0)) <=
              options_.max_tilt_deg * M_PI / 180.0)
            tilts.push_back(n);
        }
    }
    std::optional<TemplateMatch> ml;
    cv::Mat mask_l;
    const cv::Mat& full_mask = masks_[f];
    for (std::size_t c = 0; c < tilts.size(); ++c) {
      const Eigen::Matrix2d a_l = *jl * rot * AxesOnPlane(fm, tilts[c]);  // left px per patch px
      if (!(std::abs(a_l.determinant()) > 1e-4)) continue;
      const Eigen::Matrix2d inv = a_l.inverse();
      const int side = WarpedSide(fm.patch.cols, a_l);
      const cv::Mat templ = SamplePatch(fm.patch, PatchCentre(fm.patch), inv, side);
      // Outside the stored patch the warped template has no data: masked out as well.
      const cv::Mat mask = SampleMask(full_mask, PatchCentre(fm.patch), inv, side);
      // The current tilt searches the whole window; the others only around its match.
      const auto m = c == 0 ? MatchNear(lg, templ, *lp, radius, mask)
                            : (ml ? MatchNear(lg, templ, ml->centre_px, 2, mask) : std::nullopt);
      // A new tilt must beat the current one clearly, or noise would make it wander.
      if (!m || (ml && m->ncc <= ml->ncc + 0.005)) continue;
      ml = m;
      mask_l = mask;
      if (c > 0) normals_[f] = tilts[c];
    }
    // Without evidence (a view close to the acquisition's) the tilt relaxes back.
    normals_[f] = (normals_[f] + options_.tilt_relax * (acquired - normals_[f])).normalized();
    if (!ml) continue;
    // The stereo match: the found left patch as the right camera sees the acquired plane (the
    // left-view tilt search cannot tell the horizontal slant the baseline depends on).
    const Eigen::Matrix<double, 3, 2> base_axes = rot * AxesOnPlane(fm, acquired);
    const Eigen::Matrix2d a_l = *jl * base_axes, a_r = *jr * base_axes;
    if (!(std::abs(a_l.determinant()) > 1e-4) || !(std::abs(a_r.determinant()) > 1e-4)) continue;
    const Eigen::Matrix2d b = a_r * a_l.inverse();  // right px per left px
    const Eigen::Matrix2d b_inv = b.inverse();
    const int side_r = WarpedSide(mask_l.cols, b);
    const cv::Mat templ_r = SamplePatch(lg, ml->centre_px, b_inv, side_r);
    const cv::Mat mask_r = SampleMask(mask_l, PatchCentre(mask_l), b_inv, side_r);
    const Eigen::Vector2d right_guess = *rp + b * (ml->centre_px - *lp);
    auto mr = MatchNear(rg, templ_r, right_guess, options_.stereo_radius_px, mask_r);
    if (!mr) continue;
    // The disparity carries the depth (12 mm per px at 1.1 m, zoom 2.7): refined by Lucas-Kanade
    // from the correlation peak (docs/face_tracking.md for what it measured).
    if (options_.stereo_refine_lk) {
      const cv::Mat templ_f = SamplePatchFloat(lg, ml->centre_px, b_inv, side_r);
      if (const auto p = RefineTranslation(rg, templ_f, mask_r, mr->centre_px, 1.0))
        mr->centre_px = *p;
    }

    out.match.left_px = ml->centre_px;
    out.match.left_ncc = ml->ncc;
    out.match.right_px = mr->centre_px;
    out.match.right_ncc = mr->ncc;
    const auto tri = cameras.Triangulate(ml->centre_px, mr->centre_px);
    if (!tri) continue;
    out.match.point_m = tri->point;
    out.match.ray_gap_m = tri->max_ray_distance_m;
    out.match.valid = true;
  }
  const bool fitted = Fit(cameras, &r);
  const double turned_deg =
      Eigen::AngleAxisd(rot.transpose() * r.world_from_model.linear()).angle() * 180.0 / M_PI;
  if (fitted && r.reliability >= options_.lost_reliability && turned_deg <= options_.max_turn_deg) {
    r.pose_valid = true;
    pose_ = r.world_from_model;
    pose_valid_once_ = true;
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (const auto& m : model_points_) {
      const auto px = cameras.Project(Eye::kLeft, pose_ * m);
      if (!px) continue;
      lo = lo.cwiseMin(*px);
      hi = hi.cwiseMax(*px);
    }
    if (lo.x() <= hi.x())
      r.face_box_left =
          cv::Rect(cv::Point(static_cast<int>(lo.x()), static_cast<int>(lo.y())),
                   cv::Point(static_cast<int>(hi.x()) + 1, static_cast<int>(hi.y()) + 1));
  }
  return r;
}

std::optional<FaceTrackResult> FaceTracker::TryTrackFrom(const Eigen::Isometry3d& start,
                                                         const cv::Mat& lg, const cv::Mat& rg,
                                                         const StereoCameras& cameras) {
  const Eigen::Isometry3d last = pose_;
  pose_ = start;
  state_ = FaceTrackState::kTracking;
  // The tilts are evidence from the frames before the loss, from a view that has since changed:
  // a recovery starts from the acquired planes (measured: three_objects rotation RMSE 1.60 -> 1.38
  // deg over seeds 1-8, docs/face_tracking.md).
  ResetTilts();
  FaceTrackResult tracked = Track(lg, rg, cameras);
  if (tracked.pose_valid && tracked.reliability >= options_.recovery_reliability) {
    tracked.recovered = true;
    return tracked;
  }
  pose_ = last;
  state_ = FaceTrackState::kSearching;
  return std::nullopt;
}

FaceTrackResult FaceTracker::Recover(const cv::Mat& lg, const cv::Mat& rg,
                                     const StereoCameras& cameras) {
  FaceTrackResult r;
  r.state = state_;
  // 0. Where it was last tracked (or hinted): a seated person's face is usually still there when
  //    the head comes back to it after looking away.
  if (pose_valid_once_) {
    if (auto tracked = TryTrackFrom(pose_, lg, rg, cameras)) return *tracked;
  }
  // 1. The whole-face template over the left image at several scales.
  double best = -2.0, best_k = 1.0;
  cv::Point best_loc;
  const int n = options_.recovery_scales;
  for (int i = 0; i < n; ++i) {
    const double eye_px = options_.recovery_min_eye_px *
                          std::pow(options_.recovery_max_eye_px / options_.recovery_min_eye_px,
                                   n > 1 ? static_cast<double>(i) / (n - 1) : 0.0);
    const double k = eye_px / template_eye_px_;  // image px per template px
    cv::Mat scaled;
    cv::resize(lg, scaled, cv::Size(), 1.0 / k, 1.0 / k, k > 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    if (scaled.cols < model_.face_template.cols + 2 || scaled.rows < model_.face_template.rows + 2)
      continue;
    cv::Mat response;
    cv::matchTemplate(scaled, model_.face_template, response, cv::TM_CCOEFF_NORMED);
    cv::patchNaNs(response, -2.0);
    double v = 0;
    cv::Point loc;
    cv::minMaxLoc(response, nullptr, &v, nullptr, &loc);
    if (v > best) {
      best = v;
      best_k = k;
      best_loc = loc;
    }
  }
  if (best < options_.recovery_min_ncc) return r;
  // 2. Each feature near where the template puts it, then along its epipolar line.
  const double eye_px = template_eye_px_ * best_k;
  const double depth = cameras.left.fx * model_.OuterEyeDistanceM() / eye_px;
  {
    Eigen::Vector2d eyes = Eigen::Vector2d::Zero();
    for (int f : {kRightEyeOuter, kRightEyeInner, kLeftEyeInner, kLeftEyeOuter})
      eyes += 0.25 *
              (Eigen::Vector2d(best_loc.x, best_loc.y) + model_.face_template_features_px[f]) *
              best_k;
    if (const auto ray = cameras.RayThrough(Eye::kLeft, eyes)) {
      const double cos_a = ray->direction.dot(cameras.world_from_left.linear().col(2));
      if (cos_a > 0.1) r.face_guess_m = ray->origin + ray->direction * depth / cos_a;
    }
  }
  const Eigen::Vector3d cameras_mid = cameras.Midpoint();
  // 2a. The head seldom turns much while the face is out of sight: try tracking from the last
  //     orientation, the face moved to where the template found it at the last range (the
  //     template's scale steps are coarse, and the stereo search is only +-2 px).
  if (r.face_guess_m && pose_valid_once_) {
    const double range = (pose_.translation() - cameras_mid).norm();
    Eigen::Isometry3d resume = pose_;
    resume.translation() = cameras_mid + range * (*r.face_guess_m - cameras_mid).normalized();
    if (auto tracked = TryTrackFrom(resume, lg, rg, cameras)) {
      tracked->face_guess_m = r.face_guess_m;
      return *tracked;
    }
  }
  const int radius = std::max(3, static_cast<int>(std::lround(0.12 * eye_px)));
  FaceAcquisitionOptions stereo;
  stereo.min_stereo_ncc = options_.min_feature_ncc;
  stereo.max_ray_gap_m = options_.max_ray_gap_m;
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    FaceTrackFeature& out = r.features[f];
    const FaceFeatureModel& fm = model_.features[f];
    const Eigen::Vector2d guess =
        (Eigen::Vector2d(best_loc.x, best_loc.y) + model_.face_template_features_px[f]) * best_k;
    if (!Inside(lg, guess, 2)) continue;
    out.predicted = true;
    out.left_predicted_px = guess;
    const double s = fm.u_axis_m.norm() / (depth / cameras.left.fx);  // image px per patch px
    const Eigen::Matrix2d a = s * Eigen::Matrix2d::Identity();
    const int side = WarpedSide(fm.patch.cols, a);
    const cv::Mat templ = SamplePatch(fm.patch, PatchCentre(fm.patch), a.inverse(), side);
    const cv::Mat mask = SampleMask(fm.mask, PatchCentre(fm.patch), a.inverse(), side);
    const auto ml = MatchNear(lg, templ, guess, radius, mask);
    if (!ml) continue;
    StereoFeature m = MatchAlongEpipolar(lg, rg, cameras, ml->centre_px, side, mask, 0.6 * depth,
                                         1.6 * depth, stereo);
    if (m.right_ncc <= -1.5) continue;
    m = RefineStereoMatch(lg, rg, cameras, m, (cameras_mid - m.point_m).normalized(), side, mask, 2,
                          stereo);
    m.left_ncc = ml->ncc;
    out.match = m;
    out.right_predicted_px = m.right_px;
  }
  if (!Fit(cameras, &r) || r.reliability < options_.recovery_reliability) return r;
  // 3. Resume, and track this same frame from the recovered pose for the warped matches.
  pose_ = r.world_from_model;
  state_ = FaceTrackState::kTracking;
  FaceTrackResult tracked = Track(lg, rg, cameras);
  if (!tracked.pose_valid) {
    state_ = FaceTrackState::kSearching;
    tracked.state = state_;
    return tracked;
  }
  tracked.recovered = true;
  return tracked;
}

}  // namespace ag
