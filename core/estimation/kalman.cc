#include "core/estimation/kalman.h"

#include <cmath>

#include <Eigen/Dense>

#include "core/util/check.h"

namespace ag {

ConstantVelocityKalman3::ConstantVelocityKalman3(const KalmanOptions& options) : options_(options) {
  THROW_CHECK_MSG(options_.Check(), "invalid Kalman options");
}

void ConstantVelocityKalman3::Reset(const Eigen::Vector3d& position, const Eigen::Vector3d& sigma,
                                    double velocity_sigma) {
  THROW_CHECK_MSG(position.allFinite() && sigma.allFinite() && (sigma.array() > 0).all(),
                  "the Kalman filter needs a finite start");
  x_.setZero();
  x_.head<3>() = position;
  p_.setZero();
  p_.topLeftCorner<3, 3>() = sigma.cwiseAbs2().asDiagonal();
  p_.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * velocity_sigma * velocity_sigma;
  initialised_ = true;
}

void ConstantVelocityKalman3::Predict(double dt) {
  THROW_CHECK_MSG(std::isfinite(dt) && dt >= 0, "Kalman predict needs dt >= 0");
  if (!initialised_ || dt == 0) return;
  Matrix6 f = Matrix6::Identity();
  f.topRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * dt;
  Matrix6 q;  // eq 13, per axis
  const Eigen::Matrix3d i3 = Eigen::Matrix3d::Identity();
  q << i3 * (dt * dt * dt * dt / 4), i3 * (dt * dt * dt / 2), i3 * (dt * dt * dt / 2), i3 * dt * dt;
  x_ = f * x_;
  p_ = f * p_ * f.transpose() + q * options_.sigma_v;
}

template <int M>
void ConstantVelocityKalman3::UpdateLinear(const Eigen::Matrix<double, M, 6>& h,
                                           const Eigen::Matrix<double, M, 1>& z,
                                           const Eigen::Matrix<double, M, 1>& sigma) {
  using MatrixM = Eigen::Matrix<double, M, M>;
  const MatrixM s = h * p_ * h.transpose() + MatrixM(sigma.cwiseAbs2().asDiagonal());
  const Eigen::Matrix<double, 6, M> k = p_ * h.transpose() * s.inverse();
  x_ += k * (z - h * x_);
  p_ = (Matrix6::Identity() - k * h) * p_;
  p_ = 0.5 * (p_ + p_.transpose()).eval();  // keep it symmetric against rounding
}

bool ConstantVelocityKalman3::Update(const Eigen::Vector3d& m, const Eigen::Vector3d& sigma) {
  if (!m.allFinite() || !sigma.allFinite() || !(sigma.array() > 0).all()) return false;
  if (!initialised_) {
    Reset(m, sigma);
    return true;
  }
  Eigen::Matrix<double, 3, 6> h = Eigen::Matrix<double, 3, 6>::Zero();  // eq 14: H = [I 0]
  h.leftCols<3>().setIdentity();
  UpdateLinear<3>(h, m, sigma);
  return true;
}

bool ConstantVelocityKalman3::UpdateVelocity(const Eigen::Matrix<double, 2, 3>& a,
                                             const Eigen::Vector2d& z,
                                             const Eigen::Vector2d& sigma) {
  if (!initialised_ || !a.allFinite() || !z.allFinite() || !sigma.allFinite() ||
      !(sigma.array() > 0).all())
    return false;
  Eigen::Matrix<double, 2, 6> h = Eigen::Matrix<double, 2, 6>::Zero();
  h.rightCols<3>() = a;
  UpdateLinear<2>(h, z, sigma);
  return true;
}

void ConstantVelocityKalman3::StopMotion(double velocity_sigma_m_s) {
  THROW_CHECK_MSG(std::isfinite(velocity_sigma_m_s) && velocity_sigma_m_s > 0,
                  "a velocity deviation must be positive");
  x_.tail<3>().setZero();
  p_.topRightCorner<3, 3>().setZero();
  p_.bottomLeftCorner<3, 3>().setZero();
  p_.bottomRightCorner<3, 3>() =
      Eigen::Matrix3d::Identity() * velocity_sigma_m_s * velocity_sigma_m_s;
}

Eigen::Vector3d ConstantVelocityKalman3::Position() const { return x_.head<3>(); }
Eigen::Vector3d ConstantVelocityKalman3::Velocity() const { return x_.tail<3>(); }
Eigen::Vector3d ConstantVelocityKalman3::PositionSigma() const {
  return p_.diagonal().head<3>().cwiseSqrt();
}
Eigen::Vector3d ConstantVelocityKalman3::VelocitySigma() const {
  return p_.diagonal().tail<3>().cwiseSqrt();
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
