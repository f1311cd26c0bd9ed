#include "app/cli/command_line.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/util/strict_number.h"

namespace ag::cli {

CommandLine::CommandLine(const std::vector<std::string>& args, const std::set<std::string>& valued,
                         const std::set<std::string>& switches) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) throw std::invalid_argument("unexpected argument '" + a + "'");
    const std::string name = a.substr(2);
    if (Has(name)) throw std::invalid_argument("option --" + name + " given twice");
    if (switches.count(name)) {
      switches_.insert(name);
    } else if (valued.count(name)) {
      if (i + 1 >= args.size()) throw std::invalid_argument("option --" + name + " needs a value");
      values_[name] = args[++i];
    } else {
      throw std::invalid_argument("unknown option --" + name);
    }
  }
}

bool CommandLine::Has(const std::string& name) const {
  return switches_.count(name) > 0 || values_.count(name) > 0;
}

std::optional<std::string> CommandLine::Value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

double CommandLine::Number(const std::string& name, double fallback) const {
  const auto v = Value(name);
  if (!v) return fallback;
  const auto out = ParseStrictDouble(*v);
  if (!out)
    throw std::invalid_argument("option --" + name + " needs a number, got '" + QuoteForError(*v) +
                                "'");
  return *out;
}

std::optional<Eigen::Vector3d> CommandLine::Vector3(const std::string& name) const {
  const auto v = Value(name);
  if (!v) return std::nullopt;
  std::stringstream in(*v);
  Eigen::Vector3d out;
  std::string part;
  int n = 0;
  while (std::getline(in, part, ',')) {
    const auto x = ParseStrictDouble(part);
    if (n >= 3 || !x)
      throw std::invalid_argument("option --" + name + " needs x,y,z in metres, got '" +
                                  QuoteForError(*v) + "'");
    out(n++) = *x;
  }
  if (n != 3 || (!v->empty() && v->back() == ','))
    throw std::invalid_argument("option --" + name + " needs x,y,z in metres, got '" +
                                QuoteForError(*v) + "'");
  return out;
}

}  // namespace ag::cli
