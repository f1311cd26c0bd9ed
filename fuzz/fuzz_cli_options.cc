// The CLI's option parser (app/cli/command_line.cc, compiled in): the input is split into
// arguments at '\0' or '\n' and parsed with a fixed set of valued options and switches, then
// every option is read as a value, a number and a vector. std::invalid_argument is the
// documented error; an accepted number or vector must be finite.
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli/command_line.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;
  std::vector<std::string> args;
  std::string cur;
  for (size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\0' || c == '\n') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (size > 0) args.push_back(cur);
  static const std::set<std::string> valued = {"scenario", "seed",   "duration", "target",
                                               "record",   "zoom",   "set",      "camera",
                                               "report",   "origin", ""};
  static const std::set<std::string> switches = {"realtime", "overwrite", "verbose", "-"};
  try {
    const ag::cli::CommandLine cl(args, valued, switches);
    for (const auto& name : valued) {
      const auto v = cl.Value(name);
      AG_FUZZ_ASSERT(v.has_value() == cl.Has(name), name);
      try {
        const double x = cl.Number(name, 1.5);
        AG_FUZZ_ASSERT(std::isfinite(x), name);
        AG_FUZZ_ASSERT(v || x == 1.5, name);
      } catch (const std::invalid_argument& e) {
        ag::fuzz::Rejected(e);
        AG_FUZZ_ASSERT(v.has_value(), name);
      }
      try {
        const auto p = cl.Vector3(name);
        AG_FUZZ_ASSERT(p.has_value() == v.has_value(), name);
        if (p) AG_FUZZ_ASSERT(p->allFinite(), name);
      } catch (const std::invalid_argument& e) {
        ag::fuzz::Rejected(e);
        AG_FUZZ_ASSERT(v.has_value(), name);
      }
    }
    for (const auto& name : switches) (void)cl.Has(name);
  } catch (const std::invalid_argument& e) {
    ag::fuzz::Rejected(e);
  }
  return 0;
}
