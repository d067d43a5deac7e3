#pragma once

#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/types/task_results.h"

namespace ego {

// Reading and writing task results (the types: core/types/task_results.h).
// Formats: docs/formats.md.

StatusOr<FrameClassification> ReadFrameClassificationJson(const std::string& path);
Status WriteFrameClassificationJson(const std::string& path, const FrameClassification& result);
StatusOr<FixationResult> ReadFixationJson(const std::string& path);
Status WriteFixationJson(const std::string& path, const FixationResult& result);
StatusOr<FastForwardResult> ReadFastForwardJson(const std::string& path);
Status WriteFastForwardJson(const std::string& path, const FastForwardResult& result);

}  // namespace ego
