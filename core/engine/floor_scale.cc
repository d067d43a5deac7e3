#include "core/engine/floor_scale.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/stats.h"

namespace ego {

FloorScale::FloorScale(const FloorScaleOptions& options)
    : options_(options),
      // Agreeing floors beyond the gate are corrected whole; without the
      // agreement rule, clamped to the gate like the others.
      gate_(options.max_log_ratio, options.confirm_keyframes,
            options.agree_log > 0.0 ? std::numeric_limits<double>::infinity()
                                    : options.max_log_ratio) {}

std::optional<double> FloorScale::Update(double height) {
  if (!has_reference()) {
    reference_heights_.push_back(height);
    if (has_reference()) reference_height_ = Median(reference_heights_);
    return std::nullopt;
  }
  const double log_ratio = std::log(reference_height_ / height);
  const bool agrees = !(options_.agree_log > 0.0) ||
                      std::abs(std::log(height / last_height_)) <= options_.agree_log;
  const double limit = gate_.Update(std::abs(log_ratio), agrees);
  std::optional<double> factor;
  if (gate_.taken()) {
    factor = std::exp(options_.gain * std::clamp(log_ratio, -limit, limit));
  }
  last_height_ = height * factor.value_or(1.0);
  return factor;
}

}  // namespace ego
