#include "core/util/resource_dir.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace ag {

std::string InstalledResourceDir(const std::string& exe_path) {
  const std::filesystem::path exe(exe_path);
  return (exe.parent_path().parent_path() / "share" / "activegaze" / "resources").string();
}

std::string FindResourceDir(const std::string& build_tree_dir) {
  const char* env = std::getenv("AG_RESOURCE_DIR");
  if (env && *env) return env;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::string installed = InstalledResourceDir(exe.string());
    if (std::filesystem::is_directory(std::filesystem::path(installed) / "scenarios", ec))
      return installed;
  }
  return build_tree_dir;
}

std::string ScenarioFile(const std::string& given, const std::string& resource_dir) {
  std::error_code ec;
  if (given.empty() || std::filesystem::exists(given, ec) || given.find('/') != std::string::npos)
    return given;
  const std::filesystem::path name(given);
  const std::string stem = name.extension() == ".json" ? name.stem().string() : given;
  const std::filesystem::path shipped =
      std::filesystem::path(resource_dir) / "scenarios" / (stem + ".json");
  return std::filesystem::exists(shipped, ec) ? shipped.string() : given;
}

}  // namespace ag
