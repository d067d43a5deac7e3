#pragma once

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace ego {

// Runs fn(begin, end, worker) over [y_begin, y_end) in chunks of
// `chunk_rows` rows handed out on demand to num_threads threads (the
// caller's among them), so that a thread that gets less of the CPU, as one
// beside the tracker, takes fewer. `worker` is below num_threads and indexes
// per-thread scratch or counters; which worker ran which chunk varies from
// run to run, so callers make each call write only its own rows (or its own
// chunk's slot) and read only data no call writes. The result then does not
// depend on num_threads.
template <typename Fn>
void ForEachRowChunk(int num_threads, int y_begin, int y_end, Fn&& fn, int chunk_rows = 8) {
  const int rows = y_end - y_begin;
  if (rows <= 0) return;
  chunk_rows = std::max(chunk_rows, 1);
  const int workers = std::clamp(num_threads, 1, (rows + chunk_rows - 1) / chunk_rows);
  if (workers == 1) {
    fn(y_begin, y_end, 0);
    return;
  }
  std::atomic<int> next{y_begin};
  auto work = [&fn, &next, y_end, chunk_rows](int worker) {
    for (int begin = next.fetch_add(chunk_rows); begin < y_end;
         begin = next.fetch_add(chunk_rows)) {
      fn(begin, std::min(begin + chunk_rows, y_end), worker);
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(static_cast<size_t>(workers - 1));
  for (int w = 1; w < workers; ++w) threads.emplace_back(work, w);
  work(0);
  for (std::thread& thread : threads) thread.join();
}

}  // namespace ego
