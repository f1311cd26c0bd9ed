// Where the executables find the shipped resources, and scenarios by name.
#include "core/util/resource_dir.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace ag {
namespace {

TEST(ResourceDir, InstalledBesideBin) {
  EXPECT_EQ(InstalledResourceDir("/usr/bin/activegaze-cli"), "/usr/share/activegaze/resources");
  EXPECT_EQ(InstalledResourceDir("/opt/ag/bin/activegaze"), "/opt/ag/share/activegaze/resources");
}

TEST(ResourceDir, TheEnvironmentFirstThenTheBuildTree) {
  // A test binary is not installed: without AG_RESOURCE_DIR it gets the build tree's folder.
  unsetenv("AG_RESOURCE_DIR");
  EXPECT_EQ(FindResourceDir("/src/resources"), "/src/resources");
  setenv("AG_RESOURCE_DIR", "/elsewhere", 1);
  EXPECT_EQ(FindResourceDir("/src/resources"), "/elsewhere");
  unsetenv("AG_RESOURCE_DIR");
}

TEST(ResourceDir, ScenariosByName) {
  const std::string shipped = AG_RESOURCE_DIR;
  EXPECT_EQ(ScenarioFile("look_at_cup", shipped), shipped + "/scenarios/look_at_cup.json");
  EXPECT_EQ(ScenarioFile("look_at_cup.json", shipped), shipped + "/scenarios/look_at_cup.json");
  // Not shipped, or a path: as given, for the reader to name.
  EXPECT_EQ(ScenarioFile("no_such_scenario", shipped), "no_such_scenario");
  EXPECT_EQ(ScenarioFile("./look_at_cup", shipped), "./look_at_cup");
  EXPECT_EQ(ScenarioFile("", shipped), "");
  // A file of that name here wins over the shipped one.
  const auto dir = std::filesystem::temp_directory_path() / "ag_resource_dir_test";
  std::filesystem::create_directories(dir);
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  std::ofstream("look_at_cup") << "{}";
  EXPECT_EQ(ScenarioFile("look_at_cup", shipped), "look_at_cup");
  std::filesystem::current_path(cwd);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ag
