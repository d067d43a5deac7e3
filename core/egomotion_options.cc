// EgomotionOptions::Validate and EgomotionSummary::BriefReport.
#include <sstream>
#include <string>

#include "core/egomotion_estimator.h"
#include "core/engine/field_status.h"

namespace ego {

Status EgomotionOptions::Validate() const {
  EGO_RETURN_IF_ERROR(internal::ValidateField(undistort, "undistort"));
  EGO_RETURN_IF_ERROR(tracking.Validate());
  EGO_RETURN_IF_ERROR(internal::ValidateField(mapper, "mapper"));
  EGO_RETURN_IF_ERROR(loop.Validate());
  if (pyramid_levels < tracking.tracker.coarsest_level + 1) {
    return InvalidArgumentError(
        "pyramid_levels must be at least tracking.tracker.coarsest_level + 1 (" +
        std::to_string(tracking.tracker.coarsest_level + 1) + ", is " +
        std::to_string(pyramid_levels) + ")");
  }
  EGO_RETURN_IF_ERROR(keyframes.Validate());
  EGO_RETURN_IF_ERROR(init.Validate());
  EGO_RETURN_IF_ERROR(relocalise.Validate());
  EGO_RETURN_IF_ERROR(rotation_check.Validate());
  EGO_RETURN_IF_ERROR(floor.Validate());
  return manhattan.Validate();
}

std::string EgomotionSummary::BriefReport() const {
  std::ostringstream out;
  out << frames << " frames: " << tracked << " tracked, " << interpolated << " interpolated, "
      << lost << " lost; " << keyframes << " keyframes, " << relocalisations << " relocalisations, "
      << loops << " loops, " << rotation_corrections << " rotation corrections, "
      << rotation_checks_applied << " keyframe rotations from 2D (" << rotation_checks_vetoed
      << " vetoed), " << ground_scale_updates << " scales and " << ground_tilt_updates
      << " tilts from the floor, " << manhattan_updates << " rotations from edges (of "
      << manhattan_frames << " Manhattan frames), " << breaks << " breaks (" << initialization
      << " start)";
  return out.str();
}

}  // namespace ego
