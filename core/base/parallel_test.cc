#include "core/base/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

namespace ego {
namespace {

// Every row once, in chunks of the given size, by workers below the thread count.
TEST(ForEachRowChunk, CoversEveryRowOnceWithValidWorkers) {
  for (const int threads : {1, 2, 3, 8}) {
    for (const int chunk : {1, 8, 100}) {
      std::vector<std::atomic<int>> visits(203);
      std::atomic<int> bad_calls{0};
      ForEachRowChunk(
          threads, 3, 203,
          [&](int begin, int end, int worker) {
            if (worker < 0 || worker >= threads || begin < 3 || end > 203 || begin >= end) {
              ++bad_calls;
            }
            // With more than one thread, chunks start on the chunk grid.
            if (threads > 1 && end - begin > chunk) ++bad_calls;
            for (int y = begin; y < end; ++y) ++visits[static_cast<size_t>(y)];
          },
          chunk);
      EXPECT_EQ(bad_calls.load(), 0) << threads << " threads, chunks of " << chunk;
      for (int y = 0; y < 203; ++y) {
        EXPECT_EQ(visits[static_cast<size_t>(y)].load(), y >= 3 ? 1 : 0)
            << "row " << y << ", " << threads << " threads, chunks of " << chunk;
      }
    }
  }
}

TEST(ForEachRowChunk, EmptyRangeCallsNothing) {
  int calls = 0;
  ForEachRowChunk(2, 5, 5, [&](int, int, int) { ++calls; });
  ForEachRowChunk(2, 7, 5, [&](int, int, int) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace ego
