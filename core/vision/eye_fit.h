// Eye rotation by fitting an eyeball model to the pixels of the eye openings (model-based iris
// fitting): every pixel inside an eye opening is traced back onto the eyeball sphere; for a
// candidate gaze direction g the iris is the spherical cap within the iris angle of g, so each
// pixel gets a predicted iris coverage (anti-aliased over the pixel's footprint on the sphere).
// The score of g is the correlation between the pixels' grey levels and that coverage (the iris
// is darker than the sclera), pooled over both cameras. Lids, foreshortening and a pupil seen at
// a grazing angle are then handled by the geometry itself: the part of the iris under a lid is
// simply not among the pixels, and no disc has to be found in the image first. Pure; thread-safe.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/geometry/stereo_cameras.h"

namespace ag {

struct EyeFitOptions {
  double eyeball_radius_m = 0.012;  // centre to the corneal surface (adult eyes: ~12 mm)
  // Eye rotation searched, relative to the head's forward axis (human range: about +-45 deg).
  double max_yaw_deg = 50.0, max_pitch_deg = 45.0;
  double coarse_step_deg = 5.0;
  // Pixels closer than this to the opening's outline are left out (lashes and lid shadows).
  double inset_px = 0.5;
  int min_pixels = 12;      // fewer opening pixels (both cameras): not measured
  double min_score = 0.25;  // the best correlation must reach this
  bool Check() const;
};

// The pixels of one eye opening in one camera, traced to the eyeball: built once per frame.
struct EyeViewPixels {
  std::vector<float> grey;              // grey level of each pixel
  std::vector<Eigen::Vector3d> normal;  // unit sphere normal the pixel sees (world)
  std::vector<double> footprint_rad;    // the pixel's angular size on the sphere
};

// `opening_px`: the outline of the opening in this camera's image. Pixels whose ray misses the
// sphere are left out. Empty when the opening is off the image or degenerate.
EyeViewPixels TraceEyePixels(const cv::Mat& grey, const StereoCameras& cameras, Eye cam,
                             const std::vector<Eigen::Vector2d>& opening_px,
                             const Eigen::Vector3d& eyeball_centre_m, double eyeball_radius_m,
                             double inset_px);

// The correlation score (higher: the predicted iris matches darker pixels) of gaze direction g
// (unit, world) with an iris of half-angle iris_angle_rad, pooled over the views; nullopt when the
// predicted iris is not both present and absent among the pixels.
std::optional<double> IrisScore(const std::vector<const EyeViewPixels*>& views,
                                const Eigen::Vector3d& g, double iris_angle_rad);

struct EyeFit {
  bool valid = false;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // unit, world
  double score = 0.0;                                   // the correlation, 0..1
  int pixels = 0;
};

// The best gaze direction of one eye: a grid over yaw/pitch about `head_from_world`'s forward
// axis, then a finer grid and a parabola. `world_from_head` gives the head's axes (z forward).
EyeFit FitEyeDirection(const std::vector<const EyeViewPixels*>& views,
                       const Eigen::Matrix3d& world_from_head, double iris_angle_rad,
                       const EyeFitOptions& options = {});

// Calibration while the eye looks along the known direction g (unit, world): the eyeball centre
// moved in the plane across g (within +-max_shift_m) and the iris half-angle (within the given
// range) that best explain the pixels. The views are traced again for each centre.
struct EyeCalibration {
  bool valid = false;
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  double iris_angle_rad = 0.0;
  double score = 0.0;
};
struct EyeCalibrationInput {
  const cv::Mat* grey = nullptr;
  Eye cam = Eye::kLeft;
  std::vector<Eigen::Vector2d> opening_px;
};
EyeCalibration CalibrateEye(const std::vector<EyeCalibrationInput>& views,
                            const StereoCameras& cameras, const Eigen::Vector3d& centre_guess_m,
                            const Eigen::Vector3d& g, double max_shift_m, double min_iris_angle_rad,
                            double max_iris_angle_rad, const EyeFitOptions& options = {});

}  // namespace ag
