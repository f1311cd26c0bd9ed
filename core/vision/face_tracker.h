// The stereo face tracker of the face-tracking paper (section 3.2, Fig. 4), per frame:
//  1. predict each feature from the last pose and project it into both images;
//  2. search its model patch, warped into the left view by the predicted pose (scale, rotation,
//     foreshortening), in a small window: correlation c1;
//  3. stereo-match the found left patch, warped into the right view, near its predicted right
//     position: correlation c2; triangulate;
//  4. fit the 6-DOF pose minimising sum w_i |R m_i + t - p_i|^2 with w_i = c1 c2 (the virtual
//     springs, solved in closed form, with outlier rejection);
//  5. the reprojected model sets the next frame's search windows;
//  6. reliability (the mean of the six w_i) below a threshold: lost. Recovery searches the
//     low-resolution whole-face template over the left image at several scales, matches the
//     features in windows around where the template puts them and along their epipolar lines,
//     fits the pose and resumes when reliable.
// The paper searched the right image first; the model here is acquired from the left image, so
// the left is searched first. Not thread-safe; one per camera pair.
#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/estimation/pose_fit.h"
#include "core/estimation/stereo_pose_refine.h"
#include "core/geometry/stereo_cameras.h"
#include "core/vision/face_acquisition.h"
#include "core/vision/face_model.h"

namespace ag {

enum class FaceTrackState { kInitialising, kTracking, kSearching };
const char* FaceTrackStateName(FaceTrackState state);

struct FaceTrackerOptions {
  // Feature search window half-size, as a fraction of the predicted outer-eye distance in px (at
  // 60 px between the eyes: 9 px, a head turning at 80 deg/s at 30 Hz). At least 3 px.
  double search_eye_fraction = 0.15;
  int stereo_radius_px = 2;  // the stereo search around the predicted right position
  // The stereo match's sub-pixel position refined by Lucas-Kanade (RefineTranslation) from the
  // correlation peak's quadratic.
  bool stereo_refine_lk = true;
  double min_feature_ncc = 0.5;   // c1 or c2 below this: the feature gets no weight
  double lost_reliability = 0.3;  // mean c1 c2 over the six below this: lost
  double max_ray_gap_m = 0.005;   // rays farther apart than this: not one point
  // A fitted pose turned farther than this from the frame's start pose is a false fit (a head
  // turns at most ~300 deg/s, 10 deg a frame at 30 Hz): the frame counts as lost.
  double max_turn_deg = 25.0;
  RobustPoseOptions robust;
  // After the spring fit, refine the pose on the inliers' pixels in both images (the
  // maximum-likelihood pose; stereo_pose_refine.h). Off: the spring fit alone.
  bool refine_on_pixels = true;
  StereoPoseRefineOptions refine;
  // Each patch lies on a local plane. Its tilt cannot be known from the acquisition view, and a
  // wrong tilt mis-warps the patch once the head turns (a 20 deg error shifts the match ~2 px at
  // 60 px between the eyes). Each frame also tries the plane tilted by this angle about the model's
  // x and y axes and keeps the tilt that correlates best (0 turns the search off). At most
  // max_tilt_deg from the acquired plane.
  double tilt_step_deg = 5.0;
  double max_tilt_deg = 45.0;
  double tilt_relax = 0.05;  // per frame, the fraction by which the tilt returns to the acquired
  // Recovery: the whole-face template is searched at scales putting the outer eye corners this
  // many px apart (geometric steps), and accepted at this correlation.
  double recovery_min_eye_px = 14.0;
  double recovery_max_eye_px = 140.0;
  int recovery_scales = 10;
  double recovery_min_ncc = 0.5;
  double recovery_reliability = 0.45;  // stricter than lost_reliability: resume only when sure
  bool Check() const;
};

struct FaceTrackFeature {
  bool predicted = false;  // the prediction lay in both images
  Eigen::Vector2d left_predicted_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d right_predicted_px = Eigen::Vector2d::Zero();
  StereoFeature match;  // left_ncc = c1, right_ncc = c2
  double weight = 0.0;  // c1 c2, or 0 when unusable
  bool inlier = false;  // used by the pose fit
};

struct FaceTrackResult {
  FaceTrackState state = FaceTrackState::kInitialising;
  bool pose_valid = false;
  Eigen::Isometry3d world_from_model = Eigen::Isometry3d::Identity();
  double reliability = 0.0;  // mean of the six weights
  double fit_rms_m = 0.0;    // weighted residual of the pose fit
  std::array<FaceTrackFeature, kNumFaceFeatures> features;
  cv::Rect face_box_left;  // the reprojected features' box (empty when not tracking)
  bool recovered = false;  // this frame resumed tracking after a search
  // While searching: where the whole-face template put the eyes' midpoint (world; depth from the
  // template's scale), when it matched. Lets the head keep the face in view and zoom in on it.
  std::optional<Eigen::Vector3d> face_guess_m;
};

class FaceTracker {
 public:
  explicit FaceTracker(FaceModel model, FaceTrackerOptions options = {});

  // Starts tracking at a pose (the acquisition's world_from_model).
  void StartAt(const Eigen::Isometry3d& world_from_model);
  // Measures the features on a frame at the tracker's current pose, with this tracker's own
  // search, and moves each matched inlier's 3-D point to what it measured there (in the model
  // frame at that pose; the frame stays; at most 5 mm). Called right after StartAt with the
  // acquisition frame, or with the frame just tracked (its pose is the current one). The
  // acquisition's epipolar search and the tracker's stereo match locate a feature with different
  // sub-pixel errors (0.1-0.3 px, 1-1.4 mm in depth at 1.1 m), so a still face would otherwise be
  // tracked 0.3-0.9 deg from its acquisition pose. Returns how many features moved (a feature the
  // tracker cannot match keeps its point).
  int AnchorModel(const cv::Mat& left, const cv::Mat& right, const StereoCameras& cameras);
  // Replaces the model's eyeball centres (model frame) and iris half-angles, e.g. with a
  // calibration over several frames; the features and templates stay.
  void SetEyeballs(const Eigen::Vector3d& right_m, const Eigen::Vector3d& left_m,
                   const std::array<double, 2>& iris_angle_rad) {
    model_.right_eyeball_m = right_m;
    model_.left_eyeball_m = left_m;
    model_.iris_angle_rad = iris_angle_rad;
  }
  // Forgets the pose: the next frame searches.
  void Lose();
  // While searching: where the face was last known for sure (a caller that confirms recoveries
  // over several frames hands back its last confirmed pose after a false one). The recovery
  // takes the head's orientation from it.
  void HintLastPose(const Eigen::Isometry3d& world_from_model);
  // One stereo frame (BGR or grey 8-bit) with the cameras at its exposure.
  FaceTrackResult Process(const cv::Mat& left, const cv::Mat& right, const StereoCameras& cameras);

  FaceTrackState State() const { return state_; }
  const FaceModel& Model() const { return model_; }
  const FaceTrackerOptions& Options() const { return options_; }

 private:
  FaceTrackResult Track(const cv::Mat& lg, const cv::Mat& rg, const StereoCameras& cameras);
  // Tracks this frame from `start`; the result when reliable enough to resume, else nullopt with
  // the pose and state as they were.
  std::optional<FaceTrackResult> TryTrackFrom(const Eigen::Isometry3d& start, const cv::Mat& lg,
                                              const cv::Mat& rg, const StereoCameras& cameras);
  FaceTrackResult Recover(const cv::Mat& lg, const cv::Mat& rg, const StereoCameras& cameras);
  // Every patch back on the plane it was acquired on (no tilt).
  void ResetTilts();
  // Fits the pose to the features' matches; fills pose, weights, reliability.
  bool Fit(const StereoCameras& cameras, FaceTrackResult* result) const;

  FaceModel model_;
  FaceTrackerOptions options_;
  FaceTrackState state_ = FaceTrackState::kInitialising;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
  bool pose_valid_once_ = false;  // pose_ has been a tracked (or given) pose
  std::vector<Eigen::Vector3d> model_points_;
  std::array<Eigen::Vector3d, kNumFaceFeatures> normals_;  // per-patch plane normals, model frame
  std::array<cv::Mat, kNumFaceFeatures> masks_;            // the patches' masks, all-255 where none
  double template_eye_px_ = 0.0;  // outer-eye distance in the face template
};

}  // namespace ag
