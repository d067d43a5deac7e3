#pragma once

#include <cstdint>
#include <string>

#include "core/base/status.h"
#include "datasets/synth/scene.h"

namespace ego::synth {

struct WorldOptions {
  uint64_t seed = 1;                 // layout, textures and furniture
  int texture_size = 1024;           // texels per tile side (power of two, 64..4096)
  double min_route_length_m = 80.0;  // the walking route is at least this long (metres)
  bool terraces = false;             // street: raised terraces with stair flights on the route

  // InvalidArgument naming the first option out of range.
  Status Validate() const;
};

// A city route: straight streets of 40-90 m, alternately turning left and
// right (a staircase pattern, so the route never loops or crosses itself).
// Each street has a road, sidewalks with slabs, building fronts 2-3.5 m from
// the walker on one side and ~12 m on the other, lampposts, crates, benches,
// bollards, arcade pillars, parked cars and posters. With `terraces`, every
// second street has a terrace on the walker's sidewalk: 10 steps up (17 cm
// rise, 28 cm run), a 6 m platform, 10 steps down; the first one 15-23 m
// from the start. The walker keeps to the
// left sidewalk and crosses at the corners. Suited to street_walk, mixed_day
// and long_walk (the length grows with min_route_length_m).
World BuildStreetWorld(const WorldOptions& options);

// Indoor corridors 2.4 m wide and 2.7 m high with 90-degree corners: tiled
// floor, plaster walls with doors, posters and skirting, ceiling tiles, a few
// cabinets and bins against the walls.
World BuildCorridorWorld(const WorldOptions& options);

// A hall of 14 x 9 m: wooden floor, doors, posters, cabinets and tables,
// two rows of pillars; the route is a serpentine of three lanes with U-turns
// (34 m), walked back and forth with a loop at each end until it is
// min_route_length_m long.
World BuildRoomWorld(const WorldOptions& options);

// A stairwell: 6 m of hallway, a flight of 14 steps (17 cm rise, 28 cm run)
// between walls, and an upper hallway of 10 m.
World BuildStaircaseWorld(const WorldOptions& options);

}  // namespace ego::synth
