#include "core/util/strict_number.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include "core/util/check.h"

namespace ag {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// The grammar, checked before from_chars (which would also take "inf", "nan" and "1e").
bool IsPlainDecimal(std::string_view s, bool allow_fraction) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < s.size() && IsDigit(s[i])) ++i, ++digits;
  if (allow_fraction && i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && IsDigit(s[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (allow_fraction && i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    while (i < s.size() && IsDigit(s[i])) ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == s.size();
}

std::string_view WithoutPlus(std::string_view s) {
  return !s.empty() && s[0] == '+' ? s.substr(1) : s;
}

}  // namespace

std::optional<double> ParseStrictDouble(std::string_view text) {
  if (text.size() > 64 || !IsPlainDecimal(text, true)) return std::nullopt;
  const std::string_view s = WithoutPlus(text);
  double out = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  // out_of_range: the value overflows (1e999) or underflows to a denormal or zero (1e-999);
  // both are refused rather than rounded silently.
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(out)) return std::nullopt;
  // A subnormal (5e-324) has lost its precision: no measured quantity is one.
  if (out != 0.0 && std::abs(out) < std::numeric_limits<double>::min()) return std::nullopt;
  // "1e-999" parses to 0 on some libraries: a zero must be written as one.
  if (out == 0.0 && s.substr(0, s.find_first_of("eE")).find_first_of("123456789") !=
                        std::string_view::npos)
    return std::nullopt;
  return out;
}

std::optional<std::int64_t> ParseStrictInt(std::string_view text) {
  if (text.size() > 32 || !IsPlainDecimal(text, false)) return std::nullopt;
  const std::string_view s = WithoutPlus(text);
  std::int64_t out = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return out;
}

double ParseNumberOrThrow(std::string_view text, const std::string& where) {
  const auto v = ParseStrictDouble(text);
  THROW_CHECK_MSG(v.has_value(), where << ": not a number: '" << QuoteForError(text) << "'");
  return *v;
}

std::string QuoteForError(std::string_view text, std::size_t max_chars) {
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < max_chars; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (text.size() > max_chars) out += "...";
  return out;
}

}  // namespace ag
