// Validate() of the engine parts' options.
#include <string>

#include "core/engine/field_status.h"
#include "core/engine/floor_corrector.h"
#include "core/engine/floor_scale.h"
#include "core/engine/frame_tracking.h"
#include "core/engine/keyframe_decision.h"
#include "core/engine/keyframe_rotation_check.h"
#include "core/engine/loop_options.h"
#include "core/engine/manhattan_edges.h"
#include "core/engine/relocalizer.h"
#include "core/engine/two_view_initializer.h"

namespace ego {
namespace {

Status Invalid(const std::string& field, const std::string& rule, double value) {
  return InvalidArgumentError(field + " must be " + rule + " (is " + std::to_string(value) + ")");
}

Status Invalid(const std::string& field, const std::string& rule, int value) {
  return InvalidArgumentError(field + " must be " + rule + " (is " + std::to_string(value) + ")");
}

}  // namespace

Status TwoViewOptions::Validate() const {
  if (corners < 20) return Invalid("init.corners", "at least 20", corners);
  if (!(min_parallax_px > 0.0)) return Invalid("init.min_parallax_px", "> 0", min_parallax_px);
  if (max_frames < 2) return Invalid("init.max_frames", "at least 2", max_frames);
  return Status::Ok();
}

Status TrackingOptions::Validate() const {
  EGO_RETURN_IF_ERROR(internal::ValidateField(tracker, "tracking.tracker"));
  EGO_RETURN_IF_ERROR(internal::ValidateField(rotation_prior, "tracking.rotation_prior"));
  if (!(prior_reject_deg >= 0.0)) {
    return Invalid("tracking.prior_reject_deg", ">= 0", prior_reject_deg);
  }
  if (!(motion_prior.weight >= 0.0)) {
    return Invalid("tracking.motion_prior.weight", ">= 0", motion_prior.weight);
  }
  if (!(motion_prior.sigma_fraction >= 0.0)) {
    return Invalid("tracking.motion_prior.sigma_fraction", ">= 0", motion_prior.sigma_fraction);
  }
  if (!(motion_prior.sigma_min > 0.0)) {
    return Invalid("tracking.motion_prior.sigma_min", "> 0", motion_prior.sigma_min);
  }
  if (!(motion_prior.min_angle_deg >= 0.0 && motion_prior.min_angle_deg <= 180.0)) {
    return Invalid("tracking.motion_prior.min_angle_deg", "in [0, 180]",
                   motion_prior.min_angle_deg);
  }
  if (max_lost_frames < 1)
    return Invalid("tracking.max_lost_frames", "at least 1", max_lost_frames);
  if (!(max_rotation_hypothesis_deg >= 0.0)) {
    return Invalid("tracking.max_rotation_hypothesis_deg", ">= 0", max_rotation_hypothesis_deg);
  }
  return Status::Ok();
}

Status RelocalizerOptions::Validate() const {
  if (recent_keyframes < 0) {
    return Invalid("relocalise.recent_keyframes", ">= 0", recent_keyframes);
  }
  if (max_tries < 1) return Invalid("relocalise.max_tries", "at least 1", max_tries);
  if (!(max_angle_deg > 0.0)) return Invalid("relocalise.max_angle_deg", "> 0", max_angle_deg);
  return Status::Ok();
}

Status KeyframeOptions::Validate() const {
  if (interval < 1) return Invalid("keyframes.interval", "at least 1", interval);
  if (!(distance > 0.0)) return Invalid("keyframes.distance", "> 0", distance);
  if (!(min_usage >= 0.0 && min_usage <= 1.0)) {
    return Invalid("keyframes.min_usage", "in [0, 1]", min_usage);
  }
  if (!(fill_below_coverage >= 0.0 && fill_below_coverage <= 1.0)) {
    return Invalid("keyframes.fill_below_coverage", "in [0, 1]", fill_below_coverage);
  }
  return Status::Ok();
}

Status KeyframeRotationCheckOptions::Validate() const {
  if (!enabled) return Status::Ok();
  if (span < 1) return Invalid("rotation_check.span", "at least 1", span);
  if (!(prior_veto_deg >= 0.0)) {
    return Invalid("rotation_check.prior_veto_deg", ">= 0", prior_veto_deg);
  }
  if (!(edges_veto_deg >= 0.0)) {
    return Invalid("rotation_check.edges_veto_deg", ">= 0", edges_veto_deg);
  }
  if (triangle_min_inliers < 5) {
    return Invalid("rotation_check.triangle_min_inliers", "at least 5", triangle_min_inliers);
  }
  return internal::ValidateField(two_d, "rotation_check.two_d");
}

Status FloorScaleOptions::Validate() const {
  if (reference_keyframes < 1) {
    return Invalid("floor.scale.reference_keyframes", "at least 1", reference_keyframes);
  }
  if (!(gain > 0.0 && gain <= 1.0)) return Invalid("floor.scale.gain", "in (0, 1]", gain);
  if (!(max_log_ratio > 0.0)) return Invalid("floor.scale.max_log_ratio", "> 0", max_log_ratio);
  if (confirm_keyframes < 1) {
    return Invalid("floor.scale.confirm_keyframes", "at least 1", confirm_keyframes);
  }
  if (!(agree_log >= 0.0)) return Invalid("floor.scale.agree_log", ">= 0", agree_log);
  return Status::Ok();
}

Status FloorOptions::Validate() const {
  if (!hold_scale && !hold_tilt) return Status::Ok();
  EGO_RETURN_IF_ERROR(internal::ValidateField(plane, "floor.plane"));
  if (hold_scale) EGO_RETURN_IF_ERROR(scale.Validate());
  if (hold_tilt) EGO_RETURN_IF_ERROR(internal::ValidateField(tilt, "floor.tilt"));
  return Status::Ok();
}

Status EdgeRotationOptions::Validate() const {
  if (!enabled) return Status::Ok();
  EGO_RETURN_IF_ERROR(internal::ValidateField(lines, "manhattan.lines"));
  return internal::ValidateField(correction, "manhattan.correction");
}

Status LoopOptions::Validate() const { return internal::ValidateField(closer, "loop.closer"); }

}  // namespace ego
