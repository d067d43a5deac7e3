#pragma once

#include <chrono>

namespace ego {

using SteadyClock = std::chrono::steady_clock;

// Wall time from `start` to now [s].
inline double SecondsSince(SteadyClock::time_point start) {
  return std::chrono::duration<double>(SteadyClock::now() - start).count();
}

}  // namespace ego
