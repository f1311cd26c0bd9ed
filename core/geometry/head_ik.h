// Numeric inverse kinematics for the general head chain: the joint angles that put a world point on
// both optical axes. Levenberg-Marquardt on the angular errors of both cameras, with joint limits
// enforced by projection. Fixating a point leaves one degree of freedom free (pan trades against
// vergence); IkRedundancy says how it is resolved. Pure function; thread-safe.
#pragma once

#include <string>

#include <Eigen/Core>

#include "core/geometry/head_kinematics.h"

namespace ag {

enum class IkStatus {
  kOk,            // both optical axes pass the target within accept_error_rad
  kBehindHead,    // the target is not in front of the head
  kJointLimit,    // the target needs a joint beyond its limit; the result is the best within limits
  kNotConverged,  // no solution within max_iterations (e.g. the axes cannot meet exactly)
};
const char* IkStatusName(IkStatus status);

enum class IkRedundancy {
  kSymmetricVergence,  // left_vergence = -right_vergence: the head faces the target (the paper)
  kHoldPan,            // pan stays at the initial value; vergence alone handles x (asymmetric)
};

struct IkOptions {
  IkRedundancy redundancy = IkRedundancy::kSymmetricVergence;
  int max_iterations = 100;        // LM iterations
  double accept_error_rad = 1e-5;  // max angle between an optical axis and the target; 1e-5 rad is
                                   // 0.03 px at 9.5x zoom on the default 320x240 camera
  // A calibrated head's optical axes seldom meet exactly (a relative pitch of the two cameras, a
  // height difference of their centres): the best tilt then leaves each camera a vertical error.
  // The least-squares solution (where no step improves it) is still accepted when its largest
  // error is within this; 2e-3 rad (0.11 deg) covers a relative pitch of 0.23 deg, and
  // is 5 px at 9.5x zoom on the default camera, inside the ZDF's search window.
  double skew_accept_rad = 2e-3;
  bool Check() const {
    return max_iterations > 0 && accept_error_rad > 0.0 && skew_accept_rad >= 0.0;
  }
};

struct IkResult {
  IkStatus status = IkStatus::kNotConverged;
  JointState joints;  // the solution (always within limits)
  double max_error_rad =
      0;  // largest angle between an optical axis and the direction to the target
  int iterations = 0;
  std::string message;  // human-readable reason when status != kOk
  bool ok() const { return status == IkStatus::kOk; }
};

// Angle between each optical axis and the direction from its centre to the target (rad).
double FixationErrorRad(const HeadKinematics& kinematics, const JointState& q,
                        const Eigen::Vector3d& target_in_world);

// Solves from `initial` (its pan is the held pan for kHoldPan); with kSymmetricVergence the
// closed-form eq 3 guess is used instead when it is closer.
IkResult SolveFixationIk(const HeadKinematics& kinematics, const Eigen::Vector3d& target_in_world,
                         const JointState& initial, const IkOptions& options = {});
// Solves from the closed-form eq 3 guess (pan 0 for kHoldPan).
IkResult SolveFixationIk(const HeadKinematics& kinematics, const Eigen::Vector3d& target_in_world,
                         const IkOptions& options = {});

}  // namespace ag
