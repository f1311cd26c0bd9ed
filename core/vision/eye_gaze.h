// Eye gaze from the stereo images and the tracked face (the HRI gaze thesis: pupil and eye corners;
// the face-tracking paper's eyeball model): in each image, the iris is the darkest iris-sized disc
// inside the eye opening that the two projected eye corners bound; the ray through it meets the
// eyeball sphere (centre from the face model and pose) at the pupil; the eye's gaze runs from the
// eyeball centre through that point. Both cameras and both eyes are combined, weighted by the
// iris contrast. The eyeball centres are calibrated once while the person looks at a known point
// (the head, at acquisition): each centre is put one eyeball radius behind its pupil on the line
// from the looked-at point. Pure functions; thread-safe.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/geometry/stereo_cameras.h"
#include "core/vision/eye_fit.h"
#include "core/vision/face_model.h"

namespace ag {

struct EyeGazeOptions {
  double eyeball_radius_m = 0.012;  // eyeball centre to the pupil (adult eyes: ~12 mm)
  double iris_radius_m = 0.006;     // the dark disc searched for (adult irises: ~6 mm)
  // The search region: an ellipse between the corners, this wide and high as fractions of the
  // corner distance (the eye opening is about a third as high as wide).
  double opening_width = 0.8;
  double opening_height = 0.5;
  double min_contrast = 8.0;  // grey levels the iris must be darker than its surround
  int min_eye_width_px = 6;   // narrower eyes are not measured
  // The pupil, searched near the iris' centre: a disc this fraction of the iris radius, accepted
  // when darker than the iris disc by pupil_contrast grey levels (0 fraction: iris only).
  double pupil_fraction = 0.4;
  double pupil_contrast = 6.0;
  bool use_openings = true;  // search inside the model's eye openings when it has them
  // With the model's eye openings: fit the eyeball model to the opening pixels (eye_fit.h)
  // instead of locating a dark disc and casting its ray onto the sphere.
  bool fit_eye_model = true;
  EyeFitOptions fit;  // its eyeball_radius_m is replaced by eyeball_radius_m above
  bool Check() const;
};

struct PupilFix {
  bool found = false;
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
  double contrast = 0.0;  // surround minus iris, grey levels
  bool pupil = false;     // px is the pupil's centre (else the iris')
};

struct EyeRay {
  bool valid = false;
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();   // eyeball centre, world
  Eigen::Vector3d pupil_m = Eigen::Vector3d::Zero();    // on the eyeball sphere, world
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // unit, world
  double confidence = 0.0;                              // 0..1
  std::array<PupilFix, 2> pupils;                       // left image, right image
};

struct GazeMeasurement {
  bool valid = false;
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();        // midway between the eyeball centres
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();       // unit, world: both eyes combined
  double confidence = 0.0;                                   // 0..1
  std::array<EyeRay, 2> eyes;                                // the person's right, left eye
  Eigen::Vector3d head_direction = Eigen::Vector3d::Zero();  // the model's z axis, world
};

// The iris centre inside the eye opening between two corner pixels; grey image.
PupilFix LocatePupil(const cv::Mat& grey, const Eigen::Vector2d& corner_a,
                     const Eigen::Vector2d& corner_b, double iris_radius_px,
                     const EyeGazeOptions& options = {});

// The iris inside a known eye opening (its outline in the image): the iris-sized disc whose
// visible part (disc and opening) is darkest against the rest of the opening. The disc may reach
// beyond the opening, so an iris half under a lid (looking down) is still centred right.
PupilFix LocateIrisInOpening(const cv::Mat& grey, const std::vector<Eigen::Vector2d>& opening_px,
                             double iris_radius_px, const EyeGazeOptions& options = {});

GazeMeasurement MeasureGaze(const cv::Mat& left_grey, const cv::Mat& right_grey,
                            const StereoCameras& cameras, const FaceModel& model,
                            const Eigen::Isometry3d& world_from_model,
                            const EyeGazeOptions& options = {});

// One-point calibration while the person looks at `target_m` (world): moves each eyeball centre
// of `model` onto the line from the target through its pupil, one eyeball radius behind the
// pupil. The pupil is triangulated from both images. False (model unchanged) when a pupil is not
// found in both images.
bool CalibrateEyeballs(FaceModel* model, const cv::Mat& left_grey, const cv::Mat& right_grey,
                       const StereoCameras& cameras, const Eigen::Isometry3d& world_from_model,
                       const Eigen::Vector3d& target_m, const EyeGazeOptions& options = {});

}  // namespace ag
