// Facial model acquisition (the stereo face-tracking paper, section 3.1): find the six features in
// the left image (automatically with dlib's HOG detector and 68-landmark predictor, or at points an
// operator clicked), cut a patch around each, stereo-match each patch along its epipolar line in
// the right image, triangulate, and express everything in a model frame built from the features
// (face_model.h). The result says why when it fails (no face, a feature without a stereo match, a
// shape no face has). Not thread-safe only through the detector (one per thread).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/geometry/stereo_cameras.h"
#include "core/vision/face_landmarks.h"
#include "core/vision/face_model.h"

namespace ag {

struct FaceAcquisitionOptions {
  double patch_eye_fraction = 0.3;  // patch side / outer-eye-corner distance in the left image
  int min_patch_side_px = 9;        // odd; at 320x240 and zoom 1 the eyes are ~20 px apart
  int max_patch_side_px = 41;       // odd
  int face_template_width_px = 32;  // the low-resolution whole-face template
  double min_stereo_ncc = 0.7;      // a weaker stereo match is no match
  // Small faces (outer eye corners closer than small_face_eye_px in the left image) correlate
  // worse across the cameras' view change (9 px patches of a 22 px eye distance at zoom 1: the
  // mouth corners match at 0.55-0.70); their model is a provisional one that the engine replaces
  // once it has zoomed in (vision_gaze_source.h).
  double small_face_eye_px = 35.0;
  double min_stereo_ncc_small = 0.5;
  double epipolar_band_px = 1.5;  // how far off the epipolar line a match may lie
  double min_depth_m = 0.3;       // the epipolar search covers depths min..max
  double max_depth_m = 3.0;
  double max_ray_gap_m = 0.005;  // rays passing farther apart than this are not one point
  // A feature whose stereo match lies farther than this from the median depth of the six is
  // searched again within this distance of it (a face is a few centimetres deep; at zoom 1 and
  // 1.35 m one pixel of disparity is about 2 cm).
  double max_feature_depth_spread_m = 0.08;
  // The eyeball centre lies this far behind the midpoint of its two corners (along the model's
  // -z). Adult eyeballs are ~24 mm across and the corners sit near their front.
  double eyeball_depth_m = 0.011;
  int max_upsample = 2;  // dlib's detector misses faces under ~80 px: try 2x, 4x
  // A frontal face at zoom 1 and 1-1.35 m (a 26-36 px detector box at 320x240) is at the HOG
  // detector's limit even at 4x: it scores about -0.25..+0.54 against dlib's threshold of 0,
  // depending on its sub-pixel placement, not on the sensor noise, so every attempt on a still
  // scene gives the same answer (issue 29), and the head does not zoom in before a face has been
  // found. So when nothing scores 0, the max_upsample pass keeps candidates scoring at least
  // weak_detection_score: a weak detection goes through the stereo match and the plausibility
  // check like any other (the provisional small-face model, replaced once zoomed in); when that
  // fails, its matched features still say where the face is, so the head zooms in (60 px between
  // the outer eye corners: the face scores 0.1-0.7 at upsample 0-2). 0 or more: off. The
  // re-detection after a long loss (VisionGazeSource) turns it off: the head may look anywhere.
  double weak_detection_score = -0.4;
  // The eye opening, an ellipse between an eye's two corners with these axes as fractions of the
  // corner distance, is left out of the eye-corner patches (0 height: no mask). Adult eye openings
  // are about a third as high as wide.
  // Horizontal slants (deg, about the face's vertical axis) tried for each patch's plane.
  std::vector<double> slant_candidates_deg = {-50, -35, -20, -10, 0, 10, 20, 35, 50};
  double eye_opening_width = 1.1;
  double eye_opening_height = 0.8;
  bool Check() const;
};

struct StereoFeature {
  bool valid = false;
  Eigen::Vector2d left_px = Eigen::Vector2d::Zero(), right_px = Eigen::Vector2d::Zero();
  double left_ncc = 0.0;   // c1: the template in the first image (1 at acquisition)
  double right_ncc = 0.0;  // c2: the stereo match
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // triangulated, world
  double ray_gap_m = 0.0;
};

// Why an acquisition failed, for the report and the operator (the `error` text says more).
enum class AcquisitionFailure {
  kNone,
  kBadInput,      // not two 8-bit images, options invalid, a point outside the image
  kNoFace,        // the detector found no face in the left image
  kWeakFace,      // only a weak candidate, and it did not make a model
  kFaceTooSmall,  // the face region is too small or outside the image
  kStereo,        // a feature had no stereo match in the right image
  kImplausible,   // the triangulated features are not a plausible face
};
// "none", "bad_input", "no_face", "weak_face", "face_too_small", "stereo", "implausible".
const char* AcquisitionFailureName(AcquisitionFailure failure);
// Whether an attempt that ended so had found a face in the left image: a model (kNone) or a
// failure after the detection (weak, too small, stereo, implausible).
inline bool AcquisitionFoundFace(AcquisitionFailure failure) {
  return failure != AcquisitionFailure::kNoFace && failure != AcquisitionFailure::kBadInput;
}

struct FaceAcquisition {
  std::optional<FaceModel> model;  // empty on failure, with `error` and `failure` saying why
  std::string error;
  AcquisitionFailure failure = AcquisitionFailure::kNone;
  std::array<StereoFeature, kNumFaceFeatures> features;
  Eigen::Isometry3d world_from_model = Eigen::Isometry3d::Identity();
  cv::Rect face_box_left;  // the face region in the left image (failed: the detector's box, if any)
};

// The automatic acquisition's first step on one image: dlib's best face, its six features, its
// eye outlines (landmarks 36-41, 42-47) and box; upsampling up to max_upsample times until a face
// is found. nullopt when there is none.
struct DetectedFeatures {
  std::array<Eigen::Vector2d, kNumFaceFeatures> px;
  std::array<std::vector<Eigen::Vector2d>, 2> eye_outlines_px;  // the person's right, left eye
  cv::Rect box;
  double score = 0.0;
  bool weak = false;  // scored below 0 (down to options.weak_detection_score)
};
std::optional<DetectedFeatures> DetectFaceFeatures(const cv::Mat& image,
                                                   const FaceLandmarkDetector& detector,
                                                   const FaceAcquisitionOptions& options = {});

// Automatic acquisition from one stereo pair (BGR or grey 8-bit).
FaceAcquisition AcquireFaceModel(const cv::Mat& left, const cv::Mat& right,
                                 const StereoCameras& cameras, const FaceLandmarkDetector& detector,
                                 const FaceAcquisitionOptions& options = {});

// Acquisition at given left-image feature points (the manual dialog's clicks). `face_box_left`
// may be empty: a box is then derived from the points. `acquisition` is "manual" or "automatic".
// `eye_outlines_left_px` (the person's right, left eye) outline the eye openings in the left
// image (dlib's landmarks 36-41, 42-47); without them an ellipse between each eye's corners
// stands in (eye_opening_width x eye_opening_height).
FaceAcquisition AcquireFaceModelAt(
    const cv::Mat& left, const cv::Mat& right, const StereoCameras& cameras,
    const std::array<Eigen::Vector2d, kNumFaceFeatures>& left_px, cv::Rect face_box_left,
    const std::string& acquisition, const FaceAcquisitionOptions& options,
    const std::array<std::vector<Eigen::Vector2d>, 2>& eye_outlines_left_px);
// The same without eye outlines. (An overload, not a `= {}` default: clang 14 leaves that
// default's vector constructor undefined at link time.)
FaceAcquisition AcquireFaceModelAt(
    const cv::Mat& left, const cv::Mat& right, const StereoCameras& cameras,
    const std::array<Eigen::Vector2d, kNumFaceFeatures>& left_px, cv::Rect face_box_left,
    const std::string& acquisition, const FaceAcquisitionOptions& options = {});

// The stereo match of one left-image point: its patch (side px) searched along the epipolar line
// between the depths min..max in the right image; triangulated. Grey images. Used by acquisition,
// recovery and the manual dialog's live feedback.
StereoFeature MatchAlongEpipolar(const cv::Mat& left_grey, const cv::Mat& right_grey,
                                 const StereoCameras& cameras, const Eigen::Vector2d& left_px,
                                 int patch_side_px, const cv::Mat& mask, double min_depth_m,
                                 double max_depth_m, const FaceAcquisitionOptions& options = {});

// Refines a stereo match with the patch warped by the local plane through `point_m` with normal
// `normal` (the face's): the left patch is resampled as the right camera would see that plane and
// searched within radius_px of the point's projection. Across the head's baseline (17 deg at 1 m)
// an unwarped patch is matched off by up to 1.5 px on the inner eye corners beside the nose.
StereoFeature RefineStereoMatch(const cv::Mat& left_grey, const cv::Mat& right_grey,
                                const StereoCameras& cameras, const StereoFeature& match,
                                const Eigen::Vector3d& normal, int patch_side_px,
                                const cv::Mat& mask, int radius_px,
                                const FaceAcquisitionOptions& options = {});

// The mask of an eye-corner patch (side px, centred on left_px[feature]) that leaves out the eye
// opening; empty for the mouth corners.
cv::Mat EyeMask(const std::array<Eigen::Vector2d, kNumFaceFeatures>& left_px, int feature, int side,
                const FaceAcquisitionOptions& options = {});

// The world displacement of a one-pixel step in the `eye` image on the plane through p with
// normal n; nullopt when that plane is seen nearly edge-on.
std::optional<Eigen::Vector3d> PixelStepOnPlane(const StereoCameras& cameras, Eye eye,
                                                const Eigen::Vector2d& pixel,
                                                const Eigen::Vector2d& step,
                                                const Eigen::Vector3d& p, const Eigen::Vector3d& n);

// The model frame of face_model.h from six world points: nullopt if the points do not span it.
std::optional<Eigen::Isometry3d> ModelFrameFromFeatures(
    const std::array<Eigen::Vector3d, kNumFaceFeatures>& points_m);

// Grey CV_8U copy (or the image itself if already grey).
cv::Mat ToGrey(const cv::Mat& image);

}  // namespace ag
