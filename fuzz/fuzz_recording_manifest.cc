// recording.json (core/sensors/recording.h): CheckStructure, nlohmann's parser and the typed
// field reads (j.value, get<>) that would throw nlohmann's own exceptions if a type check failed.
#include "core/sensors/recording.h"
#include "core/util/check.h"
#include "core/util/image_file.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (ag::fuzz::Quiet(), true);
  (void)quiet;
  if (size > (64 << 10)) return 0;  // a manifest is ~150 bytes
  try {
    const ag::RecordingManifest m =
        ag::ParseRecordingManifest(ag::fuzz::AsString(data, size), "fuzz/recording.json");
    AG_FUZZ_ASSERT(m.scenario_fnv1a64.empty() || m.scenario_fnv1a64.size() == 16,
                   m.scenario_fnv1a64);
    AG_FUZZ_ASSERT(m.image_width >= 1 && m.image_width <= ag::kMaxImageSidePx &&
                       m.image_height >= 1 && m.image_height <= ag::kMaxImageSidePx,
                   "image size");
  } catch (const ag::CheckError& e) {
    ag::fuzz::Rejected(e);
  }
  return 0;
}
