#include "core/util/file_io.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/util/check.h"

namespace ag {
namespace {

std::string Slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FileIoTest, AtomicOutputReplacesOnlyOnCommit) {
  const std::string path = ::testing::TempDir() + "/ag_atomic.csv";
  std::ofstream(path) << "saved before";
  {
    AtomicOutputFile out(path, "track");
    out.Stream() << "half a file";
    // No commit (an exception, a kill): what was saved stays, and no temporary is left.
  }
  EXPECT_EQ(Slurp(path), "saved before");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  {
    AtomicOutputFile out(path, "track");
    out.Stream() << "complete";
    EXPECT_EQ(Slurp(path), "saved before");  // nothing visible until the commit
    out.Commit();
  }
  EXPECT_EQ(Slurp(path), "complete");
  EXPECT_THROW(AtomicOutputFile("/nonexistent/dir/x.csv", "track"), CheckError);
}

TEST(FileIoTest, OutputPathsAreCheckedBeforeTheWork) {
  const std::string dir = ::testing::TempDir();
  const std::string input = dir + "/ag_input.png";
  std::ofstream(input) << "x";
  EXPECT_NO_THROW(CheckOutputPath(dir + "/ag_new_report.json", "--report", {input}));
  EXPECT_FALSE(std::filesystem::exists(dir + "/ag_new_report.json"));  // the check writes nothing
  const auto expect_refused = [](const std::string& path, const std::vector<std::string>& inputs,
                                 const std::string& fragment) {
    try {
      CheckOutputPath(path, "--out", inputs);
      ADD_FAILURE() << path;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_refused(input, {input}, "is an input");
  expect_refused(dir + "/./ag_input.png", {input}, "is an input");  // the same file, another name
  expect_refused(dir, {}, "is a folder");
  expect_refused("/nonexistent/dir/report.json", {}, "does not exist");
  expect_refused("/proc/ag_report.json", {}, "cannot write");
}

}  // namespace
}  // namespace ag
