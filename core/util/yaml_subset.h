// The YAML that ActiveGaze's files use (camera models, face models, skin charts: what OpenCV's
// FileStorage writes), checked line by line before OpenCV's parser sees it. OpenCV's own YAML
// parser hangs or throws std::length_error on a few malformed bytes (fuzz/README.md lists the
// inputs the fuzzers found), so only this subset reaches it. Thread-safe (no state).
#pragma once

#include <string>
#include <string_view>

namespace ag {

// Throws CheckError "ORIGIN: line N: WHAT ..." unless every line is one of:
//   "%YAML:1.0" (first line only), "---", "...", blank, or a "#" comment;
//   INDENT KEY ":" [" " VALUE]   (KEY: letters, digits, '_', not starting with a digit);
//   INDENT "-" [" " VALUE]       (a sequence entry);
//   a continuation of a flow collection ("[ ... ]", "{ ... }") opened on an earlier line;
// with VALUE a plain scalar (no leading ':', '-' but in a negative number, '?', '[', ']', '{',
// '}', ',', '&', '*', '!', '|', '>', '%', '@', '`', quote), a double-quoted string closed on its line, "!!opencv-matrix",
// or a flow collection. Indentation is spaces only. An opencv-matrix's "rows" and "cols" must be
// whole numbers from 1 to 1024.
void CheckYamlSubset(std::string_view text, const std::string& origin, const std::string& what);

}  // namespace ag
