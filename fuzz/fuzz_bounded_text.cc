// The bounded-text guard (core/util/bounded_text.h) with the default limits and with tight ones
// (so every refusal is reachable in small inputs). Properties of accepted text: no NUL byte, at
// most max_bytes, at most max_openings of '[', '{', '<', and flow nesting at most max_depth.
#include <algorithm>
#include <string>
#include <string_view>

#include "core/util/bounded_text.h"
#include "core/util/check.h"
#include "fuzz/fuzz_common.h"

namespace {

void Check(std::string_view text, const ag::TextLimits& limits) {
  bool accepted = true;
  try {
    ag::CheckStructure(text, "fuzz", "text", limits);
  } catch (const ag::CheckError& e) {
    ag::fuzz::Rejected(e);
    accepted = false;
  }
  if (!accepted) return;
  AG_FUZZ_ASSERT(text.size() <= limits.max_bytes, "size");
  int openings = 0, flow = 0, max_flow = 0;
  for (const char c : text) {
    AG_FUZZ_ASSERT(c != '\0', "NUL accepted");
    if (c == '[' || c == '{' || c == '<') ++openings;
    if (c == '[' || c == '{') max_flow = std::max(max_flow, ++flow);
    if ((c == ']' || c == '}') && flow > 0) --flow;
  }
  AG_FUZZ_ASSERT(openings <= limits.max_openings, std::to_string(openings));
  AG_FUZZ_ASSERT(max_flow <= limits.max_depth, std::to_string(max_flow));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Check(text, ag::TextLimits{});
  ag::TextLimits tight;
  tight.max_bytes = 2048;
  tight.max_depth = 3;
  tight.max_openings = 12;
  Check(text, tight);
  return 0;
}
