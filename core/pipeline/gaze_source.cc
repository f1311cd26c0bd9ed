#include "core/pipeline/gaze_source.h"

#include <cmath>

namespace ag {

std::vector<GazeSample> SimulatedGazeSource::SamplesUntil(double t) {
  std::vector<GazeSample> out;
  const long last = static_cast<long>(std::floor(t * sim::SimulatedGazeSensor::kRateHz + 1e-9));
  for (; next_ <= last; ++next_) {
    const auto m = sensor_.Sample(next_);
    if (!m) continue;
    GazeSample s;
    s.t_s = m->t_s;
    s.origin_m = m->head_position_m;
    s.direction = m->gaze_direction;
    s.confidence = m->confidence;
    out.push_back(s);
  }
  return out;
}

std::vector<GazeSample> RecordedGazeSource::SamplesUntil(double t) {
  std::vector<GazeSample> out;
  while (next_ < samples_.size() && samples_[next_].t_s <= t + 1e-9)
    out.push_back(samples_[next_++]);
  return out;
}

}  // namespace ag
