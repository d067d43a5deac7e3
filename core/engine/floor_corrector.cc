#include "core/engine/floor_corrector.h"

#include "core/base/logging.h"
#include "core/base/math.h"

namespace ego {

FloorCorrector::FloorCorrector(const FloorOptions& options, const PinholeCamera& camera,
                               uint64_t seed)
    : options_(options), camera_(camera), seed_(seed), scale_(options.scale), tilt_(options.tilt) {}

FloorCorrection FloorCorrector::Update(const Keyframe& keyframe, const Sim3d& world_from_keyframe) {
  FloorCorrection correction;
  const Eigen::Vector3d down_in_world =
      world_from_keyframe.rotation().matrix() * Eigen::Vector3d::UnitY();
  down_sum_ += down_in_world;
  if (!options_.hold_scale && !options_.hold_tilt) return correction;
  const Eigen::Vector3d down_in_cam =
      world_from_keyframe.rotation().matrix().transpose() * down_sum_;
  const std::optional<GroundPlane> plane =
      FitGroundPlane(keyframe.depth, camera_, down_in_cam, options_.plane,
                     seed_ + static_cast<uint64_t>(keyframe.id));
  if (!plane) return correction;
  if (options_.hold_tilt) {
    const Eigen::Vector3d floor_down =
        world_from_keyframe.rotation().matrix() * plane->normal_in_cam;
    const SO3d tilt = tilt_.Update(floor_down);
    EGO_LOG(kDebug) << "floor of keyframe " << keyframe.id << ": " << tilt_.last_angle_deg()
                    << " deg off the reference (" << tilt_.off_run()
                    << " in a row beyond the gate), tilt correction " << RadToDeg(tilt.Log().norm())
                    << " deg";
    if (tilt.Log().norm() > 0.0) correction.tilt = tilt;
    if (const std::optional<SO3d>& turn = tilt_.last_measured_turn()) {
      const Eigen::Vector3d down = tilt_.reference_down();
      correction.measured_world_from_keyframe = *turn * world_from_keyframe.rotation();
      correction.measured_axes = Eigen::Matrix3d::Identity() - down * down.transpose();
    }
  }
  if (options_.hold_scale) {
    const double height = plane->height * world_from_keyframe.scale();
    const bool had_reference = scale_.has_reference();
    const std::optional<double> factor = scale_.Update(height);
    if (factor) {
      correction.scale = *factor;
      correction.scale_corrected = true;
    }
    if (had_reference) {
      EGO_LOG(kDebug) << "floor of keyframe " << keyframe.id << ": height " << height
                      << " (reference " << scale_.reference_height() << "), " << plane->inliers
                      << " of " << plane->candidates << " points, scale factor "
                      << correction.scale;
    }
  }
  return correction;
}

}  // namespace ego
