// The Kalman filter of the active-gaze paper (eq 13-14): the person's 3-D position as three
// independent constant-velocity axes, process covariance Q = sigma_v [dt^4/4, dt^3/2; dt^3/2, dt^2]
// per axis, and measurement deviations from the stereo field of view (Fig. 8): sigma_mx = w z /
// (2 fx), sigma_my = h z / (2 fy), sigma_mz = b/4 (tan(gamma + theta) - tan(gamma - theta)) with
// theta = atan(w / (2 fx)) and gamma = atan(2 z / b). Beside the paper's position measurements,
// a linear measurement of the velocity (the person's image motion from the optical flow, which
// sees only the two components across the line of sight) couples the axes: the state is kept as
// one 6-vector with a full covariance. Not thread-safe.
#pragma once

#include <Eigen/Core>

namespace ag {

struct KalmanOptions {
  // The paper's sigma_v (process noise, (m/s^2)^2) is not given. With Fig. 8's measurement
  // deviations (the field of view's size: about 1.2 m across at 2 m) a small sigma_v leaves the
  // filter coasting on for a second after a walking person stops; 200 follows a 3 km/h walk and
  // its stops (walk_3kmh: depth RMSE 0.12 m Kalman vs 0.13 m raw; with 4: 0.15 vs 0.09).
  double sigma_v = 200.0;
  bool Check() const { return sigma_v > 0; }
};

class ConstantVelocityKalman3 {
 public:
  explicit ConstantVelocityKalman3(const KalmanOptions& options = {});

  bool Initialised() const { return initialised_; }
  // Starts at a measurement with zero velocity (velocity variance `velocity_sigma`^2).
  void Reset(const Eigen::Vector3d& position_m, const Eigen::Vector3d& sigma_m,
             double velocity_sigma_m_s = 1.0);
  void Predict(double dt_s);
  // Per-axis measurement standard deviations (m). A non-finite measurement is ignored (false).
  bool Update(const Eigen::Vector3d& measurement_m, const Eigen::Vector3d& sigma_m);
  // A measurement z = A v of the velocity (m/s in, z in the rows' units) with independent
  // deviations per row. Ignored (false) before a start, or when anything is non-finite.
  bool UpdateVelocity(const Eigen::Matrix<double, 2, 3>& a, const Eigen::Vector2d& z,
                      const Eigen::Vector2d& sigma);

  // Without measurements for a while the person has most likely stopped (a still person gives no
  // motion cue): the velocity is set to zero and its covariance to `velocity_sigma`^2, the
  // position and its covariance stay.
  void StopMotion(double velocity_sigma_m_s = 1.0);

  Eigen::Vector3d Position() const;
  Eigen::Vector3d Velocity() const;
  Eigen::Vector3d PositionSigma() const;
  Eigen::Vector3d VelocitySigma() const;
  // Where the filter expects the person dt ahead, without changing its state.
  Eigen::Vector3d PredictedPosition(double dt_s) const { return Position() + Velocity() * dt_s; }

 private:
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  template <int M>
  void UpdateLinear(const Eigen::Matrix<double, M, 6>& h, const Eigen::Matrix<double, M, 1>& z,
                    const Eigen::Matrix<double, M, 1>& sigma);
  KalmanOptions options_;
  Vector6 x_ = Vector6::Zero();  // position (m), velocity (m/s)
  Matrix6 p_ = Matrix6::Identity();
  bool initialised_ = false;
};

// Fig. 8's measurement standard deviations for a point at depth z (m) seen by the stereo pair.
Eigen::Vector3d FieldOfViewMeasurementSigmas(double z_m, int width, int height, double fx,
                                             double fy, double baseline_m);

}  // namespace ag
