// Monocular face tracking (issue 7, "one camera"): for single cameras and videos, and as the
// fallback when only one camera sees the face. The same six features: found by dlib, tracked in
// 2-D by NCC with templates cut at the first detection (rescaled and rotated with the face's
// in-plane similarity since then), and the head pose from the model's 3-D coordinates by PnP
// (OpenCV's iterative solver, seeded with the last pose). Without a stereo model the 3-D
// coordinates of an average adult face stand in (GenericFaceModelPoints). Lost (mean correlation
// below a threshold, or PnP failing) -> searching with dlib on every frame. Not thread-safe.
#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/geometry/camera_model.h"
#include "core/vision/face_acquisition.h"
#include "core/vision/face_tracker.h"

namespace ag {

// Six feature positions (model frame, m) of an adult face: outer eye corners 9 cm apart, inner
// 3.7 cm, the outer 1.5 cm behind the inner; mouth corners 6.8 cm apart, 5.7 cm below the eyes
// (the simulator's photographed face as its stereo model measures it, symmetrised).
std::array<Eigen::Vector3d, kNumFaceFeatures> GenericFaceModelPoints();

struct MonoFaceTrackerOptions {
  double patch_eye_fraction = 0.3;  // template side / outer-eye distance at detection
  int min_patch_side_px = 9;
  double search_eye_fraction = 0.2;  // search radius / outer-eye distance
  double lost_ncc = 0.55;            // mean correlation below this: lost
  double min_feature_ncc = 0.4;      // a feature below this is left out of the pose
  int redetect_every_frames = 10;    // dlib re-anchors the features this often ...
  double redetect_below_ncc = 0.8;   // ... and whenever the mean correlation is below this
  FaceAcquisitionOptions detection;  // dlib upsampling
  bool Check() const;
};

struct MonoFaceResult {
  FaceTrackState state = FaceTrackState::kInitialising;
  bool pose_valid = false;
  std::array<Eigen::Vector2d, kNumFaceFeatures> px;  // tracked features
  std::array<double, kNumFaceFeatures> ncc{};
  cv::Rect face_box;
  Eigen::Isometry3d camera_from_model = Eigen::Isometry3d::Identity();  // OpenCV camera frame
  // Head rotation relative to facing the camera squarely (deg): yaw positive when the face turns
  // toward the image's right, pitch positive when it tilts up, roll positive clockwise in the
  // image.
  double yaw_deg = 0.0, pitch_deg = 0.0, roll_deg = 0.0;
  double confidence = 0.0;  // mean correlation of the six features, 0..1
  bool detected = false;    // dlib (re)detected the face on this frame
};

class MonoFaceTracker {
 public:
  // `model_points`: the features' 3-D coordinates (a stereo FaceModel's, or the generic face).
  MonoFaceTracker(const CameraIntrinsics& intrinsics,
                  const std::array<Eigen::Vector3d, kNumFaceFeatures>& model_points,
                  const FaceLandmarkDetector* detector, MonoFaceTrackerOptions options = {});
  MonoFaceResult Process(const cv::Mat& image);

 private:
  bool Detect(const cv::Mat& grey, const cv::Mat& image, MonoFaceResult* r);
  bool Solve(MonoFaceResult* r);

  CameraIntrinsics k_;
  std::array<Eigen::Vector3d, kNumFaceFeatures> model_;
  const FaceLandmarkDetector* detector_;
  MonoFaceTrackerOptions options_;
  FaceTrackState state_ = FaceTrackState::kInitialising;
  std::array<cv::Mat, kNumFaceFeatures> patches_;
  std::array<Eigen::Vector2d, kNumFaceFeatures> ref_px_, last_px_;  // at detection, last frame
  std::optional<Eigen::Isometry3d> last_pose_;
  int since_detection_ = 0;
};

}  // namespace ag
