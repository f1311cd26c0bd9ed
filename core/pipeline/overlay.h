// What the stereo view draws over each image, in that image's pixels: the fovea circle, the
// fixation target, the gaze line's projection, the candidate points coloured by their score, the
// found objects, the attention filter, and the face tracker's features and pupils. Computed from
// a snapshot and the head's geometry (the joints and zoom the frame was taken with), so the
// drawing matches what the cameras saw. Pure function; no Qt.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/head_kinematics.h"
#include "core/geometry/stereo_zoom_camera.h"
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
  // Gaze from the images: the face tracker's feature matches in this image with their weights
  // (c1 c2; 0 when the pose fit did not use the feature), the pupils found, and whether the pose
  // is tracked (else the features are a recovery's or a confirmation's).
  std::vector<std::pair<Eigen::Vector2d, double>> face_features_px;
  std::vector<Eigen::Vector2d> pupils_px;
  bool face_tracked = false;
  // A calibration board's detected corners (the calibration wizard's live view), drawn as small
  // circles joined in id order; `board_found` false draws them as refused (red).
  std::vector<Eigen::Vector2d> board_corners_px;
  bool board_found = false;
};

struct StereoOverlay {
  ImageOverlay left, right;
  double score_min = 0.0, score_max = 1.0;  // the candidates' score range (for the colour map)
};

// `line_start_m`/`line_end_m`: how much of the gaze line to draw.
StereoOverlay ComputeOverlay(const Snapshot& snapshot, const HeadKinematics& kinematics,
                             const StereoZoomCamera& cameras, const ZdfOptions& zdf,
                             double line_start_m = 0.0, double line_end_m = 1.0);

}  // namespace ag
