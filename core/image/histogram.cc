#include "core/image/histogram.h"

#include <algorithm>
#include <cmath>

#include "core/base/check.h"

namespace ego {
namespace {

// Keeps empty bins from making the divergence infinite.
constexpr double kFloor = 1e-6;

}  // namespace

IntensityHistogram ComputeHistogram(const cv::Mat& image, int step) {
  EGO_CHECK(image.type() == CV_8UC1 || image.type() == CV_32FC1);
  EGO_CHECK(step >= 1);
  std::array<double, IntensityHistogram::kBins> counts{};
  double total = 0.0;
  for (int y = 0; y < image.rows; y += step) {
    for (int x = 0; x < image.cols; x += step) {
      const double value = image.type() == CV_8UC1 ? image.at<uint8_t>(y, x)
                                                   : static_cast<double>(image.at<float>(y, x));
      const int bin = std::clamp(static_cast<int>(value * IntensityHistogram::kBins / 256.0), 0,
                                 IntensityHistogram::kBins - 1);
      counts[static_cast<size_t>(bin)] += 1.0;
      total += 1.0;
    }
  }
  IntensityHistogram histogram;
  double sum = 0.0;
  for (int b = 0; b < IntensityHistogram::kBins; ++b) {
    const double p = (total > 0.0 ? counts[static_cast<size_t>(b)] / total : 0.0) + kFloor;
    histogram.probability[static_cast<size_t>(b)] = p;
    sum += p;
  }
  for (double& p : histogram.probability) p /= sum;
  return histogram;
}

double KlDivergence(const IntensityHistogram& p, const IntensityHistogram& q) {
  double divergence = 0.0;
  for (size_t b = 0; b < p.probability.size(); ++b) {
    divergence += p.probability[b] * std::log(p.probability[b] / q.probability[b]);
  }
  return std::max(0.0, divergence);
}

double SymmetricKlDivergence(const IntensityHistogram& p, const IntensityHistogram& q) {
  return 0.5 * (KlDivergence(p, q) + KlDivergence(q, p));
}

}  // namespace ego
