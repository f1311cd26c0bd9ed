#include "core/util/bounded_text.h"

#include <fstream>
#include <iterator>

#include "core/util/check.h"

namespace ag {

std::string ReadBoundedText(const std::string& path, const std::string& what,
                            const TextLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  THROW_CHECK_MSG(in.good(), path << ": " << what << " not found or unreadable");
  std::string text;
  char buffer[1 << 14];
  while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    THROW_CHECK_MSG(text.size() <= limits.max_bytes,
                    path << ": " << what << " larger than " << limits.max_bytes << " bytes");
  }
  THROW_CHECK_MSG(!in.bad(), path << ": cannot read " << what);
  CheckStructure(text, path, what, limits);
  return text;
}

void CheckStructure(std::string_view text, const std::string& origin, const std::string& what,
                    const TextLimits& limits) {
  THROW_CHECK_MSG(text.size() <= limits.max_bytes,
                  origin << ": " << what << " larger than " << limits.max_bytes << " bytes");
  int flow = 0, openings = 0, line = 1;
  bool at_line_start = true;
  int indent = 0, dashes = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    THROW_CHECK_MSG(c != '\0', origin << ": line " << line << ": " << what << " holds a NUL byte");
    if (c == '\n') {
      ++line;
      at_line_start = true;
      indent = dashes = 0;
      continue;
    }
    if (at_line_start) {
      // Block nesting: a level needs at least one more column of indentation, or one more "- "
      // on the same line, so columns + dashes bound the depth.
      if (c == ' ' || c == '\t') {
        ++indent;
      } else if (c == '-' && i + 1 < text.size() && (text[i + 1] == ' ' || text[i + 1] == '\t')) {
        ++dashes;
        ++indent;
      } else {
        at_line_start = false;
      }
      THROW_CHECK_MSG(indent <= 4 * limits.max_depth && dashes <= limits.max_depth,
                      origin << ": line " << line << ": " << what << " nested deeper than "
                             << limits.max_depth << " levels (indentation)");
    }
    if (c == '[' || c == '{' || c == '<') {
      ++openings;
      if (c != '<') ++flow;
      THROW_CHECK_MSG(flow <= limits.max_depth, origin << ": line " << line << ": " << what
                                                       << " nested deeper than "
                                                       << limits.max_depth << " levels");
      THROW_CHECK_MSG(openings <= limits.max_openings,
                      origin << ": line " << line << ": " << what << " has more than "
                             << limits.max_openings << " brackets");
    } else if ((c == ']' || c == '}') && flow > 0) {
      --flow;
    }
  }
}

}  // namespace ag
