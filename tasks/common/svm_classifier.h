#pragma once

// A two-class SVM over libsvm (Chang & Lin): features standardised with the
// mean and standard deviation of the training set (kept with the model),
// C-SVC with an RBF kernel exp(-gamma |u - v|^2), C and gamma chosen on a
// grid by cross-validation, classes weighted by inverse frequency, and
// Platt-scaled probability outputs.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/base/status.h"

struct svm_model;

namespace ego {

struct SvmTrainOptions {
  std::vector<double> c_grid = {1.0, 4.0, 16.0, 64.0, 256.0};
  // Multiplied by 1 / (number of features), libsvm's default gamma.
  std::vector<double> gamma_grid = {0.0625, 0.25, 1.0, 4.0, 16.0};
  // Cross-validation folds (default 5). With groups (one a video), whole
  // groups are held out (at most one fold a group); otherwise contiguous
  // blocks of rows, so that neighbouring frames do not test each other.
  // Fewer folds train faster; more use more of the data for each fit.
  int folds = 5;
  bool class_weights = true;  // Weight each class by n / (2 n_class).
  bool probability = true;    // Platt scaling in the final model.
  unsigned seed = 1;          // For libsvm's internal shuffles (probability CV).
  Status Validate() const;
};

struct SvmGridPoint {
  double c = 0.0;
  double gamma = 0.0;
  double accuracy = 0.0;           // Cross-validated, over all rows.
  double balanced_accuracy = 0.0;  // Mean of the per-class recalls; selects the point.
};

struct SvmTrainSummary {
  int samples = 0;
  int samples_class1 = 0;
  int folds = 0;
  bool grouped_folds = false;
  SvmGridPoint best;
  std::vector<SvmGridPoint> grid;
  int support_vectors = 0;
  std::string BriefReport() const;
};

class SvmClassifier {
 public:
  SvmClassifier();
  ~SvmClassifier();
  SvmClassifier(SvmClassifier&& other) noexcept;
  SvmClassifier& operator=(SvmClassifier&& other) noexcept;
  SvmClassifier(const SvmClassifier&) = delete;
  SvmClassifier& operator=(const SvmClassifier&) = delete;

  // Rows of `x` (all of one length) with labels `y` in {0, 1}; `groups`
  // (empty, or one id a row) keeps rows of one group in one fold.
  static StatusOr<SvmClassifier> Train(const std::vector<std::vector<double>>& x,
                                       const std::vector<int>& y, const std::vector<int>& groups,
                                       const SvmTrainOptions& options,
                                       SvmTrainSummary* summary = nullptr);

  int num_features() const { return static_cast<int>(mean_.size()); }
  // P(class 1 | row) in [0, 1]. `row` must have num_features() values.
  double ProbabilityOfClass1(const std::vector<double>& row) const;
  int Predict(const std::vector<double>& row) const;

  // {"scaling": {"mean": [...], "stddev": [...]}, "C": .., "gamma": ..,
  //  "libsvm": "<libsvm model text>"}.
  nlohmann::json ToJson() const;
  static StatusOr<SvmClassifier> FromJson(const nlohmann::json& json);

 private:
  struct ModelDeleter {
    void operator()(svm_model* model) const;
  };
  static StatusOr<SvmClassifier> FromParts(std::vector<double> mean, std::vector<double> stddev,
                                           const std::string& model_text, double c, double gamma);

  std::vector<double> mean_;
  std::vector<double> stddev_;
  double c_ = 0.0;
  double gamma_ = 0.0;
  std::string model_text_;
  std::unique_ptr<svm_model, ModelDeleter> model_;
  int label_of_first_ = 0;  // libsvm's label order: which class its probability [0] is.
};

}  // namespace ego
