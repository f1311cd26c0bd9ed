// Rigid pose fitting for the 3-D facial model: the "virtual spring" model fitting of the stereo
// face-tracking paper (section 3.2.2) minimises sum_i w_i |R m_i + t - p_i|^2 with spring stiffness
// w_i = c1_i * c2_i (the two correlations of feature i). The paper iterates small steps; the
// minimum has a closed form (Horn 1987 / weighted Kabsch): centre both point sets on their
// weighted centroids, take the SVD of the weighted cross-covariance, and correct a reflection.
// Pure functions; thread-safe.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ag {

struct PoseFit {
  Eigen::Isometry3d target_from_model = Eigen::Isometry3d::Identity();
  double weighted_rms_m = 0.0;  // sqrt(sum w |R m + t - p|^2 / sum w)
  double weight_sum = 0.0;
};

// The exact weighted least-squares rigid transform taking `model` onto `measured`. Weights must be
// >= 0; points with zero weight do not count. nullopt for mismatched sizes, non-finite input, fewer
// than three points with positive weight, or points (nearly) on a line, where the rotation about
// that line is undetermined.
std::optional<PoseFit> FitRigidPose(const std::vector<Eigen::Vector3d>& model,
                                    const std::vector<Eigen::Vector3d>& measured,
                                    const std::vector<double>& weights);

struct RobustPoseOptions {
  // A measurement farther than this from the fitted model point is an outlier (a mismatched
  // template): its weight is dropped and the pose refitted. 1.5 cm is well above stereo noise at
  // 1.5 m with the face at the tracker's zoom (about 3 mm) and below half an eye's width.
  double outlier_distance_m = 0.015;
  int max_rejections = 2;  // at most this many features dropped (keeps >= 4 of six)
  bool Check() const { return outlier_distance_m > 0 && max_rejections >= 0; }
};

struct RobustPoseFit {
  PoseFit fit;
  std::vector<bool> inlier;  // per point
};

// FitRigidPose, then repeatedly drops the worst point beyond outlier_distance_m and refits.
std::optional<RobustPoseFit> FitRigidPoseRobust(const std::vector<Eigen::Vector3d>& model,
                                                const std::vector<Eigen::Vector3d>& measured,
                                                std::vector<double> weights,
                                                const RobustPoseOptions& options = {});

}  // namespace ag
