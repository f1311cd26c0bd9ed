// Strict numbers (core/util/strict_number.h). Properties:
//  - an accepted double is finite and its text holds only [+-0-9.eE];
//  - an accepted integer's text is also an accepted double of the same value (to rounding);
//  - "%.17g" of any finite normal double or zero (the first 8 input bytes taken as one) parses
//    back to exactly that double, sign included; a subnormal one is refused (documented: an
//    underflow to a denormal is refused rather than rounded).
#include <cinttypes>
#include <cmath>
#include <cstring>
#include <string_view>

#include "core/util/check.h"
#include "core/util/strict_number.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::optional<double> d = ag::ParseStrictDouble(text);
  if (d) {
    AG_FUZZ_ASSERT(std::isfinite(*d) && std::fpclassify(*d) != FP_SUBNORMAL, std::string(text));
    AG_FUZZ_ASSERT(text.find_first_not_of("+-0123456789.eE") == std::string_view::npos,
                   std::string(text));
  }
  const std::optional<std::int64_t> i = ag::ParseStrictInt(text);
  if (i) {
    AG_FUZZ_ASSERT(text.find_first_not_of("+-0123456789") == std::string_view::npos,
                   std::string(text));
    AG_FUZZ_ASSERT(d.has_value() && *d == static_cast<double>(*i), std::string(text));
  }
  try {
    const double v = ag::ParseNumberOrThrow(text, "fuzz");
    AG_FUZZ_ASSERT(d && v == *d, std::string(text));
  } catch (const ag::CheckError& e) {
    ag::fuzz::Rejected(e);
    AG_FUZZ_ASSERT(!d, std::string(text));
  }
  const std::string quoted = ag::QuoteForError(text);
  AG_FUZZ_ASSERT(quoted.size() <= 43, quoted);

  if (size >= 8) {
    double x;
    std::memcpy(&x, data, sizeof(x));
    if (std::isfinite(x)) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%.17g", x);
      const std::optional<double> back = ag::ParseStrictDouble(buf);
      if (std::fpclassify(x) == FP_SUBNORMAL) {
        AG_FUZZ_ASSERT(!back.has_value(), buf);
      } else {
        AG_FUZZ_ASSERT(back.has_value() && *back == x, buf);
        AG_FUZZ_ASSERT(std::signbit(*back) == std::signbit(x), buf);
      }
    }
  }
  return 0;
}
