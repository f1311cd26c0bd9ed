// Reading a file for a parser that an input could otherwise drive out of bounds: OpenCV's
// FileStorage (YAML, JSON and XML) recurses once per nesting level, so a few hundred KB of "[[[["
// overflows the stack. Every loader of a structured file reads it through ReadBoundedText, which
// refuses it, with an error naming the file, before any parser sees it. Thread-safe (no state).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace ag {

struct TextLimits {
  std::size_t max_bytes = 1 << 20;  // a camera, face model or skin chart file is 1-20 KB
  int max_depth = 32;               // flow brackets or block indentation; the formats use <= 4
  // Every '[', '{' and '<' counted wherever it stands (also inside quotes and comments, which a
  // scanner could read differently from the parser): bounds the parser's recursion whatever the
  // quoting. The largest shipped file (a face model) has about 60.
  int max_openings = 1024;
};

// The whole file; throws CheckError "PATH: WHAT not found or unreadable", "... larger than N
// bytes", or CheckStructure's errors.
std::string ReadBoundedText(const std::string& path, const std::string& what,
                            const TextLimits& limits = {});

// Throws CheckError "ORIGIN: WHAT ..." if `text` holds a NUL byte, exceeds the size, nests flow
// collections or block indentation deeper than max_depth, or holds more openings than allowed.
void CheckStructure(std::string_view text, const std::string& origin, const std::string& what,
                    const TextLimits& limits = {});

}  // namespace ag
