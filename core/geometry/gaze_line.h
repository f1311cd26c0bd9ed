// The 3-D gaze line P(d) = H + d * unit(G): H the person's head (or eye) origin, G the gaze vector,
// d >= 0 the distance along the line in metres. This replaces the paper's eq 5, which divides by
// (x_r - x_0) and so is singular for a gaze with no x component, e.g. a person looking straight at
// the head (PaperEq5Point shows it).
//
// Yaw/pitch convention (world = head base frame: x left, y up, z forward from the head):
//   yaw = 0, pitch = 0 is a gaze pointing straight back at the head (along -z);
//   positive yaw turns the gaze toward +x (the head's left, the person's right when facing it);
//   positive pitch turns it up (+y).
//   unit(G) = (sin(yaw) cos(pitch), sin(pitch), -cos(yaw) cos(pitch)).
#pragma once

#include <Eigen/Core>

namespace ag {

Eigen::Vector3d GazeDirectionFromYawPitch(double yaw_rad, double pitch_rad);
// Inverse of GazeDirectionFromYawPitch for any non-zero direction; yaw in (-pi, pi].
void YawPitchFromGazeDirection(const Eigen::Vector3d& direction, double* yaw_rad,
                               double* pitch_rad);

struct GazeLine {
  Eigen::Vector3d origin_in_world = Eigen::Vector3d::Zero();       // H, m
  Eigen::Vector3d direction_in_world = -Eigen::Vector3d::UnitZ();  // unit(G)

  // Throws CheckError if the points coincide or are not finite.
  static GazeLine FromPoints(const Eigen::Vector3d& origin, const Eigen::Vector3d& reference);
  static GazeLine FromYawPitch(const Eigen::Vector3d& origin, double yaw_rad, double pitch_rad);

  Eigen::Vector3d PointAt(double d_m) const { return origin_in_world + d_m * direction_in_world; }
  // Signed distance along the line of the foot of the perpendicular from p.
  double ParameterOfClosestPoint(const Eigen::Vector3d& p) const;
  double DistanceTo(const Eigen::Vector3d& p) const;
};

// The paper's eq 5, literally: the point at distance d from H toward R = G + H. Divides by
// (x_r - x_0); returns non-finite values when that is zero.
Eigen::Vector3d PaperEq5Point(const Eigen::Vector3d& h, const Eigen::Vector3d& r, double d_m);

}  // namespace ag
