#include "tasks/common/svm_classifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

namespace ego {
namespace {

// Class 1 inside a ring of radius 1, class 0 outside: not linearly separable.
void MakeRing(int n, unsigned seed, std::vector<std::vector<double>>* x, std::vector<int>* y) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-2.0, 2.0);
  for (int i = 0; i < n; ++i) {
    const double a = uniform(rng), b = uniform(rng);
    x->push_back({a, b, 100.0 * uniform(rng)});  // A third, uninformative and large feature.
    y->push_back(std::hypot(a, b) < 1.0 ? 1 : 0);
  }
}

SvmTrainOptions SmallGrid() {
  SvmTrainOptions options;
  options.c_grid = {1.0, 16.0};
  options.gamma_grid = {0.5, 4.0};
  options.folds = 3;
  return options;
}

TEST(SvmClassifier, LearnsANonLinearBoundaryAndReportsCrossValidation) {
  std::vector<std::vector<double>> x, test_x;
  std::vector<int> y, test_y;
  MakeRing(400, 1, &x, &y);
  MakeRing(300, 2, &test_x, &test_y);
  SvmTrainSummary summary;
  StatusOr<SvmClassifier> svm = SvmClassifier::Train(x, y, {}, SmallGrid(), &summary);
  ASSERT_TRUE(svm.ok()) << svm.status().ToString();
  EXPECT_EQ(summary.grid.size(), 4u);
  EXPECT_EQ(summary.samples, 400);
  EXPECT_GT(summary.best.accuracy, 0.85);
  EXPECT_GT(summary.support_vectors, 0);
  int correct = 0;
  for (size_t i = 0; i < test_x.size(); ++i) {
    const double p = svm->ProbabilityOfClass1(test_x[i]);
    EXPECT_GE(p, 0.0);
    EXPECT_LE(p, 1.0);
    correct += (p >= 0.5 ? 1 : 0) == test_y[i];
  }
  EXPECT_GT(correct, 0.88 * test_x.size());
  // Far inside and far outside are confident.
  EXPECT_GT(svm->ProbabilityOfClass1({0.0, 0.0, 0.0}), 0.8);
  EXPECT_LT(svm->ProbabilityOfClass1({1.9, 1.9, 0.0}), 0.2);
}

TEST(SvmClassifier, RoundTripsThroughJson) {
  std::vector<std::vector<double>> x;
  std::vector<int> y;
  MakeRing(200, 3, &x, &y);
  StatusOr<SvmClassifier> svm = SvmClassifier::Train(x, y, {}, SmallGrid());
  ASSERT_TRUE(svm.ok()) << svm.status().ToString();
  const nlohmann::json json = svm->ToJson();
  // Through text, as the model file stores it.
  StatusOr<SvmClassifier> loaded = SvmClassifier::FromJson(nlohmann::json::parse(json.dump()));
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  EXPECT_EQ(loaded->num_features(), 3);
  EXPECT_EQ(loaded->ToJson(), json);
  for (double a = -2.0; a <= 2.0; a += 0.37) {
    const std::vector<double> row = {a, 0.5 * a, 3.0};
    EXPECT_NEAR(loaded->ProbabilityOfClass1(row), svm->ProbabilityOfClass1(row), 1e-9);
  }
}

TEST(SvmClassifier, GroupedFoldsHoldOutWholeGroups) {
  std::vector<std::vector<double>> x;
  std::vector<int> y, groups;
  MakeRing(300, 4, &x, &y);
  for (int i = 0; i < 300; ++i) groups.push_back(i % 3);
  SvmTrainSummary summary;
  ASSERT_TRUE(SvmClassifier::Train(x, y, groups, SmallGrid(), &summary).ok());
  EXPECT_TRUE(summary.grouped_folds);
  EXPECT_EQ(summary.folds, 3);
}

TEST(SvmClassifier, RefusesBadTrainingDataAndBrokenModels) {
  EXPECT_FALSE(SvmClassifier::Train({}, {}, {}, SmallGrid()).ok());
  EXPECT_FALSE(SvmClassifier::Train({{1.0}, {2.0}}, {1, 1}, {}, SmallGrid()).ok());
  EXPECT_FALSE(SvmClassifier::Train({{1.0}, {2.0, 3.0}}, {0, 1}, {}, SmallGrid()).ok());
  EXPECT_FALSE(SvmClassifier::Train({{1.0}, {NAN}}, {0, 1}, {}, SmallGrid()).ok());
  EXPECT_FALSE(SvmClassifier::Train({{1.0}, {2.0}}, {0, 2}, {}, SmallGrid()).ok());

  std::vector<std::vector<double>> x;
  std::vector<int> y;
  MakeRing(100, 5, &x, &y);
  StatusOr<SvmClassifier> svm = SvmClassifier::Train(x, y, {}, SmallGrid());
  ASSERT_TRUE(svm.ok());
  nlohmann::json json = svm->ToJson();
  nlohmann::json no_model = json;
  no_model.erase("libsvm");
  EXPECT_FALSE(SvmClassifier::FromJson(no_model).ok());
  nlohmann::json garbage = json;
  garbage["libsvm"] = "this is not a libsvm model";
  EXPECT_FALSE(SvmClassifier::FromJson(garbage).ok());
  // A header value that does not parse (fuzz/model_fuzzer: libsvm's reader
  // leaked its header arrays on it), a count that does not match nr_class,
  // an unknown key, a key twice (libsvm's reader leaked the first array):
  // each refused with the line.
  const std::string text = json["libsvm"].get<std::string>();
  const auto with_line = [&](const std::string& key, const std::string& line) {
    nlohmann::json broken = json;
    std::string changed;
    std::istringstream lines(text);
    for (std::string l; std::getline(lines, l);) {
      changed += (l.rfind(key + " ", 0) == 0 ? line : l) + "\n";
    }
    broken["libsvm"] = changed;
    return broken;
  };
  for (const auto& [key, line] :
       std::vector<std::pair<std::string, std::string>>{{"rho", "rho -4.19962t4491149559"},
                                                        {"rho", "rho 1 2"},
                                                        {"gamma", "gamma nan"},
                                                        {"nr_class", "nr_class 2\nweights 1 2"},
                                                        {"svm_type", "svm_type big_svc"},
                                                        {"rho", "rho 0.5\nrho 0.5"},
                                                        {"label", "label 0 1\nlabel 0 1"},
                                                        {"gamma", "gamma 0.5\ngamma 0.5"}}) {
    const StatusOr<SvmClassifier> broken = SvmClassifier::FromJson(with_line(key, line));
    ASSERT_FALSE(broken.ok()) << line;
    EXPECT_NE(broken.status().message().find("line "), std::string::npos)
        << broken.status().message();
  }
  nlohmann::json short_scaling = json;
  short_scaling["scaling"]["mean"] = {0.0};
  short_scaling["scaling"]["stddev"] = {1.0};
  EXPECT_FALSE(SvmClassifier::FromJson(short_scaling).ok());
  nlohmann::json zero_stddev = json;
  zero_stddev["scaling"]["stddev"][0] = 0.0;
  EXPECT_FALSE(SvmClassifier::FromJson(zero_stddev).ok());
}

}  // namespace
}  // namespace ego
