#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <future>
#include <optional>

#include "core/base/status.h"
#include "core/camera/pinhole_camera.h"
#include "core/geometry/so3.h"
#include "core/vo/manhattan.h"

namespace ego {

// Rotation from the straight edges of a Manhattan world (core/vo/manhattan.h):
// each new keyframe's edges give the three directions the scene is built
// along, as seen from the camera; against the frame of the first reference
// keyframes they measure the keyframe's world rotation, heading included,
// with no drift, and the keyframe (and the frames since the last one, by a
// growing part) turns towards it beyond the deadband. Keyframes without edges
// of two directions are left alone.
struct EdgeRotationOptions {
  // Default on; off for scenes that are not built (forests, open fields).
  bool enabled = true;
  ManhattanOptions lines;                 // Line detection and the frame's fit.
  ManhattanCorrectionOptions correction;  // The reference and the gate.

  Status Validate() const;
};

// The Manhattan frame of a new keyframe's straight edges, if they give one,
// and the seconds the fit took.
struct TimedEdges {
  std::optional<ManhattanFit> fit;
  double seconds = 0.0;
};

// Fits each new keyframe's edges (DetectLines, FitManhattanFrame), in
// another thread when `threaded`, and turns the fit into the keyframe's
// rotation correction (ManhattanTracker).
class EdgeRotation {
 public:
  EdgeRotation(const EdgeRotationOptions& options, const PinholeCamera& camera, uint64_t seed,
               bool threaded)
      : options_(options),
        camera_(camera),
        seed_(seed),
        threaded_(threaded),
        tracker_(options.correction) {}

  // Starts the fit of keyframe `id`'s working image; without the thread it
  // runs when the future is asked. The fit reads only the image and the
  // options. Nothing when off.
  std::future<TimedEdges> StartFit(const cv::Mat& working, int id) const;

  // The world rotation (on the left) for keyframe `id` at `world_from_cam`
  // from its edges' `fit`: identity while the reference forms or when the
  // estimate agrees.
  SO3d Correct(const ManhattanFit& fit, int id, const SO3d& world_from_cam);

  const ManhattanTracker& tracker() const { return tracker_; }

 private:
  EdgeRotationOptions options_;
  PinholeCamera camera_;
  uint64_t seed_;
  bool threaded_;
  ManhattanTracker tracker_;
};

}  // namespace ego
