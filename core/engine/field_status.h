#pragma once

#include <string>

#include "core/base/status.h"

namespace ego::internal {

// The Status of `options.Validate()`, its message prefixed by the field that
// holds the options (e.g. "tracking.tracker: ..."), so that a nested
// options struct's error names where it sits in EgomotionOptions.
template <typename Options>
Status ValidateField(const Options& options, const char* field) {
  const Status status = options.Validate();
  if (status.ok()) return status;
  return {status.code(), std::string(field) + ": " + status.message()};
}

}  // namespace ego::internal
