#include "datasets/synth/scenario.h"

#include <algorithm>

#include "datasets/synth/random.h"
#include "datasets/synth/worlds.h"

namespace ego::synth {
namespace {

// Alternating walks and stops with fixations, long enough for `seconds`.
std::vector<Episode> WalkAndStopPlan(Rng* rng, double seconds, double walk_min, double walk_max,
                                     double stop_probability) {
  std::vector<Episode> plan;
  double total = 0.0;
  while (total < seconds + 5.0) {
    Episode walk{Activity::kTransit, rng->Uniform(walk_min, walk_max), rng->Bernoulli(0.6) ? 1 : 0};
    plan.push_back(walk);
    total += walk.duration_s;
    if (rng->Bernoulli(stop_probability)) {
      Episode stop{Activity::kStationary, rng->Uniform(4.0, 8.0), 1};
      plan.push_back(stop);
      total += stop.duration_s;
    }
  }
  return plan;
}

}  // namespace

Status ScenarioOptions::Validate() const {
  if (DefaultScenarioFrames(name) == 0)
    return InvalidArgumentError("unknown scenario '" + name + "'");
  if (num_frames < 0 || num_frames > 1000000)
    return InvalidArgumentError("num_frames must be in [0, 1e6]");
  if (!(fps >= 1.0 && fps <= 240.0)) return InvalidArgumentError("fps must be in [1, 240]");
  if (texture_size < 64 || texture_size > 4096 || (texture_size & (texture_size - 1)) != 0) {
    return InvalidArgumentError("texture_size must be a power of two in [64, 4096]");
  }
  return Status::Ok();
}

const std::vector<std::string>& ScenarioNames() {
  static const std::vector<std::string> names = {"street_walk", "corridor_walk", "mixed_day",
                                                 "sharp_turns", "long_walk",     "stair_climb"};
  return names;
}

int DefaultScenarioFrames(const std::string& name) {
  if (name == "street_walk" || name == "corridor_walk" || name == "sharp_turns") return 600;
  if (name == "mixed_day") return 1200;
  if (name == "long_walk") return 10000;
  if (name == "stair_climb") return 450;
  return 0;
}

SynthCamera DefaultHeadCamera(int width, int height, bool distortion) {
  return distortion ? SynthCamera::Fisheye(width, height, 110.0)
                    : SynthCamera::Pinhole(width, height, 110.0);
}

StatusOr<Scenario> BuildScenario(const ScenarioOptions& options) {
  if (Status status = options.Validate(); !status.ok()) {
    return InvalidArgumentError("synth: " + status.message());
  }
  Scenario scenario;
  scenario.name = options.name;
  HeadMotionOptions& motion = scenario.motion_options;
  motion.fps = options.fps;
  motion.num_frames =
      options.num_frames > 0 ? options.num_frames : DefaultScenarioFrames(options.name);
  motion.seed = HashCombine(options.seed, 0x30710ULL);
  const double seconds = motion.num_frames / motion.fps;
  Rng rng(HashCombine(options.seed, 0x9A7ULL));

  WorldOptions world_options;
  world_options.seed = options.seed;
  world_options.texture_size = options.texture_size;
  // Walking at up to 1.55 m/s, with margin.
  world_options.min_route_length_m = std::max(60.0, seconds * 1.6 + 20.0);

  const std::string& name = options.name;
  if (name == "street_walk") {
    scenario.world = std::make_unique<World>(BuildStreetWorld(world_options));
    scenario.plan = WalkAndStopPlan(&rng, seconds, 8.0, 14.0, 0.0);
  } else if (name == "corridor_walk") {
    scenario.world = std::make_unique<World>(BuildCorridorWorld(world_options));
    scenario.plan = WalkAndStopPlan(&rng, seconds, 8.0, 14.0, 0.0);
  } else if (name == "mixed_day" || name == "long_walk") {
    world_options.terraces = true;
    scenario.world = std::make_unique<World>(BuildStreetWorld(world_options));
    if (name == "mixed_day") {
      // Walk, stop and look around, climb the first terrace, walk over it and
      // down, stop again; then walks and stops as in long_walk.
      scenario.plan = {{Activity::kTransit, rng.Uniform(5.0, 7.0), 0},
                       {Activity::kStationary, rng.Uniform(5.0, 7.0), 1},
                       {Activity::kStairs, 0.0, 0},
                       {Activity::kTransit, rng.Uniform(9.0, 11.0), 1},
                       {Activity::kStationary, rng.Uniform(4.0, 6.0), 1}};
      const std::vector<Episode> rest = WalkAndStopPlan(&rng, seconds, 8.0, 16.0, 0.5);
      scenario.plan.insert(scenario.plan.end(), rest.begin(), rest.end());
    } else {
      scenario.plan = WalkAndStopPlan(&rng, seconds, 20.0, 45.0, 0.4);
    }
  } else if (name == "sharp_turns") {
    scenario.world = std::make_unique<World>(BuildRoomWorld(world_options));
    scenario.plan = WalkAndStopPlan(&rng, seconds, 6.0, 10.0, 0.3);
    motion.glance_rate_hz = 0.45;
    motion.sweep_span_min_deg = 30.0;
    motion.sweep_frequency_min = 0.3;
  } else {  // stair_climb
    scenario.world = std::make_unique<World>(BuildStaircaseWorld(world_options));
    scenario.plan = {
        {Activity::kTransit, 3.0, 0}, {Activity::kStairs, 0.0, 0}, {Activity::kTransit, 1e6, 0}};
  }
  StatusOr<HeadTrajectory> trajectory = GenerateHeadMotion(*scenario.world, scenario.plan, motion);
  if (!trajectory.ok()) return trajectory.status();
  scenario.trajectory = std::move(trajectory).value();
  return scenario;
}

}  // namespace ego::synth
