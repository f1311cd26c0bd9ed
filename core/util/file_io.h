// Writing text files so that a failure is an error naming the file and never destroys what was
// saved before. Thread-safe (no shared state).
#pragma once

#include <string>

namespace ag {

// Writes `text` to `path` (binary, truncating). Throws CheckError naming `what` and `shown_path`
// (default: `path`; a temporary file's errors name the file it stands for).
void WriteTextFile(const std::string& path, const std::string& text, const std::string& what,
                   const std::string& shown_path = "");

// WriteTextFile to `path`.tmp, then renames it over `path`.
void ReplaceTextFile(const std::string& path, const std::string& text, const std::string& what);

}  // namespace ag
