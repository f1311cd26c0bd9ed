// What the stereo view draws over each image, in that image's pixels: the fovea circle, the
// fixation target, the gaze line's projection, the candidate points coloured by their score, and
// the found objects. Computed from a snapshot and the head's geometry (the joints and zoom the
// frame was taken with), so the drawing matches what the cameras saw. Pure function; no Qt.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/camera_model.h"
#include "core/geometry/head_kinematics.h"
#include "core/pipeline/snapshot.h"

namespace ag {

struct ImageOverlay {
  Eigen::Vector2d fovea_centre_px = Eigen::Vector2d::Zero();
  double fovea_radius_px = 0.0;
  std::optional<Eigen::Vector2d> fixation_px;  // the fixation target, if in front
  std::vector<Eigen::Vector2d> gaze_line_px;   // a polyline (the segments in front)
  std::vector<std::pair<Eigen::Vector2d, double>> candidates_px;  // (pixel, score)
  std::vector<Eigen::Vector2d> found_px;                          // found objects
  std::optional<Eigen::Vector2d> face_px;                         // the last face position
  std::vector<Eigen::Vector2d> particles_px;    // attention: the particle filter's particles
  std::optional<Eigen::Vector2d> attention_px;  // attention: the centroid
  double p_o = 0.0;
  bool person_present = false;
};

struct StereoOverlay {
  ImageOverlay left, right;
  double score_min = 0.0, score_max = 1.0;  // the candidates' score range (for the colour map)
};

// `line_start_m`/`line_end_m`: how much of the gaze line to draw.
StereoOverlay ComputeOverlay(const Snapshot& snapshot, const HeadKinematics& kinematics,
                             const ZoomCameraModel& camera, const ZdfOptions& zdf,
                             double line_start_m = 0.0, double line_end_m = 1.0);

}  // namespace ag
