#pragma once

#include <cstdint>
#include <string>

#include "core/base/timing.h"

namespace ego::cli {

// A one-line progress display on stderr for long work: done/total, rate,
// ETA, and a caller's note. Redrawn at most twice a second; on a terminal
// it rewrites its line, elsewhere (logs, CI) it prints a line every 10 s.
class Progress {
 public:
  // `total` < 0 when unknown.
  Progress(std::string name, int64_t total, bool enabled);
  void Update(int64_t done, const std::string& note = "");
  // Ends the line.
  void Finish();
  double ElapsedSeconds() const;

 private:
  std::string name_;
  int64_t total_;
  bool enabled_;
  bool terminal_;
  bool drawn_ = false;
  SteadyClock::time_point start_;
  SteadyClock::time_point last_draw_;
};

}  // namespace ego::cli
