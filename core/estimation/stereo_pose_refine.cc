#include "core/estimation/stereo_pose_refine.h"

#include <cmath>

#include <Eigen/Cholesky>

namespace ag {

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

// Huber's rho of a residual of norm r sigmas, and its IRLS weight.
double HuberCost(double r, double k) { return r <= k ? r * r : 2 * k * r - k * k; }
double HuberWeight(double r, double k) { return r <= k ? 1.0 : k / r; }

struct Residual {
  Eigen::Vector2d left, stereo;  // sigmas: the left position, and the right less the left residual
  Eigen::Matrix<double, 2, 6> j_left, j_stereo;
};

// One feature's residuals at `pose`, and (with_jacobians) their Jacobians for the perturbation
// about c: p' = exp(w)(p - c) + c + v, parameters (w, v). A trial step needs the residuals only.
std::optional<Residual> FeatureResidual(const StereoCameras& cameras,
                                        const StereoPoseObservation& o,
                                        const Eigen::Isometry3d& pose, const Eigen::Vector3d& c,
                                        const StereoPoseRefineOptions& options,
                                        bool with_jacobians) {
  const Eigen::Vector3d p = pose * o.model_m;
  const auto pl = cameras.Project(Eye::kLeft, p), pr = cameras.Project(Eye::kRight, p);
  if (!pl || !pr) return std::nullopt;
  Residual r;
  const Eigen::Vector2d rl = *pl - o.left_px;
  r.left = rl / options.lateral_sigma_px;
  r.stereo = ((*pr - o.right_px) - rl) / options.stereo_sigma_px;
  if (!with_jacobians) return r;
  const auto jl = cameras.ProjectionJacobian(Eye::kLeft, p);
  const auto jr = cameras.ProjectionJacobian(Eye::kRight, p);
  if (!jl || !jr) return std::nullopt;
  Eigen::Matrix<double, 3, 6> dp;
  dp.leftCols<3>() = -Skew(p - c);
  dp.rightCols<3>().setIdentity();
  r.j_left = *jl * dp / options.lateral_sigma_px;
  r.j_stereo = (*jr - *jl) * dp / options.stereo_sigma_px;
  return r;
}

Eigen::Vector3d Centroid(const std::vector<StereoPoseObservation>& observations,
                         const Eigen::Isometry3d& pose) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double wsum = 0;
  for (const auto& o : observations)
    if (o.weight > 0) c += o.weight * (pose * o.model_m), wsum += o.weight;
  return c / wsum;
}

// The robust cost at `pose`; with h and g, also the IRLS normal equations. nullopt: a point
// left the view.
std::optional<double> Cost(const StereoCameras& cameras,
                           const std::vector<StereoPoseObservation>& observations,
                           const Eigen::Isometry3d& pose, const Eigen::Vector3d& c,
                           const StereoPoseRefineOptions& options, Matrix6d* h, Vector6d* g) {
  double cost = 0;
  if (h) h->setZero();
  if (g) g->setZero();
  for (const auto& o : observations) {
    if (o.weight == 0) continue;
    const auto r = FeatureResidual(cameras, o, pose, c, options, h && g);
    if (!r) return std::nullopt;
    const double nl = r->left.norm(), ns = r->stereo.norm();
    cost += o.weight * (HuberCost(nl, options.huber) + HuberCost(ns, options.huber));
    if (!h || !g) continue;
    const double wl = o.weight * HuberWeight(nl, options.huber);
    const double ws = o.weight * HuberWeight(ns, options.huber);
    *h += wl * r->j_left.transpose() * r->j_left + ws * r->j_stereo.transpose() * r->j_stereo;
    *g += wl * r->j_left.transpose() * r->left + ws * r->j_stereo.transpose() * r->stereo;
  }
  return cost;
}

Eigen::Isometry3d Apply(const Vector6d& step, const Eigen::Vector3d& c,
                        const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d w = step.head<3>();
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  if (w.norm() > 0) delta.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  delta.translation() = c - delta.linear() * c + step.tail<3>();
  Eigen::Isometry3d out = delta * pose;
  out.linear() = Eigen::Quaterniond(out.linear()).normalized().toRotationMatrix();
  return out;
}

}  // namespace

std::optional<StereoPoseRefinement> RefinePoseStereo(
    const StereoCameras& cameras, const std::vector<StereoPoseObservation>& observations,
    const Eigen::Isometry3d& initial, const StereoPoseRefineOptions& options) {
  if (!options.Check() || !initial.matrix().allFinite()) return std::nullopt;
  int used = 0;
  for (const auto& o : observations) {
    if (!std::isfinite(o.weight) || o.weight < 0) return std::nullopt;
    if (o.weight == 0) continue;
    if (!o.model_m.allFinite() || !o.left_px.allFinite() || !o.right_px.allFinite())
      return std::nullopt;
    ++used;
  }
  if (used < 3) return std::nullopt;
  StereoPoseRefinement out;
  out.world_from_model = initial;
  // Levenberg-Marquardt on the IRLS normal equations: a step is taken only when it lowers the
  // robust cost, so the result is never worse than the start.
  double lambda = 1e-4;
  for (int it = 0; it < options.max_iterations; ++it) {
    const Eigen::Vector3d c = Centroid(observations, out.world_from_model);
    Matrix6d h;
    Vector6d g;
    const auto cost = Cost(cameras, observations, out.world_from_model, c, options, &h, &g);
    if (!cost) return std::nullopt;
    bool stepped = false;
    for (int tries = 0; tries < 8 && !stepped; ++tries) {
      Matrix6d damped = h;
      damped.diagonal() += lambda * h.diagonal();
      const Eigen::LDLT<Matrix6d> ldlt(damped);
      if (ldlt.info() != Eigen::Success) return std::nullopt;
      const Vector6d step = -ldlt.solve(g);
      if (!step.allFinite()) return std::nullopt;
      const Eigen::Isometry3d next = Apply(step, c, out.world_from_model);
      const auto next_cost = Cost(cameras, observations, next, c, options, nullptr, nullptr);
      if (next_cost && *next_cost <= *cost) {
        out.world_from_model = next;
        lambda = std::max(1e-6, lambda * 0.3);
        stepped = true;
        out.iterations = it + 1;
        if (step.head<3>().norm() < options.converged_rad && step.tail<3>().norm() < 1e-6)
          it = options.max_iterations;  // converged
      } else {
        lambda *= 10;
      }
    }
    if (!stepped) break;  // no step lowers the cost: at the minimum
  }
  // A refinement that turned far from the spring fit has found another minimum (a feature
  // mismatched in a way the pixels alone cannot tell): keep the start.
  const double turned =
      Eigen::AngleAxisd(initial.linear().transpose() * out.world_from_model.linear()).angle();
  if (turned > options.max_change_deg * M_PI / 180.0) return std::nullopt;
  double sq = 0, wsum = 0;
  for (const auto& o : observations) {
    if (o.weight == 0) continue;
    const Eigen::Vector3d p = out.world_from_model * o.model_m;
    const auto l = cameras.Project(Eye::kLeft, p), r = cameras.Project(Eye::kRight, p);
    if (!l || !r) return std::nullopt;
    sq += o.weight * ((*l - o.left_px).squaredNorm() + (*r - o.right_px).squaredNorm());
    wsum += 2 * o.weight;
  }
  out.rms_px = std::sqrt(sq / wsum);
  return out;
}

}  // namespace ag
