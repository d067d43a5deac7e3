#pragma once

#include <cstdio>
#include <cstdlib>

// EGO_CHECK(condition): an invariant of the code, checked in every
// build (Release included, unlike assert): on failure prints the condition and
// where it failed to stderr and aborts. For programmer errors only; bad input
// and data-dependent failures are Status values (core/base/status.h).
#define EGO_CHECK(condition)                                                        \
  do {                                                                              \
    if (!(condition)) ::ego::internal::CheckFailed(#condition, __FILE__, __LINE__); \
  } while (false)

namespace ego::internal {

[[noreturn]] inline void CheckFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "egotask: internal error: check failed: %s at %s:%d\n", condition, file,
               line);
  std::abort();
}

}  // namespace ego::internal
