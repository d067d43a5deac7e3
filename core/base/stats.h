#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace ego {

// Order statistics of a sample. One convention everywhere: a percentile is
// asked for by a fraction in [0, 1] (0.5: the median, 0.95: the 95th).

// The upper middle element (the element at size / 2 in sorted order: for an
// even count the larger of the two middle ones); 0 for an empty sample.
inline double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// The `fraction` quantile by linear interpolation between the closest ranks
// (position fraction * (size - 1) in sorted order; `fraction` clamped to
// [0, 1]); 0 for an empty sample. Percentile(v, 0.5) is the mean of the two
// middle elements for an even count, unlike Median.
inline double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  const double position = std::clamp(fraction, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const size_t k = static_cast<size_t>(std::floor(position));
  const auto kth = values.begin() + static_cast<std::ptrdiff_t>(k);
  std::nth_element(values.begin(), kth, values.end());
  const double low = *kth;
  if (k + 1 >= values.size()) return low;
  const double high = *std::min_element(kth + 1, values.end());
  return low + (position - static_cast<double>(k)) * (high - low);
}

// The arithmetic mean; 0 for an empty sample.
inline double Mean(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

}  // namespace ego
