#include "core/calibration/zoom_centre.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace ag::calib {
namespace {

struct Line {
  Eigen::Vector2d point, direction;  // direction unit
};

// Total least squares: the line through the centroid along the scatter's principal axis.
Line FitLine(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& p : points) scatter += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  return {mean, eig.eigenvectors().col(1)};
}

double Extent(const std::vector<Eigen::Vector2d>& points) {
  double extent = 0;
  for (const auto& a : points)
    for (const auto& b : points) extent = std::max(extent, (a - b).norm());
  return extent;
}

Eigen::Vector2d Normal(double theta) { return {-std::sin(theta), std::cos(theta)}; }

}  // namespace

bool ZoomCentreOptions::Check() const {
  return min_orbits >= 2 && min_points_per_orbit >= 2 && min_extent_px >= 0 &&
         std::isfinite(min_extent_px);
}

ZoomCentreFit FitZoomCentre(const std::vector<ZoomOrbit>& orbits,
                            const ZoomCentreOptions& options) {
  if (!options.Check()) throw std::invalid_argument("zoom centre: invalid options");
  ZoomCentreFit fit;
  std::vector<const ZoomOrbit*> used;
  for (const auto& o : orbits) {
    bool finite = true;
    for (const auto& p : o.points) finite = finite && p.allFinite();
    if (!finite || static_cast<int>(o.points.size()) < options.min_points_per_orbit ||
        Extent(o.points) < options.min_extent_px) {
      ++fit.orbits_rejected;
      continue;
    }
    used.push_back(&o);
  }
  if (static_cast<int>(used.size()) < options.min_orbits)
    throw std::runtime_error("zoom centre: " + std::to_string(used.size()) +
                             " usable point orbits (at least " +
                             std::to_string(options.min_orbits) +
                             " needed: keep the board in view and still through the whole zoom "
                             "sweep)");
  // Initial centre: sum over lines of the squared distance, each line weighted by its length
  // squared (a longer orbit's direction is better determined).
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  std::vector<double> theta;
  for (const ZoomOrbit* o : used) {
    const Line line = FitLine(o->points);
    const Eigen::Vector2d n(-line.direction.y(), line.direction.x());
    const double w = std::pow(Extent(o->points), 2);
    a += w * n * n.transpose();
    b += w * n * n.dot(line.point);
    theta.push_back(std::atan2(line.direction.y(), line.direction.x()));
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> conditioning(a);
  if (conditioning.eigenvalues()(0) < 1e-6 * conditioning.eigenvalues()(1))
    throw std::runtime_error(
        "zoom centre: the point orbits are parallel (use board points spread around the image "
        "centre)");
  Eigen::Vector2d c = a.ldlt().solve(b);
  // Gauss-Newton over (c, theta_i): residual r_ij = n(theta_i) . (p_ij - c).
  const int n_lines = static_cast<int>(used.size());
  for (int iteration = 0; iteration < 20; ++iteration) {
    Eigen::MatrixXd jtj = Eigen::MatrixXd::Zero(2 + n_lines, 2 + n_lines);
    Eigen::VectorXd jtr = Eigen::VectorXd::Zero(2 + n_lines);
    for (int i = 0; i < n_lines; ++i) {
      const Eigen::Vector2d n = Normal(theta[i]), dn(-std::cos(theta[i]), -std::sin(theta[i]));
      for (const auto& p : used[i]->points) {
        Eigen::VectorXd j = Eigen::VectorXd::Zero(2 + n_lines);
        j.head<2>() = -n;
        j(2 + i) = dn.dot(p - c);
        const double r = n.dot(p - c);
        jtj += j * j.transpose();
        jtr += j * r;
      }
    }
    jtj.diagonal().array() += 1e-9;
    const Eigen::VectorXd step = jtj.ldlt().solve(-jtr);
    if (!step.allFinite()) break;
    c += step.head<2>();
    for (int i = 0; i < n_lines; ++i) theta[i] += step(2 + i);
    if (step.norm() < 1e-10) break;
  }
  if (!c.allFinite()) throw std::runtime_error("zoom centre: the fit diverged");
  double total = 0;
  int count = 0;
  for (int i = 0; i < n_lines; ++i) {
    const Eigen::Vector2d n = Normal(theta[i]);
    double sum = 0;
    for (const auto& p : used[i]->points) sum += std::pow(n.dot(p - c), 2);
    fit.orbit_ids.push_back(used[i]->id);
    fit.orbit_residual_px.push_back(std::sqrt(sum / used[i]->points.size()));
    total += sum;
    count += static_cast<int>(used[i]->points.size());
  }
  fit.centre_px = c;
  fit.rms_px = std::sqrt(total / count);
  return fit;
}

std::vector<ZoomOrbit> OrbitsFromDetections(const std::vector<BoardDetection>& by_zoom) {
  std::map<int, ZoomOrbit> orbits;
  for (const auto& d : by_zoom)
    for (std::size_t i = 0; i < d.ids.size(); ++i) {
      ZoomOrbit& o = orbits[d.ids[i]];
      o.id = d.ids[i];
      o.points.emplace_back(d.image_points[i].x, d.image_points[i].y);
    }
  std::vector<ZoomOrbit> out;
  for (auto& [id, o] : orbits) out.push_back(std::move(o));
  return out;
}

}  // namespace ag::calib
