#include "core/engine/keyframe_corrector.h"

#include "core/base/timing.h"
#include "core/engine/keyframe_graph.h"

namespace ego {

KeyframeCorrector::KeyframeCorrector(const KeyframeRotationCheckOptions& rotation_check,
                                     const FloorOptions& floor, const EdgeRotationOptions& edges,
                                     const LoopClosureOptions& loop, const PinholeCamera& camera,
                                     uint64_t seed, bool threaded)
    : rotation_check_options_(rotation_check),
      floor_on_(floor.hold_scale || floor.hold_tilt),
      floor_sigma_deg_(loop.floor_prior_sigma_deg),
      edges_sigma_deg_(loop.edges_prior_sigma_deg),
      rotation_check_(rotation_check, camera),
      floor_(floor, camera, seed),
      edges_(edges, camera, seed, threaded) {}

KeyframeCorrector::Output KeyframeCorrector::Correct(const Input& input, Sim3d* world_from_new,
                                                     std::vector<FrameEstimate>* estimates,
                                                     std::map<std::string, double>* time_s) {
  Output output;
  TimedEdges timed = input.edges->get();
  if (timed.fit) ++counts_.manhattan_frames;
  (*time_s)["manhattan"] += timed.seconds;
  const std::optional<ManhattanFit> edges = std::move(timed.fit);
  if (rotation_check_options_.enabled) {
    const SteadyClock::time_point start = SteadyClock::now();
    CheckRotation(input, edges, world_from_new, estimates);
    (*time_s)["rotation_check"] += SecondsSince(start);
  }
  // The parent's floor: its depth has seen all its frames.
  const SteadyClock::time_point floor_start = SteadyClock::now();
  const ActiveKeyframe& parent = *input.parent;
  const FloorCorrection floor = floor_.Update(*parent.keyframe, parent.world_from_keyframe);
  if (floor.tilt) ++counts_.floor_tilt;
  if (floor.scale_corrected) ++counts_.floor_scale;
  if (floor.measured_world_from_keyframe) {
    output.parent_floor =
        LocalLoopCloser::AbsoluteReference{*floor.measured_world_from_keyframe, floor.measured_axes,
                                           floor_sigma_deg_, kFloorReferences};
  }
  if (floor_on_) (*time_s)["ground_scale"] += SecondsSince(floor_start);

  world_from_new->set_scale(world_from_new->scale() * floor.scale);
  const int64_t from = parent.keyframe->frame_index;
  if (floor.tilt) {
    output.absolutely_corrected = true;
    SpreadCorrection(from, input.frame_index, *floor.tilt, estimates);
    *world_from_new = Sim3d(world_from_new->scale(), *floor.tilt * world_from_new->rotation(),
                            world_from_new->translation());
  }
  if (const std::optional<SO3d> turn = FromEdges(edges, input.id, *world_from_new, &output)) {
    output.absolutely_corrected = true;
    SpreadCorrection(from, input.frame_index, *turn, estimates);
    *world_from_new = Sim3d(world_from_new->scale(), *turn * world_from_new->rotation(),
                            world_from_new->translation());
  }
  return output;
}

void KeyframeCorrector::CheckRotation(const Input& input, const std::optional<ManhattanFit>& edges,
                                      Sim3d* world_from_new,
                                      std::vector<FrameEstimate>* estimates) {
  KeyframeRotationCheck::Input check;
  check.id = input.id;
  check.frame_index = input.frame_index;
  check.working = input.working;
  check.world_from_new = *world_from_new;
  check.world_from_keyframe = input.world_from_keyframe;
  check.edges = &edges;
  check.manhattan = &edges_.tracker();
  const KeyframeRotationCheck::Outcome outcome = rotation_check_.Check(check, priors_);
  if (outcome.vetoed) ++counts_.rotation_checks_vetoed;
  if (outcome.world_from_new) {
    // The new keyframe's world rotation becomes the 2D one, and the frames
    // since the keyframe checked against turn with it; its position stays.
    const SO3d& corrected = *outcome.world_from_new;
    SpreadCorrection(outcome.old_frame_index, input.frame_index,
                     corrected * world_from_new->rotation().inverse(), estimates);
    *world_from_new = Sim3d(world_from_new->scale(), corrected, world_from_new->translation());
    ++counts_.rotation_checks_applied;
  }
  priors_.Restart(input.frame_index);
}

std::optional<SO3d> KeyframeCorrector::FromEdges(const std::optional<ManhattanFit>& fit, int id,
                                                 const Sim3d& world_from_new, Output* output) {
  if (!fit) return std::nullopt;
  std::optional<SO3d> correction;
  const SO3d turn = edges_.Correct(*fit, id, world_from_new.rotation());
  if (turn.Log().norm() > 0.0) {
    correction = turn;
    ++counts_.manhattan_rotation;
  }
  if (const std::optional<SO3d>& measured = edges_.tracker().last_measured()) {
    output->references.push_back(
        {*measured, Eigen::Matrix3d::Identity(), edges_sigma_deg_, kEdgeReferences});
  }
  return correction;
}

}  // namespace ego
