#include "core/util/yaml_subset.h"

#include <cctype>
#include <string>

#include "core/util/check.h"

namespace ag {
namespace {

bool IsKeyStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool IsKeyChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Characters that may not start a plain scalar (YAML's indicators) in this subset.
bool IsIndicator(char c) {
  static const std::string kIndicators = ":-?[]{},&*!|>%@`'\"#";
  return kIndicators.find(c) != std::string::npos;
}

class Checker {
 public:
  Checker(const std::string& origin, const std::string& what) : origin_(origin), what_(what) {}

  void Line(std::string_view line, int n) {
    n_ = n;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    for (char c : line) Expect(c != '\t', "a tab (indentation is spaces only)");
    if (flow_ > 0) {  // inside a flow collection opened above: only its content and its close
      Flow(line, 0);
      return;
    }
    std::size_t i = 0;
    while (i < line.size() && line[i] == ' ') ++i;
    if (i == line.size() || line[i] == '#') return;
    if (n == 1 && line.rfind("%YAML:1.", 0) == 0) {
      Expect(line == "%YAML:1.0" || line == "%YAML 1.0" || line == "%YAML:1.0 ",
             "a YAML directive other than %YAML:1.0");
      return;
    }
    if (i == 0 && (line == "---" || line == "...")) {
      ended_ = line == "...";  // root_indent_ carries on: OpenCV reads one stream of documents
      document_start_ = true;
      return;
    }
    // Content after a document end "..." without a new "---": OpenCV 4.6's parser loops for ever
    // on "...\n-" (found by fuzz_head_yaml); OpenCV never writes it.
    Expect(!ended_, "content after the document end '...' (a new document needs '---')");
    // A line indented less than the file's first content line: not YAML (it would leave the root
    // node), and OpenCV 4.6's parser loops for ever on "  a: 1\n- x\n- y", also with a "---"
    // between them (found by fuzz_head_yaml). OpenCV writes the root at column 0.
    if (root_indent_ < 0) root_indent_ = static_cast<int>(i);
    Expect(static_cast<int>(i) >= root_indent_, "a line indented less than the file's first");
    // A document whose root is a sequence: OpenCV 4.6's parser loops for ever on a later
    // document's indented root sequence ("  - a\n---\n  - a", "  a: 1\n---\n  - a"; found by
    // fuzz_face_model and fuzz_head_kinematics). OpenCV writes a map at the root.
    if (document_start_) Expect(line[i] != '-', "a document whose root is a sequence");
    document_start_ = false;
    if (line[i] == '-') {  // a sequence entry
      ++i;
      if (i == line.size()) return;
      Expect(line[i] == ' ', "'-' not followed by a space");
      // "- " with nothing after it: OpenCV 4.6's parser loops for ever on "- 1" indented under
      // nothing followed by "- " (found by fuzz_skin_chart); OpenCV writes a bare "-".
      Expect(line.find_first_not_of(' ', i) != std::string_view::npos, "'- ' with no value");
      Value(line, i + 1);
      return;
    }
    Expect(IsKeyStart(line[i]), "a line that is not 'key: value' or '- value'");
    const std::size_t key_begin = i;
    while (i < line.size() && IsKeyChar(line[i])) ++i;
    const std::string_view key = line.substr(key_begin, i - key_begin);
    Expect(i < line.size() && line[i] == ':', "a key without ':'");
    ++i;
    if (i == line.size()) return;
    Expect(line[i] == ' ', "':' not followed by a space");
    Expect(line.find_first_not_of(' ', i) != std::string_view::npos, "': ' with no value");
    const std::size_t value_at = i + 1;
    if (key == "rows" || key == "cols") {
      std::string_view v = line.substr(value_at);
      while (!v.empty() && v.back() == ' ') v.remove_suffix(1);
      bool digits = !v.empty() && v.size() <= 4;
      for (char c : v) digits = digits && std::isdigit(static_cast<unsigned char>(c));
      Expect(digits && std::stoi(std::string(v)) >= 1 && std::stoi(std::string(v)) <= 1024,
             "matrix rows or cols other than a whole number from 1 to 1024");
      return;
    }
    Value(line, value_at);
  }

  void End() {
    Expect(flow_ == 0, "a '[' or '{' that is never closed");
  }

 private:
  bool ended_ = false;  // after a "..." line, until a "---"
  bool document_start_ = true;  // no content line yet in this document
  int root_indent_ = -1;  // the indentation of the file's first content line
  void Expect(bool ok, const char* problem) const {
    THROW_CHECK_MSG(ok, origin_ << ": line " << n_ << ": " << what_ << " has " << problem
                                << " (only the YAML that OpenCV writes is read)");
  }

  void Value(std::string_view line, std::size_t i) {
    while (i < line.size() && line[i] == ' ') ++i;
    if (i == line.size()) return;
    const char c = line[i];
    if (c == '[' || c == '{') {
      Flow(line, i);
      return;
    }
    if (c == '"') {
      const std::size_t close = line.find('"', i + 1);
      Expect(close != std::string_view::npos, "a quoted string not closed on its line");
      Trailing(line, close + 1);
      return;
    }
    if (c == '!') {
      Expect(line.substr(i).rfind("!!opencv-matrix", 0) == 0, "a tag other than !!opencv-matrix");
      Trailing(line, i + 15);
      return;
    }
    const bool negative_number = c == '-' && i + 1 < line.size() &&
                                 (std::isdigit(static_cast<unsigned char>(line[i + 1])) ||
                                  line[i + 1] == '.');
    Expect(negative_number || !IsIndicator(c), "a value starting with a YAML indicator character");
    Expect(line.find(": ", i) == std::string_view::npos && line.back() != ':',
           "a second ':' on the line");
  }

  void Trailing(std::string_view line, std::size_t i) {
    while (i < line.size() && line[i] == ' ') ++i;
    Expect(i == line.size() || line[i] == '#', "characters after the value");
  }

  // Flow content: scalars, quoted strings, ',' and nested brackets; the brackets must match.
  void Flow(std::string_view line, std::size_t i) {
    for (; i < line.size(); ++i) {
      const char c = line[i];
      if (c == '"') {
        const std::size_t close = line.find('"', i + 1);
        Expect(close != std::string_view::npos, "a quoted string not closed on its line");
        i = close;
      } else if (c == '[' || c == '{') {
        Expect(flow_ < 16, "flow collections nested deeper than 16");
        stack_[flow_++] = c;
      } else if (c == ']' || c == '}') {
        Expect(flow_ > 0 && stack_[flow_ - 1] == (c == ']' ? '[' : '{'), "an unmatched bracket");
        --flow_;
        if (flow_ == 0) {
          Trailing(line, i + 1);
          return;
        }
      } else if (c == '#' && (i == 0 || line[i - 1] == ' ')) {
        break;  // a comment to the end of the line
      } else {
        Expect(c == ' ' || c == ',' || c == ':' || c == '.' || c == '-' || c == '+' || c == '_' ||
                   std::isalnum(static_cast<unsigned char>(c)),
               "a character not allowed inside a flow collection");
      }
    }
  }

  std::string origin_, what_;
  int n_ = 0;
  int flow_ = 0;
  char stack_[16] = {};
};

}  // namespace

void CheckYamlSubset(std::string_view text, const std::string& origin, const std::string& what) {
  Checker checker(origin, what);
  int n = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    checker.Line(text.substr(pos, end - pos), ++n);
    pos = end + 1;
  }
  checker.End();
}

}  // namespace ag
