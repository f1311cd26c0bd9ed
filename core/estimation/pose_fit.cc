#include "core/estimation/pose_fit.h"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace ag {

std::optional<PoseFit> FitRigidPose(const std::vector<Eigen::Vector3d>& model,
                                    const std::vector<Eigen::Vector3d>& measured,
                                    const std::vector<double>& weights) {
  const std::size_t n = model.size();
  if (measured.size() != n || weights.size() != n) return std::nullopt;
  double wsum = 0.0;
  int used = 0;
  Eigen::Vector3d mc = Eigen::Vector3d::Zero(), pc = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weights[i];
    if (!std::isfinite(w) || w < 0) return std::nullopt;
    if (w == 0) continue;
    if (!model[i].allFinite() || !measured[i].allFinite()) return std::nullopt;
    wsum += w;
    ++used;
    mc += w * model[i];
    pc += w * measured[i];
  }
  if (used < 3 || wsum <= 0) return std::nullopt;
  mc /= wsum;
  pc /= wsum;
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();  // sum w (m - mc)(p - pc)^T
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    if (weights[i] == 0) continue;
    const Eigen::Vector3d dm = model[i] - mc;
    h += weights[i] * dm * (measured[i] - pc).transpose();
    spread += weights[i] * dm * dm.transpose();
  }
  // The model's own spread must span a plane: its second-largest principal variance must not be
  // negligible against the largest.
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread).eigenvalues();
  if (!(ev(1) > 1e-6 * ev(2)) || ev(2) <= 0) return std::nullopt;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d& u = svd.matrixU();
  const Eigen::Matrix3d& v = svd.matrixV();
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((v * u.transpose()).determinant() < 0) d(2, 2) = -1.0;
  const Eigen::Matrix3d r = v * d * u.transpose();
  PoseFit out;
  out.target_from_model.linear() = r;
  out.target_from_model.translation() = pc - r * mc;
  double sq = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (weights[i] == 0) continue;
    sq += weights[i] * (out.target_from_model * model[i] - measured[i]).squaredNorm();
  }
  out.weight_sum = wsum;
  out.weighted_rms_m = std::sqrt(sq / wsum);
  return out;
}

std::optional<RobustPoseFit> FitRigidPoseRobust(const std::vector<Eigen::Vector3d>& model,
                                                const std::vector<Eigen::Vector3d>& measured,
                                                std::vector<double> weights,
                                                const RobustPoseOptions& options) {
  RobustPoseFit out;
  out.inlier.assign(model.size(), true);
  for (std::size_t i = 0; i < weights.size() && i < out.inlier.size(); ++i)
    if (!(weights[i] > 0)) out.inlier[i] = false;
  const std::optional<PoseFit> first = FitRigidPose(model, measured, weights);
  if (!first) return std::nullopt;
  out.fit = *first;
  for (int round = 0; round < options.max_rejections; ++round) {
    int worst = -1;
    double worst_d = options.outlier_distance_m;
    for (std::size_t i = 0; i < model.size(); ++i) {
      if (weights[i] == 0) continue;
      const double dist = (out.fit.target_from_model * model[i] - measured[i]).norm();
      if (dist > worst_d) {
        worst_d = dist;
        worst = static_cast<int>(i);
      }
    }
    if (worst < 0) break;
    const double kept = weights[worst];
    weights[worst] = 0.0;
    const std::optional<PoseFit> refit = FitRigidPose(model, measured, weights);
    if (!refit) {  // too few points left to drop one: keep the fit with it
      weights[worst] = kept;
      break;
    }
    out.inlier[worst] = false;
    out.fit = *refit;
  }
  return out;
}

}  // namespace ag
