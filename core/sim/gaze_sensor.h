// A simulated gaze sensor: the stand-in for the commercial gaze tracker the active-gaze paper
// assumed. At 60 Hz it reports the person's head pose and gaze direction in the world frame with a
// confidence, Gaussian noise and random drop-outs (NoiseSpec). Deterministic: sample n depends only
// on the scenario seed and n. Const and thread-safe.
#pragma once

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/sim/world.h"

namespace ag::sim {

struct GazeMeasurement {
  double t_s = 0.0;
  Eigen::Vector3d head_position_m = Eigen::Vector3d::Zero();  // gaze origin (head origin), world
  Eigen::Quaterniond head_rotation = Eigen::Quaterniond::Identity();  // world_from_head
  Eigen::Vector3d gaze_direction = Eigen::Vector3d::UnitZ();          // unit, world
  double yaw_deg = 0.0, pitch_deg = 0.0;                              // docs/geometry.md convention
  double confidence = 0.0;                                            // 0..1
};

class SimulatedGazeSensor {
 public:
  static constexpr double kRateHz = 60.0;
  explicit SimulatedGazeSensor(const World& world);

  // The measurement of sample n (taken at t = n / 60 s); nullopt for a drop-out or no person.
  std::optional<GazeMeasurement> Sample(long n) const;
  // The latest sample at or before t.
  std::optional<GazeMeasurement> Latest(double t_s) const {
    return Sample(static_cast<long>(t_s * kRateHz + 1e-9));
  }

 private:
  const World& world_;
};

}  // namespace ag::sim
