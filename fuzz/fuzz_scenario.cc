// Scenario JSON (core/sim/scenario.h): CheckStructure, nlohmann's parser and the field reader.
#include "core/sim/scenario.h"
#include "core/util/check.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (ag::fuzz::Quiet(), true);
  (void)quiet;
  if (size > (64 << 10)) return 0;  // scenarios are ~1 KB; the reader is linear anyway
  try {
    const ag::sim::Scenario s = ag::sim::ParseScenario(ag::fuzz::AsString(data, size), "fuzz.json");
    // What the parser promises on success.
    AG_FUZZ_ASSERT(!s.name.empty() && !s.person.path.empty(), s.name);
    AG_FUZZ_ASSERT(s.duration_s >= 0.01 && s.duration_s <= 3600.0, std::to_string(s.duration_s));
    for (const auto& o : s.objects) {
      AG_FUZZ_ASSERT(s.FindObject(o.id) == &o, o.id);  // ids are unique
      AG_FUZZ_ASSERT(ag::sim::ObjectTypeName(o.type)[0] != '?', o.id);
    }
  } catch (const ag::CheckError& e) {
    ag::fuzz::Rejected(e);
  }
  return 0;
}
