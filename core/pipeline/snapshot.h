// What the engine publishes after every frame: an immutable value (std::shared_ptr<const
// Snapshot>) that the GUI and tests read without ever blocking the engine. Images are never
// written after publication.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "core/estimation/steady_gaze.h"
#include "core/pipeline/behaviour.h"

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
  double vision_ms = 0.0;  // time spent on this frame's vision and behaviour
};

}  // namespace ag
