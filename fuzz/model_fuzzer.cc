// Fuzzes the activity model reader (JSON with the SVM's scaling and the
// libsvm model text) and a prediction with every model it accepts.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz/fuzz_util.h"
#include "tasks/common/activity_model.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ego::fuzz::Quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = ego::fuzz::WriteInput(data, size, ".json");
  ego::StatusOr<ego::ActivityModel> model = ego::ReadActivityModel(path, std::nullopt);
  if (!model.ok()) return 0;
  // A model that loads predicts: one row of features of its own names.
  ego::FeatureMatrix features;
  features.names = model->feature_names;
  const size_t columns = model->feature_names.size();
  for (int row = 0; row < 3; ++row) {
    features.timestamps_s.push_back(row / 30.0);
    features.rows.push_back(std::vector<double>(columns, 0.1 * row));
  }
  (void)ego::PredictActivity(*model, features);
  return 0;
}
