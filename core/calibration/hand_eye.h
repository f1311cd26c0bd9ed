// Kinematic (hand-eye) calibration of the head: each camera's pose on its vergence joint (offset
// and mounting rotation) and the joint-to-joint transform (the baseline between the vergence axes
// and how far they stand ahead of the tilt axis), from views of a board that stands still while
// the head moves (at one or more stations), each with the joint angles its encoders read. cv::calibrateHandEye (Tsai) on the
// nominal chain starts each camera; a Levenberg-Marquardt refinement over every corner of every
// view then fits both cameras, the two joint-to-joint lengths, the board's pose and a small
// correction of every joint reading (within the encoders' resolution) together.
//
// What the views cannot measure stays as given: the base frame's origin along the pan axis
// (tilt_above_pan_m is where the user puts it), encoder zero offsets (a vergence offset is the
// same as a turned camera mount and is absorbed there; pan's is the base frame's own zero). The
// model has one vergence_forward_m for both axes and places the axes symmetrically about the pan
// axis; a head built otherwise shows it as a residual above the corner noise. Pure functions;
// thread-safe.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/geometry/camera_model.h"
#include "core/geometry/head_kinematics.h"

namespace ag::calib {

// One camera's view of the still board at one joint state.
struct KinematicView {
  std::string name;
  Eye eye = Eye::kLeft;
  JointState joints;                       // the encoders' reading when the view was taken
  int station = 0;                         // where the board stood (a pose of its own each)
  std::vector<cv::Point2f> image_points;   // px
  std::vector<cv::Point3f> object_points;  // board frame, m
};

struct HandEyeOptions {
  int max_iterations = 60;
  // A view reprojecting above this many times the median view RMS (and above 1 px) is dropped as
  // a misdetection or a joint reading taken while moving, and the fit repeated once.
  double outlier_factor = 4.0;
  int min_views_per_camera = 6;  // fewer is an error: the hand-eye problem needs varied motions
  // Each joint reading is refined too, held to it by a prior of this standard deviation: the
  // encoders' quantisation (4096 counts per turn, Dynamixel MX: 0.088 deg, sd 0.025 deg) moves a
  // whole view at once and would otherwise dominate the corner noise. 0: readings taken as exact.
  double joint_reading_sigma_rad = 4.4e-4;
  double corner_sigma_px = 0.3;  // the corners' noise, to weigh the prior against them
  // Each camera's focal lengths at the views' zoom refined with the rest: a focal length off by
  // 0.1 % (what the zoom calibration leaves) moves the camera along its optical axis in the fit by
  // about a millimetre; views from many joint states pin the two apart. The principal point and
  // k1 stay the zoom calibration's (its sweep and its zooms measure them better; refining them
  // too made the mounts worse on the simulator).
  bool refine_focal = true;
  // ... held to the given ones by a prior of this relative standard deviation (the zoom
  // calibration's focal lengths are within 0.1-0.2 % on the simulator): with one board station
  // the focal length and the cameras' offsets along their axes trade off, and without the prior
  // the fit moved a focal length by 1.8 % and a camera by 19 mm.
  double focal_sigma_rel = 0.002;
  bool Check() const {
    return max_iterations > 0 && outlier_factor > 1 && min_views_per_camera >= 3 &&
           joint_reading_sigma_rad >= 0 && corner_sigma_px > 0 && focal_sigma_rel > 0;
  }
};

struct HandEyeResult {
  HeadGeometry geometry;              // the nominal one with the measured parts replaced
  std::map<int, Eigen::Isometry3d> base_from_board;  // each still board in the base frame
  double start_rms_px = 0.0;          // after cv::calibrateHandEye on the nominal chain
  // After the refinement, over all views used, through the joint readings as read and the given
  // intrinsics (not the refined focal lengths): what the engine will see. So is camera_rms_px.
  double rms_px = 0.0;
  double joint_correction_rms_deg = 0.0;  // how far the refinement moved the joint readings
  std::array<double, 2> camera_rms_px{};  // per camera (left, right)
  // The intrinsics the geometry was fitted with: the given ones, their focal lengths refined with
  // HandEyeOptions::refine_focal.
  std::array<CameraIntrinsics, 2> intrinsics;
  std::vector<std::string> views_used;
  std::vector<double> view_rms_px;  // in the order of views_used
  std::vector<std::pair<std::string, std::string>> dropped;  // view, reason
  int iterations = 0;
};

// Throws std::runtime_error saying what to do when a camera has too few usable views or the views
// do not constrain the fit (for example no pan or no tilt among the joint states).
HandEyeResult CalibrateHandEye(const std::vector<KinematicView>& views,
                               const std::array<CameraIntrinsics, 2>& intrinsics,
                               const HeadGeometry& nominal, const HandEyeOptions& options = {});

// RMS reprojection of views through a geometry and a board pose (for views left out of the fit).
double KinematicRmsPx(const std::vector<KinematicView>& views,
                      const std::array<CameraIntrinsics, 2>& intrinsics,
                      const HeadGeometry& geometry,
                      const std::map<int, Eigen::Isometry3d>& base_from_board);

// Checks of a geometry on stereo views it was not fitted on (left and right views with the same
// joint state, paired by name order): the epipolar error of the corners both cameras saw, with
// the extrinsics recomputed from the joints, and the triangulated corners against the board.
struct KinematicValidation {
  int pairs = 0;
  int points = 0;
  double epipolar_rms_px = 0.0;       // distance to the epipolar line, in the right image
  double triangulation_rms_m = 0.0;   // triangulated corners against base_from_board's
};
KinematicValidation ValidateKinematics(const std::vector<KinematicView>& left,
                                       const std::vector<KinematicView>& right,
                                       const std::array<CameraIntrinsics, 2>& intrinsics,
                                       const HeadGeometry& geometry,
                                       const std::map<int, Eigen::Isometry3d>& base_from_board);

// A camera's pose error against the truth: the angle between the two camera-to-vergence-joint
// rotations (deg), and the distance between the two optical centres in the tilt frame with every
// joint at zero (m), so that baseline and vergence_forward errors count as well as the offset's.
struct MountError {
  double rotation_deg = 0.0;
  double translation_m = 0.0;
};
MountError CameraMountError(const HeadGeometry& got, const HeadGeometry& want, Eye eye);

}  // namespace ag::calib
