#include "core/pipeline/gaze_source.h"

#include <cmath>

namespace ag {

// A sample belongs to a frame when it was taken up to 1 us after the frame's time: clocks count
// whole nanoseconds, so a sample and a frame at the same instant may differ by a nanosecond. The
// same rule for live and recorded samples keeps a replay identical to its run.
constexpr double kSameInstantS = 1e-6;

std::vector<GazeSample> SimulatedGazeSource::SamplesUntil(double t) {
  std::vector<GazeSample> out;
  const long last =
      static_cast<long>(std::floor((t + kSameInstantS) * sim::SimulatedGazeSensor::kRateHz));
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
  while (next_ < samples_.size() && samples_[next_].t_s <= t + kSameInstantS)
    out.push_back(samples_[next_++]);
  return out;
}

}  // namespace ag
