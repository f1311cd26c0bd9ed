#include "core/sim/scenario_variants.h"

#include <algorithm>
#include <random>

namespace ag::sim {

Scenario RandomVariant(const Scenario& base, unsigned seed, const VariantRanges& v) {
  std::mt19937 rng(seed * 2654435761u + 12345u);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  Scenario s = base;
  s.name = base.name + "_variant_" + std::to_string(seed);
  s.seed = seed;
  const Eigen::Vector3d person_shift(v.person_dx_m * u(rng), 0.0, v.person_dz_m * u(rng));
  for (auto& p : s.person.path) p.position_m += person_shift;
  const double person_x = s.person.path.front().position_m.x();
  for (auto& o : s.objects) {
    o.position_m.x() += person_shift.x() + v.object_dx_m * u(rng);
    o.position_m.x() = std::clamp(o.position_m.x(), person_x - v.max_object_offset_m,
                                  person_x + v.max_object_offset_m);
    o.position_m.z() += v.object_dz_m * u(rng);
  }
  s.noise.gaze_sensor_sigma_deg =
      v.gaze_sigma_min_deg + (v.gaze_sigma_max_deg - v.gaze_sigma_min_deg) * unit(rng);
  return s;
}

}  // namespace ag::sim
