#pragma once

#include <cstdint>
#include <optional>

#include "core/base/status.h"
#include "core/camera/pinhole_camera.h"
#include "core/engine/floor_scale.h"
#include "core/geometry/sim3.h"
#include "core/geometry/so3.h"
#include "core/vo/ground_plane.h"
#include "core/vo/keyframe.h"

namespace ego {

// Scale and tilt from the floor fitted to each keyframe's depth
// (FloorCorrector).
struct FloorOptions {
  // Hold the scale by the camera's height above the floor. Default on (right
  // for a head-mounted camera); off for a hand-held or vehicle camera.
  bool hold_scale = true;
  // Hold the camera's pitch and roll by the floor's normal. Default on.
  bool hold_tilt = true;
  GroundPlaneOptions plane;  // The floor fit.
  FloorScaleOptions scale;
  FloorTiltOptions tilt;

  Status Validate() const;
};

// What the floor of the active keyframe asks of the next keyframe.
struct FloorCorrection {
  double scale = 1.0;            // Its scale's factor.
  bool scale_corrected = false;  // FloorScale gave a factor.
  std::optional<SO3d> tilt;      // Its world rotation's correction (on the left).
  // The active keyframe's world rotation the floor measured (FloorTiltTracker::
  // last_measured_turn), and the axes it fixes (across gravity), for the loop
  // closer's averaging.
  std::optional<SO3d> measured_world_from_keyframe;
  Eigen::Matrix3d measured_axes = Eigen::Matrix3d::Zero();
};

// Fits the floor to each keyframe's final depth (FitGroundPlane, gravity from
// the mean of the keyframes' down axes) and turns it into the scale
// (FloorScale) and tilt (FloorTiltTracker) corrections of the next keyframe.
class FloorCorrector {
 public:
  FloorCorrector(const FloorOptions& options, const PinholeCamera& camera, uint64_t seed);

  // The corrections of the next keyframe from the floor of `keyframe`, at
  // `world_from_keyframe`, whose depth has seen all its frames; none when
  // there is no floor or while the references form. Every keyframe counts
  // towards gravity, also with both corrections off.
  FloorCorrection Update(const Keyframe& keyframe, const Sim3d& world_from_keyframe);

  const FloorScale& scale() const { return scale_; }
  const FloorTiltTracker& tilt() const { return tilt_; }

 private:
  FloorOptions options_;
  PinholeCamera camera_;
  uint64_t seed_;
  Eigen::Vector3d down_sum_ = Eigen::Vector3d::Zero();  // The keyframes' down axes, in the world.
  FloorScale scale_;
  FloorTiltTracker tilt_;
};

}  // namespace ego
