#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ego {

// One pixel's inverse-depth hypothesis, a Gaussian N(inverse_depth, variance)
// as in LSD-SLAM (Engel et al. 2014) and semi-dense VO (Engel et al. 2013).
struct DepthHypothesis {
  float inverse_depth = 0.0f;  // 1 / z in the keyframe [1 / map unit].
  float variance = 0.0f;       // Variance of inverse_depth [1 / unit^2].
  // Smoothed inverse depth after regularisation over neighbours; what the
  // tracker uses. Equals inverse_depth until regularised.
  float inverse_depth_smoothed = 0.0f;
  float variance_smoothed = 0.0f;
  int16_t validity = 0;  // Successful observations minus failures; decides removal.
  // Failed stereo creations at this pixel, counted down from 0 (LSD-SLAM's
  // blacklist): below DepthMapperOptions::blacklist_threshold the mapper stops
  // trying to create a hypothesis here (repetitive or occluded texture).
  int8_t blacklist = 0;
  // Updates to skip before the next stereo observation of this pixel: set
  // when the last search was already short (the hypothesis is precise for
  // the current baseline), as LSD-SLAM's nextStereoFrameMinID.
  uint8_t skip_updates = 0;
  bool valid = false;
  // Set by DepthMapper::FillUnknown: a prior, not a measurement. The tracker
  // uses it; the mapper searches the pixel's whole epipolar line as for a
  // pixel without hypothesis (and replaces the prior by what it finds), and
  // neither smooths its neighbours with it nor propagates it to the next
  // keyframe.
  bool from_prior = false;
};

// A semi-dense inverse-depth map at the resolution of a keyframe's level 0.
class DepthMap {
 public:
  DepthMap() = default;
  DepthMap(int width, int height)
      : width_(width), height_(height), pixels_(static_cast<size_t>(width) * height) {}

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return pixels_.empty(); }

  DepthHypothesis& at(int x, int y) {
    assert(x >= 0 && y >= 0 && x < width_ && y < height_);
    return pixels_[static_cast<size_t>(y) * width_ + x];
  }
  const DepthHypothesis& at(int x, int y) const {
    assert(x >= 0 && y >= 0 && x < width_ && y < height_);
    return pixels_[static_cast<size_t>(y) * width_ + x];
  }
  std::vector<DepthHypothesis>& pixels() { return pixels_; }
  const std::vector<DepthHypothesis>& pixels() const { return pixels_; }

  int CountValid() const {
    int count = 0;
    for (const DepthHypothesis& h : pixels_) count += h.valid ? 1 : 0;
    return count;
  }

  // Mean of the valid smoothed inverse depths; 0 when none is valid.
  double MeanInverseDepth() const {
    double sum = 0.0;
    int count = 0;
    for (const DepthHypothesis& h : pixels_) {
      if (!h.valid) continue;
      sum += h.inverse_depth_smoothed;
      ++count;
    }
    return count > 0 ? sum / count : 0.0;
  }

  // Multiplies every inverse depth by `factor` (and variances by factor^2):
  // the map expressed in a scale 1/factor times the old one.
  void Rescale(float factor) {
    for (DepthHypothesis& h : pixels_) {
      h.inverse_depth *= factor;
      h.inverse_depth_smoothed *= factor;
      h.variance *= factor * factor;
      h.variance_smoothed *= factor * factor;
    }
  }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<DepthHypothesis> pixels_;
};

// The valid hypotheses of a depth map and what the tracker reads of them
// (inverse depth, smoothed inverse depth, their variances): 20 bytes a valid
// pixel, where the full map takes 24 bytes for every pixel. For keeping many
// keyframes' final maps cheaply (the loop window: up to 32 maps, a fifth to
// a third of whose pixels are valid). Expand() gives a map with those fields
// of the valid pixels and default hypotheses elsewhere; the mapper's
// bookkeeping (validity, blacklist, skip counts, priors) is not kept, so the
// expanded map is for tracking against, not for mapping on.
class CompactDepthMap {
 public:
  CompactDepthMap() = default;
  explicit CompactDepthMap(const DepthMap& map) : width_(map.width()), height_(map.height()) {
    const std::vector<DepthHypothesis>& pixels = map.pixels();
    for (size_t i = 0; i < pixels.size(); ++i) {
      const DepthHypothesis& h = pixels[i];
      if (!h.valid) continue;
      points_.push_back({static_cast<uint32_t>(i), h.inverse_depth, h.variance,
                         h.inverse_depth_smoothed, h.variance_smoothed});
    }
    points_.shrink_to_fit();
  }

  int width() const { return width_; }
  int height() const { return height_; }
  size_t size() const { return points_.size(); }

  DepthMap Expand() const {
    DepthMap map(width_, height_);
    std::vector<DepthHypothesis>& pixels = map.pixels();
    for (const Point& p : points_) {
      DepthHypothesis& h = pixels[p.index];
      h.inverse_depth = p.inverse_depth;
      h.variance = p.variance;
      h.inverse_depth_smoothed = p.inverse_depth_smoothed;
      h.variance_smoothed = p.variance_smoothed;
      h.valid = true;
    }
    return map;
  }

 private:
  struct Point {
    uint32_t index;  // y * width + x.
    float inverse_depth;
    float variance;
    float inverse_depth_smoothed;
    float variance_smoothed;
  };
  int width_ = 0;
  int height_ = 0;
  std::vector<Point> points_;
};

}  // namespace ego
