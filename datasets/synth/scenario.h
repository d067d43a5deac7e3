#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "datasets/synth/camera_model.h"
#include "datasets/synth/motion.h"
#include "datasets/synth/scene.h"

namespace ego::synth {

// The named test beds of `egotask synth`:
//   street_walk    city streets, walking with head sweeps, glances, a few fixations (600 frames)
//   corridor_walk  indoor corridors with corners (600 frames)
//   mixed_day      city with terraces: transit, stationary, stairs and fixations (1200 frames)
//   sharp_turns    a hall walked in a serpentine, many fast glances and wide sweeps (600 frames)
//   long_walk      a long loop-free city route (10000 frames)
//   stair_climb    a stairwell: hallway, 14 steps up, upper hallway (450 frames)
struct ScenarioOptions {
  std::string name = "street_walk";
  int num_frames = 0;       // 0: the scenario's default
  double fps = 30.0;        // frames per second
  uint64_t seed = 1;        // world layout, textures and head motion
  int texture_size = 1024;  // texels per texture tile side (power of two)

  // InvalidArgument for an unknown scenario or an option out of range.
  Status Validate() const;
};

struct Scenario {
  std::string name;
  std::unique_ptr<World> world;  // on the heap: renderers keep references to its scene
  std::vector<Episode> plan;
  HeadMotionOptions motion_options;
  HeadTrajectory trajectory;
};

const std::vector<std::string>& ScenarioNames();
// Frames of a scenario when ScenarioOptions::num_frames is 0; 0 for an unknown name.
int DefaultScenarioFrames(const std::string& name);

StatusOr<Scenario> BuildScenario(const ScenarioOptions& options);

// The head camera of the generator: GoPro-like fisheye, ~110 degrees
// horizontal field of view, or a pinhole of the same horizontal field when
// `distortion` is false.
SynthCamera DefaultHeadCamera(int width, int height, bool distortion);

}  // namespace ego::synth
