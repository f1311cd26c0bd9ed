#include "core/estimation/kalman.h"

#include <cmath>

#include "core/util/check.h"

namespace ag {

ConstantVelocityKalman3::ConstantVelocityKalman3(const KalmanOptions& options) : options_(options) {
  THROW_CHECK_MSG(options_.Check(), "invalid Kalman options");
}

void ConstantVelocityKalman3::Reset(const Eigen::Vector3d& position, const Eigen::Vector3d& sigma,
                                    double velocity_sigma) {
  THROW_CHECK_MSG(position.allFinite() && sigma.allFinite() && (sigma.array() > 0).all(),
                  "the Kalman filter needs a finite start");
  for (int i = 0; i < 3; ++i) {
    axes_[i].x = Eigen::Vector2d(position(i), 0.0);
    axes_[i].p = Eigen::Vector2d(sigma(i) * sigma(i), velocity_sigma * velocity_sigma).asDiagonal();
  }
  initialised_ = true;
}

void ConstantVelocityKalman3::Predict(double dt) {
  THROW_CHECK_MSG(std::isfinite(dt) && dt >= 0, "Kalman predict needs dt >= 0");
  if (!initialised_ || dt == 0) return;
  Eigen::Matrix2d f;
  f << 1, dt, 0, 1;
  Eigen::Matrix2d q;  // eq 13
  q << dt * dt * dt * dt / 4, dt * dt * dt / 2, dt * dt * dt / 2, dt * dt;
  q *= options_.sigma_v;
  for (Axis& a : axes_) {
    a.x = f * a.x;
    a.p = f * a.p * f.transpose() + q;
  }
}

bool ConstantVelocityKalman3::Update(const Eigen::Vector3d& m, const Eigen::Vector3d& sigma) {
  if (!m.allFinite() || !sigma.allFinite() || !(sigma.array() > 0).all()) return false;
  if (!initialised_) {
    Reset(m, sigma);
    return true;
  }
  for (int i = 0; i < 3; ++i) {  // eq 14: H = [1 0], R = sigma^2
    Axis& a = axes_[i];
    const double s = a.p(0, 0) + sigma(i) * sigma(i);
    const Eigen::Vector2d k = a.p.col(0) / s;
    a.x += k * (m(i) - a.x(0));
    a.p = (Eigen::Matrix2d::Identity() - k * Eigen::RowVector2d(1, 0)) * a.p;
  }
  return true;
}

Eigen::Vector3d ConstantVelocityKalman3::Position() const {
  return {axes_[0].x(0), axes_[1].x(0), axes_[2].x(0)};
}
void ConstantVelocityKalman3::StopMotion(double velocity_sigma_m_s) {
  THROW_CHECK_MSG(std::isfinite(velocity_sigma_m_s) && velocity_sigma_m_s > 0,
                  "a velocity deviation must be positive");
  for (auto& a : axes_) {
    a.x(1) = 0;
    a.p(0, 1) = a.p(1, 0) = 0;
    a.p(1, 1) = velocity_sigma_m_s * velocity_sigma_m_s;
  }
}

Eigen::Vector3d ConstantVelocityKalman3::Velocity() const {
  return {axes_[0].x(1), axes_[1].x(1), axes_[2].x(1)};
}
Eigen::Vector3d ConstantVelocityKalman3::PositionSigma() const {
  return {std::sqrt(axes_[0].p(0, 0)), std::sqrt(axes_[1].p(0, 0)), std::sqrt(axes_[2].p(0, 0))};
}

Eigen::Vector3d FieldOfViewMeasurementSigmas(double z, int width, int height, double fx, double fy,
                                             double b) {
  THROW_CHECK_MSG(z > 0 && fx > 0 && fy > 0 && b > 0 && width > 0 && height > 0,
                  "field-of-view sigmas need positive depth, focal lengths and baseline");
  const double theta = std::atan(width / (2.0 * fx));
  const double gamma = std::atan(2.0 * z / b);
  const double sz = b / 4.0 * std::abs(std::tan(gamma + theta) - std::tan(gamma - theta));
  return {width * z / (2.0 * fx), height * z / (2.0 * fy), sz};
}

}  // namespace ag
