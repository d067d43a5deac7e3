#pragma once

#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/types/labels.h"

namespace ego {

// Reading and writing ground-truth labels (the types: core/types/labels.h).
// Format: docs/formats.md.

StatusOr<Labels> ReadLabelsJson(const std::string& path);
Status WriteLabelsJson(const std::string& path, const Labels& labels);

}  // namespace ego
