// Checks. CHECK is for programming invariants: on failure it logs and aborts. THROW_CHECK is for
// conditions at module boundaries (bad file, bad option, bad argument): it throws ag::CheckError
// with the condition, the location and a message, so the caller can report it and keep the head
// safe.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace ag {

// Thrown by THROW_CHECK; what() names the failed condition, the location and the message.
class CheckError : public std::runtime_error {
 public:
  explicit CheckError(const std::string& what) : std::runtime_error(what) {}
};

namespace internal {
[[noreturn]] void CheckFailed(const char* condition, const char* file, int line,
                              const std::string& message);
[[noreturn]] void ThrowCheckFailed(const char* condition, const char* file, int line,
                                   const std::string& message);
}  // namespace internal

}  // namespace ag

#define AG_INTERNAL_MESSAGE(msg) \
  ([&]() {                       \
    std::ostringstream ag_s_;    \
    ag_s_ << msg;                \
    return ag_s_.str();          \
  }())

#define CHECK(cond)                                                          \
  do {                                                                       \
    if (!(cond)) ::ag::internal::CheckFailed(#cond, __FILE__, __LINE__, ""); \
  } while (0)
#define CHECK_MSG(cond, msg)                                                                       \
  do {                                                                                             \
    if (!(cond)) ::ag::internal::CheckFailed(#cond, __FILE__, __LINE__, AG_INTERNAL_MESSAGE(msg)); \
  } while (0)
#define THROW_CHECK(cond)                                                         \
  do {                                                                            \
    if (!(cond)) ::ag::internal::ThrowCheckFailed(#cond, __FILE__, __LINE__, ""); \
  } while (0)
// THROW_CHECK_MSG(x > 0, "x must be positive, got " << x)
#define THROW_CHECK_MSG(cond, msg)                                                           \
  do {                                                                                       \
    if (!(cond))                                                                             \
      ::ag::internal::ThrowCheckFailed(#cond, __FILE__, __LINE__, AG_INTERNAL_MESSAGE(msg)); \
  } while (0)
