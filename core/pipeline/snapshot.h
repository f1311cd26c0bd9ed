// What the engine publishes after every frame: an immutable value (std::shared_ptr<const
// Snapshot>) that the GUI and tests read without ever blocking the engine. Images are never
// written after publication.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "core/estimation/steady_gaze.h"
#include "core/pipeline/behaviour.h"
#include "core/pipeline/face_view.h"

namespace ag {

struct Snapshot {
  std::uint64_t frame = 0;
  double t_s = 0.0;
  cv::Mat left, right;  // the frame's images
  JointState joints;    // at exposure
  double zoom = 1.0;
  BehaviourState state = BehaviourState::kIdle;
  std::optional<GazeSample> gaze;                    // the newest gaze sample
  SteadyGazeStatus sigma;                            // eq 6
  std::optional<double> zdf;                         // eq 7 at the current fixation
  std::optional<GazeLine> search_line;               // while searching
  std::vector<std::pair<double, double>> ncc_curve;  // of the current or last search
  std::optional<Eigen::Vector3d> fixation_target_m;
  std::vector<Eigen::Vector3d> found_points_m;
  std::optional<GazeLine> last_line;  // the line of the current or last search (for the views)
  // Per-stage wall times of this frame, ms: the source's grab (render, capture or file read), the
  // behaviour (steady gaze, ZDF scoring, search), and the whole vision step including publishing.
  double grab_ms = 0.0;
  double behaviour_ms = 0.0;
  double vision_ms = 0.0;
  Eigen::Vector3d face_m = Eigen::Vector3d::Constant(std::nan(""));  // last face position seen
  std::optional<PersonTrack> person;  // attention: p_o, centroids, particles, 3-D (with a chart)
  std::optional<FaceView> face;       // gaze from the images: the tracked features and pupils
};

}  // namespace ag
