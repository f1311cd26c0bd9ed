// Logging front end: levels, a process-wide logger with pluggable sinks (stderr by default; the GUI
// attaches its log panel as another sink). Thread-safe: messages may come from any worker.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace ag {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarning = 2, kError = 3 };

const char* LogLevelName(LogLevel level);

// One log record, passed by value to every sink.
struct LogMessage {
  LogLevel level = LogLevel::kInfo;
  double wall_time_s = 0.0;  // seconds since the Unix epoch
  std::string file;          // source file (basename)
  int line = 0;
  std::string text;
};

using LogSink = std::function<void(const LogMessage&)>;

// The process-wide logger. Sinks are called with the logger's lock held, in registration order;
// a sink must not log itself and must return quickly (the GUI sink only enqueues).
class Logger {
 public:
  static Logger& Instance();

  // Returns an id for RemoveSink.
  int AddSink(LogSink sink);
  void RemoveSink(int id);

  // Messages below this level are dropped before formatting reaches the sinks. Default: kInfo.
  void SetMinLevel(LogLevel level) { min_level_.store(static_cast<int>(level)); }
  LogLevel MinLevel() const { return static_cast<LogLevel>(min_level_.load()); }
  bool Enabled(LogLevel level) const { return static_cast<int>(level) >= min_level_.load(); }

  // Enables or disables the built-in stderr sink (on by default).
  void SetStderrEnabled(bool enabled) { stderr_enabled_.store(enabled); }

  void Log(LogLevel level, const char* file, int line, std::string text);

 private:
  Logger() = default;
  std::mutex mutex_;
  std::vector<std::pair<int, LogSink>> sinks_;
  int next_id_ = 1;
  std::atomic<int> min_level_{static_cast<int>(LogLevel::kInfo)};
  std::atomic<bool> stderr_enabled_{true};
};

namespace internal {
// Collects a message with operator<< and hands it to the Logger when destroyed.
class LogStream {
 public:
  LogStream(LogLevel level, const char* file, int line) : level_(level), file_(file), line_(line) {}
  ~LogStream() { Logger::Instance().Log(level_, file_, line_, stream_.str()); }
  LogStream(const LogStream&) = delete;
  LogStream& operator=(const LogStream&) = delete;
  template <typename T>
  LogStream& operator<<(const T& value) {
    stream_ << value;
    return *this;
  }

 private:
  LogLevel level_;
  const char* file_;
  int line_;
  std::ostringstream stream_;
};
}  // namespace internal

}  // namespace ag

// AG_LOG(INFO) << "message"; levels DEBUG, INFO, WARNING, ERROR. Disabled levels cost one load.
#define AG_LOG(severity) AG_LOG_##severity
#define AG_LOG_AT(level)                          \
  if (!::ag::Logger::Instance().Enabled(level)) { \
  } else                                          \
    ::ag::internal::LogStream(level, __FILE__, __LINE__)
#define AG_LOG_DEBUG AG_LOG_AT(::ag::LogLevel::kDebug)
#define AG_LOG_INFO AG_LOG_AT(::ag::LogLevel::kInfo)
#define AG_LOG_WARNING AG_LOG_AT(::ag::LogLevel::kWarning)
#define AG_LOG_ERROR AG_LOG_AT(::ag::LogLevel::kError)
