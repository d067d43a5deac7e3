#pragma once

#include <string>

#include "core/base/status.h"

namespace ego::internal {

// The Status of an options struct that still validates by
// `bool Check(std::string* why) const`, its message prefixed by the field
// that holds it (e.g. "tracking.tracker: ...").
template <typename Options>
Status CheckedField(const Options& options, const char* field) {
  std::string why;
  if (options.Check(&why)) return Status::Ok();
  return InvalidArgumentError(std::string(field) + ": " + why);
}

}  // namespace ego::internal
