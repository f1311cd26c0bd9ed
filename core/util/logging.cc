#include "core/util/logging.h"

#include <chrono>
#include <cstdio>
#include <cstring>

namespace ag {

const char* LogLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug:
      return "DEBUG";
    case LogLevel::kInfo:
      return "INFO";
    case LogLevel::kWarning:
      return "WARNING";
    case LogLevel::kError:
      return "ERROR";
  }
  return "?";
}

Logger& Logger::Instance() {
  static Logger* logger = new Logger();  // never destroyed: workers may log during static teardown
  return *logger;
}

int Logger::AddSink(LogSink sink) {
  std::lock_guard<std::mutex> lock(mutex_);
  const int id = next_id_++;
  sinks_.emplace_back(id, std::move(sink));
  return id;
}

void Logger::RemoveSink(int id) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = sinks_.begin(); it != sinks_.end(); ++it) {
    if (it->first == id) {
      sinks_.erase(it);
      return;
    }
  }
}

void Logger::Log(LogLevel level, const char* file, int line, std::string text) {
  if (!Enabled(level)) return;
  LogMessage message;
  message.level = level;
  message.wall_time_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  const char* slash = file ? std::strrchr(file, '/') : nullptr;
  message.file = slash ? slash + 1 : (file ? file : "");
  message.line = line;
  message.text = std::move(text);

  std::lock_guard<std::mutex> lock(mutex_);
  if (stderr_enabled_.load()) {
    std::fprintf(stderr, "%c %s:%d] %s\n", LogLevelName(level)[0], message.file.c_str(), line,
                 message.text.c_str());
  }
  for (const auto& entry : sinks_) entry.second(message);
}

}  // namespace ag
