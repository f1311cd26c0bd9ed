// telemetry.csv (core/sensors/recording.h): header, CSV cells, strict numbers, ordering and the
// gap and frame-rate checks. Accepted rows must satisfy what ParseTelemetry documents.
#include <cmath>

#include "core/sensors/recording.h"
#include "core/util/check.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (ag::fuzz::Quiet(), true);
  (void)quiet;
  if (size > (256 << 10)) return 0;
  try {
    const auto rows = ag::ParseTelemetry(ag::fuzz::AsString(data, size), "fuzz/telemetry.csv");
    AG_FUZZ_ASSERT(!rows.empty(), "no rows");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      AG_FUZZ_ASSERT(r.t_s >= 0 && r.t_s <= 1e7 && r.zoom >= 0.5 && r.zoom <= 100.0,
                     std::to_string(i));
      AG_FUZZ_ASSERT(i == 0 || (r.frame > rows[i - 1].frame && r.t_s > rows[i - 1].t_s),
                     std::to_string(i));
      // The first frame may come at any time (a recording started mid-run); gaps are bounded.
      AG_FUZZ_ASSERT(i == 0 || r.t_s - rows[i - 1].t_s <= ag::kMaxTelemetryGapS,
                     std::to_string(i));
    }
    const double hz = ag::TelemetryFrameRateHz(rows);
    AG_FUZZ_ASSERT(std::isfinite(hz) && hz > 0, std::to_string(hz));
  } catch (const ag::CheckError& e) {
    ag::fuzz::Rejected(e);
  }
  return 0;
}
