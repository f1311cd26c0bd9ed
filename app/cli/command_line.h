// A small command-line parser for activegaze-cli subcommands: --flag VALUE and --switch options,
// with a clear error for unknown or malformed options. No Qt (the CLI is headless).
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ag::cli {

class CommandLine {
 public:
  // `valued` options take a value (--scenario FILE); `switches` do not (--realtime).
  // Throws std::invalid_argument naming the bad option.
  CommandLine(const std::vector<std::string>& args, const std::set<std::string>& valued,
              const std::set<std::string>& switches);

  bool Has(const std::string& name) const;
  std::optional<std::string> Value(const std::string& name) const;
  double Number(const std::string& name, double fallback) const;
  // "x,y,z" -> vector; throws std::invalid_argument on anything else.
  std::optional<Eigen::Vector3d> Vector3(const std::string& name) const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> switches_;
};

}  // namespace ag::cli
