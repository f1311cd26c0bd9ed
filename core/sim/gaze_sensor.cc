#include "core/sim/gaze_sensor.h"

#include <cmath>
#include <random>

#include "core/geometry/gaze_line.h"
#include "core/geometry/rotation.h"

namespace ag::sim {

SimulatedGazeSensor::SimulatedGazeSensor(const World& world) : world_(world) {}

std::optional<GazeMeasurement> SimulatedGazeSensor::Sample(long n) const {
  if (n < 0) return std::nullopt;
  const double t = n / kRateHz;
  const WorldState s = world_.StateAt(t);
  if (!s.person.present) return std::nullopt;
  const NoiseSpec& noise = world_.GetScenario().noise;
  std::mt19937_64 rng((static_cast<std::uint64_t>(world_.GetScenario().seed) << 32) ^
                      static_cast<std::uint64_t>(n) ^ 0x5DEECE66Dull);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  if (unit(rng) < noise.gaze_sensor_dropout) return std::nullopt;
  if ((s.person.HeadOrigin() - world_.RobotHeadPoint()).norm() > noise.gaze_sensor_range_m)
    return std::nullopt;

  // Confidence falls as the face turns away from the robot head (trackers lose the eyes beyond
  // ~60 deg) and varies a little from sample to sample.
  const Eigen::Vector3d head_forward = s.person.world_from_head.linear().col(2);
  const Eigen::Vector3d to_robot = (world_.RobotHeadPoint() - s.person.HeadOrigin()).normalized();
  const double facing = std::acos(std::clamp(head_forward.dot(to_robot), -1.0, 1.0));
  double confidence = 0.95 * std::clamp(1.0 - (RadToDeg(facing) - 30.0) / 40.0, 0.0, 1.0);
  confidence = std::clamp(confidence - 0.1 * unit(rng), 0.0, 1.0);
  if (confidence <= 0.0) return std::nullopt;

  GazeMeasurement m;
  m.t_s = t;
  m.confidence = confidence;
  m.head_position_m =
      s.person.HeadOrigin() +
      noise.gaze_sensor_head_sigma_m * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  m.head_rotation = Eigen::Quaterniond(s.person.world_from_head.linear());
  double yaw, pitch;
  YawPitchFromGazeDirection(s.person.GazeDirection(), &yaw, &pitch);
  // Noise grows as confidence falls (sigma / confidence, capped at 3 sigma).
  const double sigma = DegToRad(noise.gaze_sensor_sigma_deg) * std::min(3.0, 0.9 / confidence);
  yaw += sigma * normal(rng);
  pitch += sigma * normal(rng);
  m.gaze_direction = GazeDirectionFromYawPitch(yaw, pitch);
  m.yaw_deg = RadToDeg(yaw);
  m.pitch_deg = RadToDeg(pitch);
  return m;
}

}  // namespace ag::sim
