// Kinematics of the active stereo head: pan, tilt, left vergence, right vergence.
//
// Frames (docs/geometry.md has a figure):
//  - base: fixed to the head's mount, the paper's world frame O_w: x to the LEFT (seen from behind
//  the
//    head), y UP, z FORWARD (out of the head, toward the scene). Origin on the pan axis.
//  - every joint is a right-handed rotation about its own axis: pan about y (positive turns the
//    cameras to the left), tilt about x (positive looks down), each vergence about the camera's
//    vertical axis (positive turns that camera to the left). Symmetric fixation has
//    right_vergence = theta_c > 0 and left_vergence = -theta_c, as in the paper (theta_l =
//    -theta_r).
//  - camera (optical) frame: OpenCV convention, x right, y down, z along the optical axis. It is
//  the
//    vergence frame turned 180 deg about z.
// The general chain: base --RotY(pan)--> pan --(0, tilt_above_pan_m, 0) RotX(tilt)--> tilt
//   --(+-b/2, 0, vergence_forward_m) RotY(vergence)--> vergence --camera_offset_m--> camera.
// With all offsets zero it is the paper's ideal head, for which eq 2 (FK) and eq 3 (IK) are exact.
// Values only; thread-safe to share.
#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ag {

enum class Joint { kPan = 0, kTilt = 1, kLeftVergence = 2, kRightVergence = 3 };
constexpr int kNumJoints = 4;
const char* JointName(Joint joint);

enum class Eye { kLeft = 0, kRight = 1 };

struct JointState {
  double pan_rad = 0.0;
  double tilt_rad = 0.0;
  double left_vergence_rad = 0.0;
  double right_vergence_rad = 0.0;

  double& operator[](Joint j);
  double operator[](Joint j) const;
  Eigen::Vector4d AsVector() const {
    return {pan_rad, tilt_rad, left_vergence_rad, right_vergence_rad};
  }
  static JointState FromVector(const Eigen::Vector4d& v) { return {v(0), v(1), v(2), v(3)}; }
  double Vergence(Eye eye) const {
    return eye == Eye::kLeft ? left_vergence_rad : right_vergence_rad;
  }
  bool AllFinite() const { return AsVector().allFinite(); }
};

// Joint velocities (rad/s), same joint order and sign conventions as JointState.
struct JointRates {
  double pan_rad_s = 0.0;
  double tilt_rad_s = 0.0;
  double left_vergence_rad_s = 0.0;
  double right_vergence_rad_s = 0.0;
};

struct JointLimit {
  double min_rad = 0.0;
  double max_rad = 0.0;
};

struct HeadGeometry {
  double baseline_m = 0.30;         // b: distance between the two vergence axes, m
  double tilt_above_pan_m = 0.0;    // tilt axis height above the base origin, along base y, m
  double vergence_forward_m = 0.0;  // vergence axes ahead of the tilt axis, along tilt z, m
  // Optical centre relative to its vergence axis, in the vergence frame (x left, y up, z forward),
  // m.
  Eigen::Vector3d left_camera_offset_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d right_camera_offset_m = Eigen::Vector3d::Zero();
  // The camera's mounting rotation on its vergence joint: a rotation vector (axis times angle,
  // rad) in the vergence frame, applied before the optical frame's flip. Zero: the optical axis
  // along the vergence frame's z. At most 30 deg. A relative pitch between the two cameras makes
  // their optical axes skew (SolveFixationIk then splits the vertical error between them).
  Eigen::Vector3d left_camera_rotation = Eigen::Vector3d::Zero();
  Eigen::Vector3d right_camera_rotation = Eigen::Vector3d::Zero();
  // Joint limits (rad), indexed by Joint. Defaults: pan +-90 deg, tilt +-45 deg, each vergence
  // from 10 deg diverged to 45 deg converged.
  std::array<JointLimit, kNumJoints> limits = {
      JointLimit{-1.5707963267948966, 1.5707963267948966},
      JointLimit{-0.7853981633974483, 0.7853981633974483},
      JointLimit{-0.7853981633974483, 0.17453292519943295},
      JointLimit{-0.17453292519943295, 0.7853981633974483}};

  bool Check() const;
  bool IsIdeal() const;

  // The paper's ideal head: cameras rotate about their optical centres, all axes meet.
  static HeadGeometry Ideal(double baseline_m = 0.30);
  // ActiveGaze's default head (the simulator's): 0.30 m baseline, tilt axis 0.10 m above the pan
  // axis, optical centres 0.03 m ahead of the vergence axes.
  static HeadGeometry Default();

  const Eigen::Vector3d& CameraOffset(Eye eye) const {
    return eye == Eye::kLeft ? left_camera_offset_m : right_camera_offset_m;
  }
  const Eigen::Vector3d& CameraRotation(Eye eye) const {
    return eye == Eye::kLeft ? left_camera_rotation : right_camera_rotation;
  }
  // vergence_from_camera: the optical (OpenCV) frame in its vergence frame.
  Eigen::Isometry3d VergenceFromCamera(Eye eye) const;
};

// The closest approach of the two optical axes.
struct Fixation {
  Eigen::Vector3d point_in_world;  // midpoint of the common perpendicular
  double gap_m = 0.0;              // length of the common perpendicular (0 when the axes meet)
  double left_range_m = 0.0;       // distance along each optical axis to the closest point
  double right_range_m = 0.0;
};

class HeadKinematics {
 public:
  explicit HeadKinematics(HeadGeometry geometry = HeadGeometry::Default(),
                          Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity());

  const HeadGeometry& Geometry() const { return geometry_; }
  const Eigen::Isometry3d& WorldFromBase() const { return world_from_base_; }

  Eigen::Isometry3d WorldFromTilt(const JointState& q) const;
  Eigen::Isometry3d WorldFromVergence(const JointState& q, Eye eye) const;
  // world_from_camera: maps points in the OpenCV camera frame to the world.
  Eigen::Isometry3d WorldFromCamera(const JointState& q, Eye eye) const;
  Eigen::Vector3d CameraCentre(const JointState& q, Eye eye) const;
  Eigen::Vector3d OpticalAxis(const JointState& q, Eye eye) const;  // unit, world frame

  // Closest point between the two optical axes; nullopt when they are parallel or do not meet in
  // front of both cameras.
  std::optional<Fixation> FixationPoint(const JointState& q) const;

  bool WithinLimits(const JointState& q) const;
  JointState Clamp(const JointState& q) const;

 private:
  HeadGeometry geometry_;
  Eigen::Isometry3d world_from_base_;
};

// The paper's symmetric-vergence joints: pan, tilt and the camera rotation theta_c (> 0
// converging).
struct SymmetricJoints {
  double pan_rad = 0.0;
  double tilt_rad = 0.0;
  double vergence_rad = 0.0;  // theta_c = theta_r = -theta_l
  JointState ToJointState() const { return {pan_rad, tilt_rad, -vergence_rad, vergence_rad}; }
};

// Eq 2: fixation point in the base frame of the ideal head. Requires vergence_rad > 0.
Eigen::Vector3d SymmetricForwardKinematics(const SymmetricJoints& j, double baseline_m);
// Eq 3: joints that fixate a base-frame point with the ideal head; nullopt if z <= 0.
std::optional<SymmetricJoints> SymmetricInverseKinematics(const Eigen::Vector3d& p_in_base,
                                                          double baseline_m);

}  // namespace ag
