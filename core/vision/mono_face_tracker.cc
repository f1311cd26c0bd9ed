#include "core/vision/mono_face_tracker.h"

#include <cmath>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include "core/util/check.h"
#include "core/vision/template_match.h"

namespace ag {

std::array<Eigen::Vector3d, kNumFaceFeatures> GenericFaceModelPoints() {
  // Model frame (face_model.h): x toward the person's left, y up, z out of the face; origin at
  // the eye corners' mean (so the eye corners' z average to 0).
  return {Eigen::Vector3d(-0.045, 0.0, -0.0075), Eigen::Vector3d(-0.0185, 0.0, 0.0075),
          Eigen::Vector3d(0.0185, 0.0, 0.0075),  Eigen::Vector3d(0.045, 0.0, -0.0075),
          Eigen::Vector3d(-0.034, -0.057, 0.0),  Eigen::Vector3d(0.034, -0.057, 0.0)};
}

bool MonoFaceTrackerOptions::Check() const {
  return redetect_every_frames >= 1 && patch_eye_fraction > 0 && min_patch_side_px >= 5 &&
         min_patch_side_px % 2 == 1 && search_eye_fraction > 0 && lost_ncc > -1 && lost_ncc < 1 &&
         min_feature_ncc < 1 && detection.Check();
}

MonoFaceTracker::MonoFaceTracker(const CameraIntrinsics& intrinsics,
                                 const std::array<Eigen::Vector3d, kNumFaceFeatures>& model_points,
                                 const FaceLandmarkDetector* detector,
                                 MonoFaceTrackerOptions options)
    : k_(intrinsics), model_(model_points), detector_(detector), options_(options) {
  THROW_CHECK_MSG(detector_ != nullptr, "monocular face tracker: needs a detector");
  THROW_CHECK_MSG(k_.Check(), "monocular face tracker: invalid intrinsics");
  THROW_CHECK_MSG(options_.Check(), "monocular face tracker: options out of range");
}

bool MonoFaceTracker::Detect(const cv::Mat& grey, const cv::Mat& image, MonoFaceResult* r) {
  const auto found = DetectFaceFeatures(image, *detector_, options_.detection);
  if (!found) return false;
  const double eye_px = (found->px[kLeftEyeOuter] - found->px[kRightEyeOuter]).norm();
  int side = static_cast<int>(std::lround(options_.patch_eye_fraction * eye_px)) | 1;
  side = std::max(side, options_.min_patch_side_px);
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    patches_[f] = SamplePatch(grey, found->px[f], Eigen::Matrix2d::Identity(), side);
    ref_px_[f] = last_px_[f] = r->px[f] = found->px[f];
    r->ncc[f] = 1.0;
  }
  r->detected = true;
  since_detection_ = 0;
  return true;
}

bool MonoFaceTracker::Solve(MonoFaceResult* r) {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    if (r->ncc[f] < options_.min_feature_ncc) continue;
    object.emplace_back(model_[f].x(), model_[f].y(), model_[f].z());
    image.emplace_back(r->px[f].x(), r->px[f].y());
  }
  if (object.size() < 4) return false;
  const cv::Matx33d camera(k_.fx, 0, k_.cx, 0, k_.fy, k_.cy, 0, 0, 1);
  const cv::Vec4d distortion(k_.k1, 0, 0, 0);
  cv::Mat rvec, tvec;
  bool guess = false;
  if (last_pose_) {
    cv::Mat rot;
    cv::eigen2cv(Eigen::Matrix3d(last_pose_->linear()), rot);
    cv::Rodrigues(rot, rvec);
    cv::eigen2cv(Eigen::Vector3d(last_pose_->translation()), tvec);
    guess = true;
  } else {
    // A face seen frontally at the depth its eye distance implies.
    const double eye_px = (r->px[kLeftEyeOuter] - r->px[kRightEyeOuter]).norm();
    const double z =
        k_.fx * (model_[kLeftEyeOuter] - model_[kRightEyeOuter]).norm() / std::max(eye_px, 1.0);
    // Facing the camera squarely: the person's left (model x) on the image's right (camera +x),
    // up (model y) up the image (camera -y), the face's normal toward the camera (camera -z):
    // RotX(pi).
    rvec = (cv::Mat_<double>(3, 1) << M_PI, 0, 0);
    const Eigen::Vector2d c = 0.5 * (r->px[kLeftEyeOuter] + r->px[kRightEyeOuter]);
    tvec = (cv::Mat_<double>(3, 1) << (c.x() - k_.cx) * z / k_.fx, (c.y() - k_.cy) * z / k_.fy, z);
    guess = true;
  }
  if (!cv::solvePnP(object, image, camera, distortion, rvec, tvec, guess, cv::SOLVEPNP_ITERATIVE))
    return false;
  cv::Mat rot;
  cv::Rodrigues(rvec, rot);
  Eigen::Matrix3d r_e;
  Eigen::Vector3d t_e;
  cv::cv2eigen(rot, r_e);
  cv::cv2eigen(tvec, t_e);
  if (!r_e.allFinite() || !t_e.allFinite() || !(t_e.z() > 0)) return false;
  r->camera_from_model.linear() = r_e;
  r->camera_from_model.translation() = t_e;
  last_pose_ = r->camera_from_model;
  // The face's normal (model z) in the camera frame: (0, 0, -1) when facing the camera; the
  // model's x axis: (1, 0, 0) when upright.
  const Eigen::Vector3d n = r_e.col(2);
  r->yaw_deg = std::atan2(n.x(), -n.z()) * 180.0 / M_PI;
  r->pitch_deg = std::atan2(-n.y(), std::hypot(n.x(), n.z())) * 180.0 / M_PI;
  const Eigen::Vector3d x = r_e.col(0);
  r->roll_deg = std::atan2(x.y(), x.x()) * 180.0 / M_PI;
  return true;
}

MonoFaceResult MonoFaceTracker::Process(const cv::Mat& image) {
  THROW_CHECK_MSG(!image.empty() && image.depth() == CV_8U, "face tracker: needs an 8-bit image");
  const cv::Mat grey = ToGrey(image);
  MonoFaceResult r;
  bool ok = false;
  if (state_ == FaceTrackState::kTracking) {
    // The in-plane similarity from the detection to the last frame (outer eye corners) rescales
    // and rotates the templates.
    const Eigen::Vector2d a0 = ref_px_[kLeftEyeOuter] - ref_px_[kRightEyeOuter];
    const Eigen::Vector2d a1 = last_px_[kLeftEyeOuter] - last_px_[kRightEyeOuter];
    const double scale = a1.norm() / std::max(a0.norm(), 1e-6);
    const double angle = std::atan2(a1.y(), a1.x()) - std::atan2(a0.y(), a0.x());
    const Eigen::Matrix2d sim = scale * Eigen::Rotation2Dd(angle).toRotationMatrix();
    const int radius =
        std::max(3, static_cast<int>(std::lround(options_.search_eye_fraction * a1.norm())));
    double sum = 0;
    for (int f = 0; f < kNumFaceFeatures; ++f) {
      const cv::Mat& p = patches_[f];
      const Eigen::Vector2d c((p.cols - 1) / 2.0, (p.rows - 1) / 2.0);
      const int side = WarpedSide(p.cols, sim);
      const cv::Mat templ = SamplePatch(p, c, sim.inverse(), side);
      const cv::Mat mask =
          SampleMask(cv::Mat(p.size(), CV_8UC1, cv::Scalar(255)), c, sim.inverse(), side);
      const auto m = MatchNear(grey, templ, last_px_[f], radius, mask);
      r.px[f] = m ? m->centre_px : last_px_[f];
      r.ncc[f] = m ? m->ncc : -1.0;
      sum += std::max(0.0, r.ncc[f]);
    }
    r.confidence = sum / kNumFaceFeatures;
    ok = r.confidence >= options_.lost_ncc && Solve(&r);
    if (!ok) state_ = FaceTrackState::kSearching;
    // Templates cut from one view drift as the head turns: dlib re-anchors them every few frames
    // and whenever the correlation sags.
    if (ok && (++since_detection_ >= options_.redetect_every_frames ||
               r.confidence < options_.redetect_below_ncc)) {
      MonoFaceResult again;
      if (Detect(grey, image, &again) && Solve(&again)) {
        again.confidence = r.confidence;
        r = again;
      }
    }
  }
  if (!ok) {
    r = MonoFaceResult();
    if (Detect(grey, image, &r) && Solve(&r)) {
      ok = true;
      r.confidence = 1.0;
    }
  }
  if (ok) {
    state_ = FaceTrackState::kTracking;
    last_px_ = r.px;
    r.pose_valid = true;
    Eigen::Vector2d lo = r.px[0], hi = r.px[0];
    for (const auto& p : r.px) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double w = hi.x() - lo.x();
    // The features' box widened to the face: about 1.6 times the eye span, from the brows down.
    r.face_box = cv::Rect(static_cast<int>(lo.x() - 0.3 * w), static_cast<int>(lo.y() - 0.5 * w),
                          static_cast<int>(1.6 * w), static_cast<int>(hi.y() - lo.y() + 0.9 * w));
  } else if (state_ != FaceTrackState::kInitialising) {
    state_ = FaceTrackState::kSearching;
  }
  r.state = state_;
  return r;
}

}  // namespace ag
