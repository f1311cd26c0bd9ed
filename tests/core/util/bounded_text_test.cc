#include "core/util/bounded_text.h"

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/util/check.h"

namespace ag {
namespace {

void ExpectRefused(const std::string& text, const std::string& fragment) {
  try {
    CheckStructure(text, "f.yml", "camera file");
    ADD_FAILURE() << "accepted: " << text.substr(0, 40);
  } catch (const CheckError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("f.yml"), std::string::npos) << e.what();
  }
}

TEST(BoundedTextTest, OrdinaryFilesPass) {
  CheckStructure("%YAML:1.0\n---\nmodel: x\nk: [1, 2, {a: [3]}]\nm:\n  - a\n  - b: c\n", "f", "x");
  CheckStructure("<?xml version=\"1.0\"?>\n<opencv_storage><a>1</a></opencv_storage>\n", "f", "x");
}

TEST(BoundedTextTest, DeepNestingIsRefusedBeforeAnyParser) {
  ExpectRefused(std::string(100000, '['), "nested deeper than 32 levels");
  ExpectRefused(std::string(40, '{'), "nested deeper than 32 levels");
  std::string block;
  for (int i = 0; i < 200; ++i) block += std::string(i, ' ') + "a:\n";
  ExpectRefused(block, "indentation");
  std::string dashes = "k:\n";
  for (int i = 0; i < 40; ++i) dashes += "- ";
  ExpectRefused(dashes + "x\n", "indentation");
  // Brackets that a quote-blind scanner would close: bounded by their count however quoted.
  std::string quoted;
  for (int i = 0; i < 2000; ++i) quoted += "[\"]\"";
  ExpectRefused(quoted, "more than 1024 brackets");
  std::string xml;
  for (int i = 0; i < 2000; ++i) xml += "<a>";
  ExpectRefused(xml, "more than 1024 brackets");
  ExpectRefused(std::string("a: 1\0b", 6), "NUL byte");
  ExpectRefused(std::string(2 << 20, ' '), "larger than");
}

TEST(BoundedTextTest, ReadsAFileWithinItsLimits) {
  const std::string path = ::testing::TempDir() + "/ag_bounded.yml";
  std::ofstream(path) << "a: 1\n";
  EXPECT_EQ(ReadBoundedText(path, "camera file"), "a: 1\n");
  TextLimits small;
  small.max_bytes = 3;
  EXPECT_THROW(ReadBoundedText(path, "camera file", small), CheckError);
  EXPECT_THROW(ReadBoundedText("/nonexistent/x.yml", "camera file"), CheckError);
}

}  // namespace
}  // namespace ag
