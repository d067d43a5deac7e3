#pragma once

#include <functional>
#include <sstream>
#include <string>

namespace ego {

// One logger for the whole project. Libraries log through it;
// the default sink writes "egotask: warning: ..." lines to stderr. The CLI
// sets the level from --quiet / --verbose; tests may install their own sink.
enum class LogLevel { kDebug = 0, kInfo = 1, kWarning = 2, kError = 3, kSilent = 4 };

using LogSink = std::function<void(LogLevel, const std::string&)>;

void SetLogLevel(LogLevel level);
LogLevel GetLogLevel();
// Replaces the sink; an empty function restores the default stderr sink.
void SetLogSink(LogSink sink);
void LogLine(LogLevel level, const std::string& message);

namespace internal {

class LogMessage {
 public:
  explicit LogMessage(LogLevel level) : level_(level) {}
  ~LogMessage() { LogLine(level_, stream_.str()); }
  LogMessage(const LogMessage&) = delete;
  LogMessage& operator=(const LogMessage&) = delete;
  std::ostream& stream() { return stream_; }

 private:
  LogLevel level_;
  std::ostringstream stream_;
};

}  // namespace internal
}  // namespace ego

// EGO_LOG(kWarning) << "skipped " << n << " corrupt packets";
#define EGO_LOG(level)                                 \
  if (::ego::LogLevel::level < ::ego::GetLogLevel()) { \
  } else                                               \
    ::ego::internal::LogMessage(::ego::LogLevel::level).stream()
