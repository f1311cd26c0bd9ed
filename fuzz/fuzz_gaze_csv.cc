// gaze.csv (core/sensors/recording.h): header, 8 columns, strict numbers, unit directions.
#include <cmath>

#include "core/sensors/recording.h"
#include "core/util/check.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (ag::fuzz::Quiet(), true);
  (void)quiet;
  if (size > (256 << 10)) return 0;
  try {
    const auto samples = ag::ParseRecordedGaze(ag::fuzz::AsString(data, size), "fuzz/gaze.csv");
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const auto& g = samples[i];
      AG_FUZZ_ASSERT(g.origin_m.allFinite() && g.direction.allFinite() &&
                         std::abs(g.direction.norm() - 1.0) <= 1e-3 && g.confidence >= 0 &&
                         g.confidence <= 1,
                     std::to_string(i));
      AG_FUZZ_ASSERT(i == 0 || g.t_s >= samples[i - 1].t_s, std::to_string(i));
    }
  } catch (const ag::CheckError& e) {
    ag::fuzz::Rejected(e);
  }
  return 0;
}
