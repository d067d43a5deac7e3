// Fuzzes the label readers: labels.json, the CSV intervals of train and the
// task result files that eval reads; the first byte picks which.

#include <cstddef>
#include <cstdint>
#include <string>

#include "datasets/labels.h"
#include "datasets/task_results.h"
#include "fuzz/fuzz_util.h"
#include "tasks/common/activity_labels.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ego::fuzz::Quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const int which = data[0] % 5;
  const std::string path = ego::fuzz::WriteInput(data + 1, size - 1, which == 1 ? ".csv" : ".json");
  switch (which) {
    case 0: {
      ego::StatusOr<ego::Labels> labels = ego::ReadLabelsJson(path);
      if (labels.ok() && !ego::ValidateLabels(*labels).ok()) __builtin_trap();
      if (labels.ok()) {
        (void)ego::ClassesAtTimestamps(ego::ActivityTask::kSegment, *labels, {0.0, 1.0, 2.5});
      }
      break;
    }
    case 1: {
      ego::StatusOr<std::vector<ego::LabelledInterval>> intervals =
          ego::ReadLabelledIntervalsCsv(path, ego::ActivityTask::kStairs);
      if (intervals.ok()) {
        (void)ego::ClassesAtTimestamps(ego::ActivityTask::kStairs, *intervals, {0.0, 1.0, 2.5});
      }
      break;
    }
    case 2:
      (void)ego::ReadFrameClassificationJson(path);
      break;
    case 3:
      (void)ego::ReadFixationJson(path);
      break;
    default:
      (void)ego::ReadFastForwardJson(path);
      break;
  }
  return 0;
}
