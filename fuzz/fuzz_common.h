// Shared helpers for the libFuzzer harnesses (fuzz/README.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <opencv2/core/utils/logger.hpp>

#include "core/util/logging.h"

namespace ag::fuzz {

inline std::string AsString(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Keeps the fuzzer's output readable: the project's warnings and OpenCV's own log lines off.
inline void Quiet() {
  ag::Logger::Instance().SetStderrEnabled(false);
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
}

// The parser's documented refusal of an input; printed when AG_FUZZ_VERBOSE is set (to see why
// a seed is refused: AG_FUZZ_VERBOSE=1 build-fuzz/fuzz/fuzz_scenario -runs=0 fuzz/corpus/...).
inline void Rejected(const std::exception& e) {
  static const bool verbose = std::getenv("AG_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "rejected: %s\n", e.what());
}

// A violated property of the code under test: a report the fuzzer saves as a crash.
[[noreturn]] inline void PropertyFailed(const char* what, const std::string& detail) {
  std::fprintf(stderr, "PROPERTY FAILED: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace ag::fuzz

#define AG_FUZZ_ASSERT(cond, detail)                          \
  do {                                                        \
    if (!(cond)) ::ag::fuzz::PropertyFailed(#cond, (detail)); \
  } while (0)
