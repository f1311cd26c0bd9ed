// The head pose from the features' pixels rather than their triangulated points. The spring fit
// (pose_fit.h) weighs every direction of a stereo point alike, but a point's depth is about
// range / baseline (8 at 1.1 m and 14 cm) times less certain than its position across the view,
// so depth noise dominates the fitted rotation. This refinement starts from that fit and minimises
// the features' reprojection errors. The right match is a match of the found left patch, so it
// shares the left match's error (the template noise, and the bias of its warp once the head
// turns); the residuals are therefore the left position l_i and the stereo offset (right less
// left), each with its own sigma, not the two images as independent:
//   sum_i w_i (rho(|pi_L(x_i) - l_i| / s_l) + rho(|(pi_R(x_i) - r_i) - (pi_L(x_i) - l_i)| / s_s)),
//   x_i = R m_i + t,
// rho Huber's (a feature matched a pixel off does not drag the pose). Levenberg-Marquardt from
// the spring fit; a step is taken only when it lowers the cost. Pure function; thread-safe.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/stereo_cameras.h"

namespace ag {

struct StereoPoseObservation {
  Eigen::Vector3d model_m = Eigen::Vector3d::Zero();  // the feature in the model frame
  Eigen::Vector2d left_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d right_px = Eigen::Vector2d::Zero();
  double weight = 0.0;  // >= 0; 0: not used
};

struct StereoPoseRefineOptions {
  int max_iterations = 8;
  // The left match's error (template noise and the warp's bias, which the right match, a match of
  // the found left patch, shares) and the stereo match's own error, px.
  double lateral_sigma_px = 0.3;
  double stereo_sigma_px = 0.1;
  double huber = 3.0;           // residuals beyond this many sigmas count linearly
  double converged_rad = 1e-6;  // stop when a step turns by less than this (and moves < 1 um)
  // A result turned farther than this from the start is refused (another minimum; the spring
  // fit's own error from depth noise is 1-4 deg).
  double max_change_deg = 8.0;
  bool Check() const {
    return max_iterations >= 1 && lateral_sigma_px > 0 && stereo_sigma_px > 0 && huber > 0 &&
           converged_rad > 0 && max_change_deg > 0;
  }
};

struct StereoPoseRefinement {
  Eigen::Isometry3d world_from_model = Eigen::Isometry3d::Identity();
  double rms_px = 0.0;  // weighted RMS reprojection error over both images
  int iterations = 0;
};

// nullopt for fewer than three observations with weight, non-finite input, a point behind a
// camera, or a degenerate system; the caller keeps its initial pose then.
std::optional<StereoPoseRefinement> RefinePoseStereo(
    const StereoCameras& cameras, const std::vector<StereoPoseObservation>& observations,
    const Eigen::Isometry3d& initial, const StereoPoseRefineOptions& options = {});

}  // namespace ag
