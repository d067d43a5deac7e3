#include "tasks/gaze/flow_gaze.h"

#include <algorithm>
#include <cmath>

namespace ego {
namespace {

// Centred moving average of one block's curve over 2 * half + 1 frames
// (shorter at the ends), by prefix sums.
std::vector<double> MovingAverage(const std::vector<std::vector<double>>& curve, int block,
                                  int half) {
  const int n = static_cast<int>(curve.size());
  std::vector<double> prefix(n + 1, 0.0);
  for (int f = 0; f < n; ++f) prefix[f + 1] = prefix[f] + curve[f][block];
  std::vector<double> smoothed(n);
  for (int f = 0; f < n; ++f) {
    const int lo = std::max(0, f - half);
    const int hi = std::min(n - 1, f + half);
    smoothed[f] = (prefix[hi + 1] - prefix[lo]) / (hi - lo + 1);
  }
  return smoothed;
}

}  // namespace

Status FlowGazeOptions::Validate() const {
  const auto fail = [](const char* message) { return InvalidArgumentError(message); };
  if (!(smoothing_s > 0.0)) return fail("smoothing_s must be positive");
  if (!(max_difference_fraction > 0.0)) return fail("max_difference_fraction must be positive");
  if (!(min_block_fraction >= 0.0 && min_block_fraction < 1.0)) {
    return fail("min_block_fraction must be in [0, 1)");
  }
  if (erosion_frames < 1) return fail("erosion_frames must be at least 1");
  if (!(min_duration_s >= 0.0)) return fail("min_duration_s must be >= 0");
  return Status::Ok();
}

StatusOr<FlowGazeResult> DetectFlowFixations(const DisplacementCurves& curves, int image_width,
                                             const FlowGazeOptions& options) {
  if (const Status valid = options.Validate(); !valid.ok()) {
    return InvalidArgumentError("flow gaze options: " + valid.message());
  }
  if (image_width <= 0) return InvalidArgumentError("flow gaze: image width must be positive");
  const int n = curves.num_frames();
  const int blocks = curves.num_blocks();
  FlowGazeResult result;
  if (n < 2 || blocks < 1) {
    result.gazing.assign(static_cast<size_t>(std::max(n, 0)), false);
    return result;
  }
  if (static_cast<int>(curves.timestamps_s.size()) != n || static_cast<int>(curves.y.size()) != n) {
    return InvalidArgumentError("flow gaze: curves of unequal lengths");
  }
  const double span = curves.timestamps_s.back() - curves.timestamps_s.front();
  const double fps = span > 0.0 ? (n - 1) / span : 30.0;
  const int half = std::max(1, static_cast<int>(std::lround(0.5 * options.smoothing_s * fps)));
  const double threshold = options.max_difference_fraction * image_width;

  std::vector<int> still_blocks(n, 0);
  for (int b = 0; b < blocks; ++b) {
    const std::vector<double> sx = MovingAverage(curves.x, b, half);
    const std::vector<double> sy = MovingAverage(curves.y, b, half);
    for (int f = 0; f < n; ++f) {
      if (std::abs(curves.x[f][b] - sx[f]) < threshold &&
          std::abs(curves.y[f][b] - sy[f]) < threshold) {
        ++still_blocks[f];
      }
    }
  }
  std::vector<bool> raw(n);
  for (int f = 0; f < n; ++f) raw[f] = still_blocks[f] > options.min_block_fraction * blocks;

  // Erosion with a window of erosion_frames frames centred on each frame.
  const int before = (options.erosion_frames - 1) / 2;
  const int after = options.erosion_frames - 1 - before;
  result.gazing.assign(n, false);
  for (int f = 0; f < n; ++f) {
    bool all = true;
    for (int g = std::max(0, f - before); g <= std::min(n - 1, f + after) && all; ++g) {
      all = raw[g];
    }
    result.gazing[f] = all;
  }

  for (int f = 0; f < n;) {
    if (!result.gazing[f]) {
      ++f;
      continue;
    }
    int g = f;
    while (g + 1 < n && result.gazing[g + 1]) ++g;
    FlowFixation fixation{f, g, curves.timestamps_s[f], curves.timestamps_s[g]};
    if (fixation.end_s - fixation.start_s >= options.min_duration_s) {
      result.fixations.push_back(fixation);
    }
    f = g + 1;
  }
  return result;
}

}  // namespace ego
