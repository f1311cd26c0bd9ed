#include "core/util/check.h"

#include <cstdlib>
#include <cstring>

#include "core/util/logging.h"

namespace ag::internal {
namespace {
std::string Describe(const char* condition, const char* file, int line,
                     const std::string& message) {
  const char* slash = std::strrchr(file, '/');
  std::ostringstream out;
  out << (message.empty() ? std::string("check failed") : message) << " [" << condition << " at "
      << (slash ? slash + 1 : file) << ":" << line << "]";
  return out.str();
}
}  // namespace

void CheckFailed(const char* condition, const char* file, int line, const std::string& message) {
  Logger::Instance().Log(LogLevel::kError, file, line,
                         "FATAL: " + Describe(condition, file, line, message));
  std::abort();
}

void ThrowCheckFailed(const char* condition, const char* file, int line,
                      const std::string& message) {
  throw CheckError(Describe(condition, file, line, message));
}

}  // namespace ag::internal
