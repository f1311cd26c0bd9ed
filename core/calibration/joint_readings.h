// The joint readings of a kinematic calibration taken outside ActiveGaze (calibrate --kinematics
// DIR): DIR/joints.csv names each stereo view and the joint angles the encoders read when it was
// taken, with the header
//   image,station,pan_deg,tilt_deg,left_vergence_deg,right_vergence_deg
// `image` is a file name (no folders, no control characters) found in both DIR/left and DIR/right;
// `station` a whole number 0-999 (views of one station share the board's pose); angles in degrees,
// -180..180, in the head's joint convention (docs/geometry.md). An optional last column `zoom`
// (header `...,right_vergence_deg,zoom`) gives the lens's zoom factor, 1-100, of each view: views
// at other zooms than the kinematic calibration's check it there (calibrate --kinematics).
// Parsing is strict: a bad row is an error naming the file, the line and the column. Pure
// functions; thread-safe.
#pragma once

#include <string>
#include <vector>

#include "core/geometry/head_kinematics.h"

namespace ag::calib {

struct JointReading {
  std::string image;
  int station = 0;
  JointState joints;  // rad
  double zoom = 0.0;  // the lens's zoom factor; 0: not given (the kinematic calibration's zoom)
};

constexpr char kJointReadingsHeader[] =
    "image,station,pan_deg,tilt_deg,left_vergence_deg,right_vergence_deg";
constexpr char kJointReadingsZoomHeader[] =
    "image,station,pan_deg,tilt_deg,left_vergence_deg,right_vergence_deg,zoom";

// Throws std::invalid_argument "ORIGIN:LINE: ..." on anything malformed, a repeated image, or no
// rows. At most 100000 rows.
std::vector<JointReading> ParseJointReadings(const std::string& text, const std::string& origin);
// The CSV for readings (the header, then one row each, angles with full precision), with the
// zoom column when any reading has a zoom.
std::string JointReadingsCsv(const std::vector<JointReading>& readings);

}  // namespace ag::calib
