#pragma once

// Per-frame features of the activity tasks (paper, sections 5.1 and 5.2):
// the camera's inter-frame translations summed over windows of 10 frames,
// expressed in a frame that monocular egomotion can know.
//
// * Gravity: with no IMU, the mean of the camera's down axis (R * e_y) over
//   the video (a head-mounted camera looks roughly level on average),
//   levelled with the motion (`level_gravity`: walking is horizontal).
// * Heading: the mean camera forward axis over +-`heading_half_window`
//   frames, projected on the horizontal plane. The local frame is then
//   x = right, y = down (gravity), z = forward, as the paper's X, Y and Z.
// * Scale: monocular translations have an arbitrary unit, so they are
//   divided by a robust per-video scale: the `scale_percentile` of the
//   horizontal path over a window (the walking speed when the video has
//   walking). Ratios (straightness, vertical over horizontal travel) and
//   rotation rates need no scale at all. The scale has a floor, `min_scale`
//   of the trajectory's unit: a camera that never moves (a tripod, a person
//   who stands the whole video) would otherwise have its noise blown up to
//   walking size. Both units a trajectory comes in are human-sized: metres
//   (ground truth: walking travels ~0.45 a window) and the engine's unit,
//   the mean scene depth of the first keyframe (walking: ~0.03-0.1 a
//   window; a still camera: ~1e-4).
//
// The flow baseline (Poleg et al. 2014) gives features of the same shape
// from the cumulative displacement curves (tasks/common/displacement_curves.h).

#include <array>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/types/labels.h"
#include "core/types/trajectory.h"
#include "tasks/common/displacement_curves.h"

namespace ego {

enum class ActivityTask { kSegment, kStairs };

const char* ActivityTaskName(ActivityTask task);  // "segment", "stairs"
bool ParseActivityTask(const std::string& name, ActivityTask* task);

// Class 0 and class 1 of a task: segment {"stationary", "transit"}, stairs
// {"static", "stairs"}.
std::array<std::string, 2> ActivityClassNames(ActivityTask task);
// The class (0 or 1) of a labelled activity: segment maps stairs to transit,
// stairs maps transit and stationary to static (docs/formats.md).
int ActivityClassOf(ActivityTask task, Activity activity);
// -1 when `name` is neither class name of the task (nor, for CSV labels, an
// activity of labels.json that maps onto one).
int ActivityClassOfName(ActivityTask task, const std::string& name);

// Where the features come from; stored in a model file with their version,
// so a model is never applied to features it was not trained on.
enum class FeatureKind { kEgomotion, kFlow };
const char* FeatureKindName(FeatureKind kind);  // "egomotion", "flow"
bool ParseFeatureKind(const std::string& name, FeatureKind* kind);
// 2: the leading and trailing windows (edge_windows), the gravity levelled
// with the motion (level_gravity) and the height curve of FeatureMatrix.
inline constexpr int kEgomotionFeatureVersion = 2;
inline constexpr int kFlowFeatureVersion = 1;

struct ActivityFeatureOptions {
  int window_frames = 10;          // The paper's accumulation window [frames].
  int context_frames = 30;         // A second, longer window [frames]; 0: none.
  int heading_half_window = 15;    // Frames either side averaged for the heading.
  double scale_percentile = 80.0;  // Of the horizontal window path, for the scale [%].
  double min_scale = 0.005;        // Floor of the scale [trajectory units a window].
  bool rotation_features = true;   // Add the rotation-rate statistics of the window.
  // Add the vertical net, horizontal travel and climb angle of the window
  // that ends at the frame and of the one that starts there: where a flight
  // of stairs begins, one climbs and the other does not.
  bool edge_windows = false;
  // Level the gravity estimate with the motion (walking is horizontal): the
  // mean camera axis alone is tilted by the mean head pitch, which leaks
  // walking into the vertical (a climb angle of ~0.1 rad on flat ground).
  bool level_gravity = true;
  Status Validate() const;
};

// One row of features a frame, in frame order.
struct FeatureMatrix {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::vector<double> timestamps_s;  // One a row.
  double scale = 0.0;                // The per-video scale the translations were divided by.
  // Egomotion features only (empty for flow): the cumulative upward
  // displacement a row, in units of the scale, for the boundary refinement
  // of stairs (where this curve, over the distance walked, bends is where a
  // flight begins or ends).
  std::vector<double> height;
  std::vector<double> distance;  // Cumulative horizontal path, the same units.
  int num_frames() const { return static_cast<int>(rows.size()); }
};

// Egomotion features of every pose of `trajectory` (at least 2 poses).
// Lost poses contribute no motion.
StatusOr<FeatureMatrix> ComputeEgomotionFeatures(const Trajectory& trajectory,
                                                 const ActivityFeatureOptions& options);

// Flow-baseline features of every frame of `curves`; `width` and `height`
// are the size of the frames the curves were measured on [px].
StatusOr<FeatureMatrix> ComputeFlowFeatures(const DisplacementCurves& curves, int width, int height,
                                            const ActivityFeatureOptions& options);

// The translation curves of the plots (paper, figures 7 and 8): cumulative
// displacement a frame in the gravity + heading frame, divided by the scale.
struct LocalTranslationCurves {
  std::vector<double> timestamps_s;
  std::vector<double> x;  // Right.
  std::vector<double> y;  // Down (gravity).
  std::vector<double> z;  // Forward.
};
StatusOr<LocalTranslationCurves> ComputeLocalTranslationCurves(
    const Trajectory& trajectory, const ActivityFeatureOptions& options);

}  // namespace ego
