// Strict number parsing for every text a user or a file hands the program (command lines,
// recordings, --set lists): a plain decimal number and nothing else. No hex ("0x10"), no "inf" or
// "nan", no leading or trailing junk or spaces, no silent rounding of an out-of-range value, and
// the same result in every locale (std::from_chars, never strtod). Thread-safe (no state).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ag {

// A finite decimal number: [+-]digits[.digits][(e|E)[+-]digits], or nullopt.
std::optional<double> ParseStrictDouble(std::string_view text);
// A whole decimal number [+-]digits within int64, or nullopt.
std::optional<std::int64_t> ParseStrictInt(std::string_view text);

// ParseStrictDouble, or throws CheckError "WHERE: not a number: 'TEXT'" (the text shortened).
double ParseNumberOrThrow(std::string_view text, const std::string& where);

// `text` shortened to `max_chars` for an error message, with non-printable bytes shown as '?'.
std::string QuoteForError(std::string_view text, std::size_t max_chars = 40);

}  // namespace ag
