#pragma once

// Training labels for the activity tasks: our labels.json (one activity a
// frame), or a CSV of intervals as annotators write them,
//
//   start_s,end_s,label        (a header line and '#' comments are allowed)
//   0.0,6.2,transit
//   6.2,12.9,stationary
//
// where `label` is a class of the task (stationary, transit, static, stairs)
// or an activity of labels.json. Both become one class (0, 1, or -1 for no
// label) a trajectory timestamp.

#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/types/labels.h"
#include "tasks/common/activity_features.h"

namespace ego {

struct LabelledInterval {
  double start_s = 0.0;
  double end_s = 0.0;
  std::string label;
};

// Errors name the file and line: "a.csv:3: end_s 2.0 is before start_s 4.0".
// Overlapping intervals of different classes are an error; of the same class
// they are allowed (touching ones, end_s == next start_s, do not overlap).
StatusOr<std::vector<LabelledInterval>> ReadLabelledIntervalsCsv(const std::string& path,
                                                                 ActivityTask task);

// The class of each timestamp from the frame of labels.json nearest in time
// (within half a frame period), else -1.
std::vector<int> ClassesAtTimestamps(ActivityTask task, const Labels& labels,
                                     const std::vector<double>& timestamps_s);
// The class of the interval holding each timestamp (start inclusive, end
// exclusive), else -1.
std::vector<int> ClassesAtTimestamps(ActivityTask task,
                                     const std::vector<LabelledInterval>& intervals,
                                     const std::vector<double>& timestamps_s);

// Reads `path` by its extension (.json: labels.json, otherwise CSV) and
// returns the class of each timestamp.
StatusOr<std::vector<int>> ReadClassesAtTimestamps(const std::string& path, ActivityTask task,
                                                   const std::vector<double>& timestamps_s);

}  // namespace ego
