#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <future>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/engine/floor_corrector.h"
#include "core/engine/frame_estimate.h"
#include "core/engine/keyframe_rotation_check.h"
#include "core/engine/manhattan_edges.h"
#include "core/engine/relocalizer.h"
#include "core/geometry/sim3.h"
#include "core/loop/local_loop_closer.h"
#include "core/vo/keyframe.h"

namespace ego {

// The loop closer's groups of absolute references, each with a bias of its
// own in the averaging (LocalLoopCloser::AbsoluteReference::group).
inline constexpr int kFloorReferences = 0;
inline constexpr int kEdgeReferences = 1;

// Corrections made so far, for the summary.
struct KeyframeCorrectionCounts {
  int rotation_checks_applied = 0;
  int rotation_checks_vetoed = 0;
  int floor_scale = 0;
  int floor_tilt = 0;
  int manhattan_frames = 0;
  int manhattan_rotation = 0;
};

// The absolute corrections of each new keyframe's pose, in turn: the rotation
// check (KeyframeRotationCheck) against an earlier keyframe, the scale and
// tilt from the parent's floor (FloorCorrector), the rotation from the new
// keyframe's edges (EdgeRotation). Each turns the frames since the parent by
// a growing part of its rotation (SpreadCorrection).
class KeyframeCorrector {
 public:
  KeyframeCorrector(const KeyframeRotationCheckOptions& rotation_check, const FloorOptions& floor,
                    const EdgeRotationOptions& edges, const LoopClosureOptions& loop,
                    const PinholeCamera& camera, uint64_t seed, bool threaded);

  // Frame `index`'s rotation prior (none when not measured), for the prior veto.
  void AddPrior(int64_t index, const std::optional<SO3d>& prior) { priors_.Add(index, prior); }
  // Starts the fit of the new keyframe's edges (EdgeRotation::StartFit).
  std::future<TimedEdges> StartFitEdges(const cv::Mat& working, int id) const {
    return edges_.StartFit(working, id);
  }

  struct Input {
    int id = -1;  // The new keyframe's.
    int64_t frame_index = 0;
    cv::Mat working;
    std::future<TimedEdges>* edges = nullptr;  // From StartFitEdges.
    const ActiveKeyframe* parent = nullptr;    // Its final depth.
    const std::map<int, Sim3d>* world_from_keyframe = nullptr;
  };
  struct Output {
    bool absolutely_corrected = false;  // By the floor or the edges.
    // The measurements for the loop closer: the parent's tilt from its
    // floor, the new keyframe's rotation from its edges.
    std::optional<LocalLoopCloser::AbsoluteReference> parent_floor;
    std::vector<LocalLoopCloser::AbsoluteReference> references;
  };
  // Corrects `world_from_new` (and the frames since the parent in
  // `estimates`); adds the parts' seconds to `time_s`.
  Output Correct(const Input& input, Sim3d* world_from_new, std::vector<FrameEstimate>* estimates,
                 std::map<std::string, double>* time_s);

  void Clear() { rotation_check_.Clear(); }  // A new segment.
  const KeyframeCorrectionCounts& counts() const { return counts_; }

 private:
  void CheckRotation(const Input& input, const std::optional<ManhattanFit>& edges,
                     Sim3d* world_from_new, std::vector<FrameEstimate>* estimates);
  std::optional<SO3d> FromEdges(const std::optional<ManhattanFit>& fit, int id,
                                const Sim3d& world_from_new, Output* output);

  KeyframeRotationCheckOptions rotation_check_options_;
  bool floor_on_;
  double floor_sigma_deg_;
  double edges_sigma_deg_;
  KeyframeRotationCheck rotation_check_;
  RotationPriorChain priors_;  // Since the last checked keyframe.
  FloorCorrector floor_;
  EdgeRotation edges_;
  KeyframeCorrectionCounts counts_;
};

}  // namespace ego
