#include "datasets/synth/worlds.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "datasets/synth/random.h"

namespace ego::synth {
namespace {

// Creates each (kind, variant) texture once and hands out materials with
// their own gain and coordinate offset, so surfaces sharing a texture differ.
class MaterialKit {
 public:
  MaterialKit(Scene* scene, uint64_t seed, int texture_size)
      : scene_(scene), seed_(seed), size_(texture_size), rng_(HashCombine(seed, 0x4B17ULL)) {}

  int Get(TextureKind kind, int variant = 0, double gain = 1.0, bool random_offset = true) {
    const auto key = std::make_pair(static_cast<int>(kind), variant);
    auto it = textures_.find(key);
    if (it == textures_.end()) {
      const uint64_t seed = HashCombine(seed_, static_cast<uint64_t>(variant) * 7919ULL + 13ULL);
      it = textures_.emplace(key, scene_->AddTexture(MakeTexture(kind, seed, size_))).first;
    }
    Material material;
    material.texture = it->second;
    material.gain = static_cast<float>(gain);
    if (random_offset) {
      const double tile = TextureTileMetres(kind);
      material.uv_offset_m = Eigen::Vector2d(rng_.Uniform(0.0, tile), 0.0);
    }
    return scene_->AddMaterial(material);
  }

 private:
  Scene* scene_;
  uint64_t seed_;
  int size_;
  Rng rng_;
  std::map<std::pair<int, int>, int> textures_;
};

// A straight leg of a layout: a = along the leg from its start corner, b =
// to the left of the walking direction, z up. Legs are axis-aligned in the
// world, so boxes given in leg coordinates are axis-aligned boxes.
struct Leg {
  Eigen::Vector2d start;
  Eigen::Vector2d dir;
  Eigen::Vector2d left;
  double length = 0.0;
  int turn_in = 0;   // +1 left, -1 right, 0 none (the turn at the start corner)
  int turn_out = 0;  // the turn at the end corner

  Eigen::Vector2d At(double a, double b) const { return start + a * dir + b * left; }
  Eigen::Vector3d At3(double a, double b, double z) const {
    const Eigen::Vector2d p = At(a, b);
    return Eigen::Vector3d(p.x(), p.y(), z);
  }
  Eigen::Vector3d Dir3() const { return Eigen::Vector3d(dir.x(), dir.y(), 0.0); }
  Eigen::Vector3d Left3() const { return Eigen::Vector3d(left.x(), left.y(), 0.0); }

  int AddBox(Scene* scene, double a0, double a1, double b0, double b1, double z0, double z1,
             int side, int cap) const {
    const Eigen::Vector3d p = At3(a0, b0, z0), q = At3(a1, b1, z1);
    return scene->AddAxisBox(p.cwiseMin(q), p.cwiseMax(q), side, cap);
  }
  // A vertical rectangle facing the leg's axis, on the wall at lateral b.
  int AddWallQuad(Scene* scene, double a0, double width, double b, double z0, double height,
                  int material) const {
    return scene->AddQuad(At3(a0, b, z0), Dir3() * width, Eigen::Vector3d(0.0, 0.0, height),
                          material);
  }

  // Extent along the leg of the wall or building line on `side` (+1 left,
  // -1 right) at lateral distance `half_width`: trimmed at inner corners,
  // extended by `extension` past outer corners, `end_margin` at dead ends.
  std::pair<double, double> SideRange(int side, double half_width, double extension,
                                      double end_margin) const {
    double a_begin = -end_margin, a_end = length + end_margin;
    if (turn_in == side) a_begin = half_width;
    if (turn_in == -side) a_begin = -half_width - extension;
    if (turn_out == side) a_end = length - half_width;
    if (turn_out == -side) a_end = length + half_width + extension;
    return {a_begin, a_end};
  }
};

// Axis-aligned legs turning alternately left and right: +x, +y, +x, ...
std::vector<Leg> ZigZagLegs(const std::vector<double>& lengths) {
  std::vector<Leg> legs;
  Eigen::Vector2d corner(0.0, 0.0);
  for (size_t i = 0; i < lengths.size(); ++i) {
    Leg leg;
    leg.start = corner;
    leg.dir = (i % 2 == 0) ? Eigen::Vector2d(1.0, 0.0) : Eigen::Vector2d(0.0, 1.0);
    leg.left = Eigen::Vector2d(-leg.dir.y(), leg.dir.x());
    leg.length = lengths[i];
    leg.turn_in = i == 0 ? 0 : ((i % 2 == 1) ? 1 : -1);
    leg.turn_out = i + 1 == lengths.size() ? 0 : ((i % 2 == 0) ? 1 : -1);
    legs.push_back(leg);
    corner += leg.dir * leg.length;
  }
  return legs;
}

// The walker's polyline at lateral offset `b` from the legs' axis, from
// `a_first` on the first leg to `a_last_margin` before the end of the last.
std::vector<Eigen::Vector2d> OffsetWaypoints(const std::vector<Leg>& legs, double b, double a_first,
                                             double a_last_margin) {
  std::vector<Eigen::Vector2d> points;
  points.push_back(legs.front().At(a_first, b));
  for (size_t i = 0; i + 1 < legs.size(); ++i) {
    const Eigen::Vector2d corner = legs[i].start + legs[i].dir * legs[i].length;
    points.push_back(corner + b * (legs[i].left + legs[i + 1].left));
  }
  points.push_back(legs.back().At(legs.back().length - a_last_margin, b));
  return points;
}

void AddFlight(WalkRoute* route, const Eigen::Vector2d& foot, int steps, double rise, double run) {
  StairFlight flight;
  flight.s_begin = route->path.ArcLengthOf(foot) - 0.5 * run;
  flight.s_end = flight.s_begin + steps * run;
  flight.steps = steps;
  flight.rise_m = rise;
  flight.run_m = run;
  route->flights.push_back(flight);
}

void SortFlights(WalkRoute* route) {
  std::sort(route->flights.begin(), route->flights.end(),
            [](const StairFlight& a, const StairFlight& b) { return a.s_begin < b.s_begin; });
}

constexpr double kRise = 0.17;
constexpr double kRun = 0.28;

// Street cross-section (lateral b, metres from the road's axis).
constexpr double kRoadHalf = 3.5;
constexpr double kBuildingLine = 7.0;
constexpr double kWalkerB = 5.0;
constexpr double kDepth = 8.0;

// An interval [a0, a1] along a leg; empty by default.
struct Span {
  double a0 = -1e9, a1 = -1e9;
  bool Contains(double a) const { return a > a0 && a < a1; }
};

// The parts of a street along one leg, in the order BuildStreetWorld adds
// them; every part draws from the one world generator, in that order.
class StreetBuilder {
 public:
  StreetBuilder(World* world, Rng* rng, MaterialKit* kit)
      : asphalt(kit->Get(TextureKind::kAsphalt)),
        slabs(kit->Get(TextureKind::kConcreteSlabs)),
        concrete(kit->Get(TextureKind::kConcrete, 0, 0.9)),
        metal(kit->Get(TextureKind::kMetal, 0, 0.8)),
        wood(kit->Get(TextureKind::kWood)),
        brick(kit->Get(TextureKind::kBrickWall)),
        world_(*world),
        scene_(world->scene),
        rng_(*rng),
        kit_(*kit) {}

  // The street's materials, created in this order.
  const int asphalt, slabs, concrete, metal, wood, brick;

  // A terrace of stairs up, a platform and stairs down on the walker's side
  // of leg `li`; returns the stretch of the leg furniture keeps clear of.
  Span AddTerrace(const Leg& leg, size_t li);
  // Sidewalk and curb between the corners.
  void AddSidewalk(const Leg& leg, int side);
  // Buildings along the side, closing the outer corners, with posters and
  // arcades on the walker's side.
  void AddBuildings(const Leg& leg, int side, const Span& terrace);
  // Street lamps, crates, benches and bollards between the corners.
  void AddFurniture(const Leg& leg, int side, const Span& terrace);
  // Parked cars in the lane by this curb.
  void AddParkedCars(const Leg& leg, int side);

 private:
  void AddPostersAndArcade(const Leg& leg, double a, double width, double line,
                           const Span& terrace);
  void AddFurniturePiece(const Leg& leg, int side, double fa);
  // The corner-free stretch of a side where furniture stands.
  static std::pair<double, double> FurnitureRange(const Leg& leg) {
    return {leg.turn_in != 0 ? kBuildingLine + 3.0 : 3.0,
            leg.turn_out != 0 ? leg.length - kBuildingLine - 3.0 : leg.length - 3.0};
  }

  World& world_;
  Scene& scene_;
  Rng& rng_;
  MaterialKit& kit_;
};

Span StreetBuilder::AddTerrace(const Leg& leg, size_t li) {
  // The first terrace comes early so that short videos include stairs.
  Span terrace;
  terrace.a0 = li == 0 ? rng_.Uniform(18.0, 26.0) : rng_.Uniform(14.0, leg.length - 30.0);
  const int steps = 10;
  const double platform = 6.0;
  const double top = steps * kRise;
  const double a_up = terrace.a0, a_platform = a_up + steps * kRun;
  const double a_down = a_platform + platform;
  terrace.a1 = a_down + (steps - 1) * kRun;
  for (int k = 0; k < steps; ++k) {
    const double a = a_up + k * kRun, z = (k + 1) * kRise;
    leg.AddBox(&scene_, a, a + kRun, 3.65, 6.35, 0.0, z, concrete, concrete);
    leg.AddBox(&scene_, a, a + kRun, 3.5, 3.65, 0.0, z + 0.9, brick, concrete);
    leg.AddBox(&scene_, a, a + kRun, 6.35, 6.5, 0.0, z + 0.9, brick, concrete);
  }
  leg.AddBox(&scene_, a_platform, a_down, 3.65, 6.35, 0.0, top, brick, slabs);
  leg.AddBox(&scene_, a_platform, a_down, 3.5, 3.65, 0.0, top + 0.9, brick, concrete);
  leg.AddBox(&scene_, a_platform, a_down, 6.35, 6.5, 0.0, top + 0.9, brick, concrete);
  for (int k = 0; k + 1 < steps; ++k) {
    const double a = a_down + k * kRun, z = (steps - 1 - k) * kRise;
    leg.AddBox(&scene_, a, a + kRun, 3.65, 6.35, 0.0, z, concrete, concrete);
    leg.AddBox(&scene_, a, a + kRun, 3.5, 3.65, 0.0, z + 0.9, brick, concrete);
    leg.AddBox(&scene_, a, a + kRun, 6.35, 6.5, 0.0, z + 0.9, brick, concrete);
  }
  AddFlight(&world_.route, leg.At(a_up, kWalkerB), steps, kRise, kRun);
  AddFlight(&world_.route, leg.At(a_down, kWalkerB), steps, -kRise, kRun);
  terrace.a0 -= 3.0;
  terrace.a1 += 3.0;
  return terrace;
}

void StreetBuilder::AddSidewalk(const Leg& leg, int side) {
  const auto [sw0, sw1] = leg.SideRange(side, kBuildingLine, 0.0, 10.0);
  const double curb0 = leg.turn_in != 0 ? kBuildingLine : -10.0;
  const double curb1 = leg.turn_out != 0 ? leg.length - kBuildingLine : leg.length + 10.0;
  scene_.AddQuad(leg.At3(sw0, side * kRoadHalf, 0.01), leg.Dir3() * (sw1 - sw0),
                 leg.Left3() * side * (kBuildingLine + 1.5 - kRoadHalf), slabs);
  leg.AddBox(&scene_, curb0, curb1, side * (kRoadHalf - 0.15), side * kRoadHalf, 0.0, 0.12,
             concrete, concrete);
}

void StreetBuilder::AddBuildings(const Leg& leg, int side, const Span& terrace) {
  const TextureKind facade_kinds[] = {TextureKind::kFacadeBrick, TextureKind::kFacadePlaster,
                                      TextureKind::kFacadePanels};
  const auto [b_begin, b_end] = leg.SideRange(side, kBuildingLine, kDepth, 15.0);
  double a = b_begin;
  while (a < b_end - 0.5) {
    double width = std::min(rng_.Uniform(8.0, 20.0), b_end - a);
    if (b_end - a - width < 4.0) width = b_end - a;
    const bool at_corner = a < 10.0 || a + width > leg.length - 10.0;
    const double setback = at_corner ? 0.0 : 0.4 * rng_.UniformInt(0, 3);
    const double height = rng_.Uniform(7.0, 20.0);
    const TextureKind kind = facade_kinds[rng_.UniformInt(0, 2)];
    const int facade = kit_.Get(kind, rng_.UniformInt(0, 1), rng_.Uniform(0.85, 1.1));
    const double line = kBuildingLine + setback;
    leg.AddBox(&scene_, a, a + width, side * line, side * (line + kDepth), 0.0, height, facade,
               concrete);
    if (side == 1 && !at_corner) AddPostersAndArcade(leg, a, width, line, terrace);
    a += width;
    if (rng_.Bernoulli(0.15) && a < b_end - 10.0 && a > 10.0) a += rng_.Uniform(1.5, 3.0);  // alley
  }
}

void StreetBuilder::AddPostersAndArcade(const Leg& leg, double a, double width, double line,
                                        const Span& terrace) {
  // Posters and signs at eye level on the walker's side.
  for (double pa = a + rng_.Uniform(0.5, 3.0); pa < a + width - 1.5; pa += rng_.Uniform(3.0, 7.0)) {
    if (terrace.Contains(pa)) continue;
    const int poster = kit_.Get(TextureKind::kPoster, rng_.UniformInt(0, 5), 1.0, false);
    leg.AddWallQuad(&scene_, pa, 1.024, line - 0.02, rng_.Uniform(0.6, 1.4), 1.024, poster);
  }
  // An arcade of pillars in front of some buildings.
  if (rng_.Bernoulli(0.3) && width > 8.0) {
    for (double pa = a + 1.5; pa < a + width - 1.0; pa += 4.0) {
      if (terrace.Contains(pa)) continue;
      const Eigen::Vector2d c = leg.At(pa, line - 0.35);
      scene_.AddCylinder(Eigen::Vector3d(c.x(), c.y(), 0.0), 0.22, 4.0, concrete, concrete);
    }
  }
}

void StreetBuilder::AddFurniture(const Leg& leg, int side, const Span& terrace) {
  const auto [f0, f1] = FurnitureRange(leg);
  for (double fa = f0 + rng_.Uniform(0.0, 6.0); fa < f1; fa += rng_.Uniform(15.0, 25.0)) {
    if (side == 1 && terrace.Contains(fa)) continue;
    const Eigen::Vector2d c = leg.At(fa, side * (kRoadHalf + 0.3));
    scene_.AddCylinder(Eigen::Vector3d(c.x(), c.y(), 0.0), 0.07, 4.5, metal, metal);
    leg.AddBox(&scene_, fa - 0.3, fa + 0.3, side * (kRoadHalf + 0.2), side * (kRoadHalf + 0.6), 4.4,
               4.6, metal, metal);
  }
  for (double fa = f0 + rng_.Uniform(2.0, 8.0); fa < f1 - 1.0; fa += rng_.Uniform(5.0, 14.0)) {
    if (side == 1 && terrace.Contains(fa)) continue;
    AddFurniturePiece(leg, side, fa);
  }
}

void StreetBuilder::AddFurniturePiece(const Leg& leg, int side, double fa) {
  const double pick = rng_.Uniform();
  if (pick < 0.45) {
    // Crates and bins by the building line.
    const double half = rng_.Uniform(0.25, 0.4), height = rng_.Uniform(0.5, 1.2);
    const double yaw = rng_.Uniform(-0.5, 0.5);
    const Eigen::Vector2d c = leg.At(fa, side * (kBuildingLine - 0.6));
    scene_.AddBox(Eigen::Vector3d(c.x(), c.y(), 0.5 * height),
                  Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                  Eigen::Vector3d(half, half, 0.5 * height), rng_.Bernoulli(0.5) ? wood : metal,
                  wood);
  } else if (pick < 0.7) {
    // A bench by the curb.
    leg.AddBox(&scene_, fa, fa + 1.6, side * (kRoadHalf + 0.25), side * (kRoadHalf + 0.7), 0.0,
               0.45, wood, wood);
  } else {
    const Eigen::Vector2d c = leg.At(fa, side * (kRoadHalf + 0.3));
    scene_.AddCylinder(Eigen::Vector3d(c.x(), c.y(), 0.0), 0.1, 0.9, metal, metal);
  }
}

void StreetBuilder::AddParkedCars(const Leg& leg, int side) {
  const auto [f0, f1] = FurnitureRange(leg);
  for (double fa = f0 + rng_.Uniform(0.0, 10.0); fa < f1 - 4.5; fa += rng_.Uniform(6.0, 25.0)) {
    const int car = kit_.Get(TextureKind::kCar, rng_.UniformInt(0, 2), 1.0, false);
    leg.AddBox(&scene_, fa, fa + 4.0, side * (kRoadHalf - 2.1), side * (kRoadHalf - 0.3), 0.0, 1.45,
               car, metal);
  }
}

}  // namespace

Status WorldOptions::Validate() const {
  if (texture_size < 64 || texture_size > 4096 || (texture_size & (texture_size - 1)) != 0) {
    return InvalidArgumentError("texture_size must be a power of two in [64, 4096]");
  }
  if (!(min_route_length_m > 0.0) || min_route_length_m > 20000.0) {
    return InvalidArgumentError("min_route_length_m must be in (0, 20000] m");
  }
  return Status::Ok();
}

World BuildStreetWorld(const WorldOptions& options) {
  World world;
  world.name = options.terraces ? "city" : "street";
  Scene& scene = world.scene;
  Rng rng(HashCombine(options.seed, 0x57EE7ULL));
  MaterialKit kit(&scene, options.seed, options.texture_size);
  scene.sky.seed = options.seed;
  scene.sky.sun_direction =
      Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), 1.1).normalized();
  scene.lighting.direction_to_light = scene.sky.sun_direction;
  scene.lighting.ambient = 0.5;
  scene.lighting.diffuse = 0.5;

  StreetBuilder street(&world, &rng, &kit);
  scene.AddPlane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                 street.asphalt);

  std::vector<double> lengths;
  double total = 0.0;
  while (total < options.min_route_length_m + 20.0) {
    lengths.push_back(rng.Uniform(lengths.empty() && options.terraces ? 55.0 : 40.0, 90.0));
    total += lengths.back() - 5.0;
  }
  const std::vector<Leg> legs = ZigZagLegs(lengths);
  world.route.path = Path2d(OffsetWaypoints(legs, kWalkerB, 3.0, 8.0), 3.0);

  for (size_t li = 0; li < legs.size(); ++li) {
    const Leg& leg = legs[li];
    // Terrace first: furniture keeps clear of it.
    Span terrace;
    if (options.terraces && li % 2 == 0 && leg.length > 50.0) terrace = street.AddTerrace(leg, li);
    for (const int side : {1, -1}) {
      street.AddSidewalk(leg, side);
      street.AddBuildings(leg, side, terrace);
      street.AddFurniture(leg, side, terrace);
      street.AddParkedCars(leg, side);
    }
  }
  SortFlights(&world.route);
  scene.Build();
  return world;
}

World BuildCorridorWorld(const WorldOptions& options) {
  World world;
  world.name = "corridor";
  Scene& scene = world.scene;
  Rng rng(HashCombine(options.seed, 0xC0AA1ULL));
  MaterialKit kit(&scene, options.seed, options.texture_size);
  scene.lighting.direction_to_light = Eigen::Vector3d(0.35, 0.25, 0.9).normalized();
  scene.lighting.ambient = 0.68;
  scene.lighting.diffuse = 0.32;
  constexpr double kHalf = 1.2, kWall = 0.15, kHeight = 2.7;

  const int floor = kit.Get(TextureKind::kFloorTiles);
  const int ceiling = kit.Get(TextureKind::kCeilingTiles);
  const int light_panel = kit.Get(TextureKind::kCeilingTiles, 0, 1.3);
  const int wood = kit.Get(TextureKind::kWood, 0, 0.8);
  const int metal = kit.Get(TextureKind::kMetal, 0, 1.1);
  scene.AddPlane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                 floor);
  scene.AddPlane(Eigen::Vector3d(0, 0, kHeight), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                 ceiling);

  std::vector<double> lengths;
  double total = 0.0;
  while (total < options.min_route_length_m + 4.0) {
    lengths.push_back(rng.Uniform(10.0, 22.0));
    total += lengths.back() - 1.0;
  }
  const std::vector<Leg> legs = ZigZagLegs(lengths);
  world.route.path = Path2d(OffsetWaypoints(legs, 0.0, 0.3, 1.0), 0.8);

  for (const Leg& leg : legs) {
    for (const int side : {1, -1}) {
      const int plaster =
          kit.Get(TextureKind::kPlaster, rng.UniformInt(0, 1), rng.Uniform(0.9, 1.1));
      const auto [a0, a1] = leg.SideRange(side, kHalf, kWall, 1.5 + kWall);
      leg.AddBox(&scene, a0, a1, side * kHalf, side * (kHalf + kWall), 0.0, kHeight, plaster,
                 plaster);
      leg.AddBox(&scene, a0, a1, side * (kHalf - 0.015), side * kHalf, 0.0, 0.1, wood, wood);
      const double d0 = leg.turn_in == side ? kHalf + 0.8 : 0.8;
      const double d1 = leg.turn_out == side ? leg.length - kHalf - 1.5 : leg.length - 1.5;
      for (double a = d0 + rng.Uniform(0.0, 2.0); a < d1; a += rng.Uniform(2.5, 6.0)) {
        const double pick = rng.Uniform();
        if (pick < 0.45) {
          const int door =
              kit.Get(TextureKind::kDoor, rng.UniformInt(0, 2), rng.Uniform(0.8, 1.1), false);
          leg.AddWallQuad(&scene, a, 1.0, side * (kHalf - 0.02), 0.0, 2.05, door);
        } else if (pick < 0.8) {
          const int poster = kit.Get(TextureKind::kPoster, rng.UniformInt(0, 5), 1.0, false);
          leg.AddWallQuad(&scene, a, 0.7, side * (kHalf - 0.02), 1.0, 1.0, poster);
        } else {
          const double len = rng.Uniform(0.5, 1.2), height = rng.Uniform(0.7, 1.9);
          leg.AddBox(&scene, a, a + len, side * (kHalf - 0.45), side * kHalf, 0.0, height,
                     rng.Bernoulli(0.5) ? wood : metal, wood);
        }
      }
    }
    for (const bool at_start : {true, false}) {
      if ((at_start ? leg.turn_in : leg.turn_out) != 0) continue;
      const double a = at_start ? -1.5 - kWall : leg.length + 1.5;
      const int plaster = kit.Get(TextureKind::kPlaster, 1);
      leg.AddBox(&scene, a, a + kWall, -kHalf - kWall, kHalf + kWall, 0.0, kHeight, plaster,
                 plaster);
    }
    for (double a = 1.5; a < leg.length - 1.0; a += 3.0) {
      scene.AddQuad(leg.At3(a, -0.3, kHeight - 0.01), leg.Dir3() * 1.2, leg.Left3() * 0.6,
                    light_panel);
    }
  }
  scene.Build();
  return world;
}

World BuildRoomWorld(const WorldOptions& options) {
  World world;
  world.name = "room";
  Scene& scene = world.scene;
  Rng rng(HashCombine(options.seed, 0x400DULL));
  MaterialKit kit(&scene, options.seed, options.texture_size);
  scene.lighting.direction_to_light = Eigen::Vector3d(-0.3, 0.4, 0.87).normalized();
  scene.lighting.ambient = 0.65;
  scene.lighting.diffuse = 0.35;
  constexpr double kX = 14.0, kY = 9.0, kHeight = 3.2;

  const int floor = kit.Get(TextureKind::kWood);
  const int ceiling = kit.Get(TextureKind::kCeilingTiles);
  const int wood = kit.Get(TextureKind::kWood, 1, 0.75);
  const int concrete = kit.Get(TextureKind::kConcrete);
  const int metal = kit.Get(TextureKind::kMetal);
  scene.AddPlane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                 floor);
  scene.AddPlane(Eigen::Vector3d(0, 0, kHeight), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                 ceiling);
  const int walls[4] = {kit.Get(TextureKind::kPlaster, 0), kit.Get(TextureKind::kBrickWall, 0, 1.1),
                        kit.Get(TextureKind::kPlaster, 1, 0.95),
                        kit.Get(TextureKind::kPlaster, 0, 1.05)};
  scene.AddAxisBox({-0.2, -0.2, 0}, {kX + 0.2, 0.0, kHeight}, walls[0], walls[0]);
  scene.AddAxisBox({-0.2, kY, 0}, {kX + 0.2, kY + 0.2, kHeight}, walls[1], walls[1]);
  scene.AddAxisBox({-0.2, 0, 0}, {0.0, kY, kHeight}, walls[2], walls[2]);
  scene.AddAxisBox({kX, 0, 0}, {kX + 0.2, kY, kHeight}, walls[3], walls[3]);
  // Cabinets and shelves along the long walls, posters and doors above and between.
  for (const double y_wall : {0.0, kY}) {
    const double sign = y_wall == 0.0 ? 1.0 : -1.0;
    for (double x = 0.6; x < kX - 1.5; x += rng.Uniform(1.8, 3.2)) {
      const double pick = rng.Uniform();
      const double y_face = y_wall + sign * 0.01;
      if (pick < 0.4) {
        const double len = rng.Uniform(0.8, 1.6), height = rng.Uniform(0.9, 2.0);
        const double y0 = std::min(y_wall, y_wall + sign * 0.5),
                     y1 = std::max(y_wall, y_wall + sign * 0.5);
        scene.AddAxisBox({x, y0, 0}, {x + len, y1, height}, rng.Bernoulli(0.6) ? wood : metal,
                         wood);
      } else if (pick < 0.7) {
        const int poster = kit.Get(TextureKind::kPoster, rng.UniformInt(0, 5), 1.0, false);
        scene.AddQuad({x, y_face, 1.1}, {1.024, 0, 0}, {0, 0, 1.024}, poster);
      } else {
        const int door = kit.Get(TextureKind::kDoor, rng.UniformInt(0, 1), 1.0, false);
        scene.AddQuad({x, y_face, 0}, {1.0, 0, 0}, {0, 0, 2.05}, door);
      }
    }
  }
  for (const double x_wall : {0.0, kX}) {
    const double sign = x_wall == 0.0 ? 1.0 : -1.0;
    for (double y = 1.0; y < kY - 1.5; y += rng.Uniform(1.6, 2.6)) {
      if (rng.Bernoulli(0.5)) {
        const int poster = kit.Get(TextureKind::kPoster, rng.UniformInt(0, 5), 1.0, false);
        scene.AddQuad({x_wall + sign * 0.01, y, 1.0}, {0, 1.024, 0}, {0, 0, 1.024}, poster);
      } else {
        // A low table by the wall.
        const double x0 = std::min(x_wall, x_wall + sign * 0.9),
                     x1 = std::max(x_wall, x_wall + sign * 0.9);
        scene.AddAxisBox({x0, y, 0}, {x1, y + 1.2, 0.75}, wood, wood);
      }
    }
  }
  for (const double y : {3.15, 5.85}) {
    for (const double x : {4.5, 8.0})
      scene.AddCylinder({x, y, 0}, 0.25, kHeight, concrete, concrete);
  }
  // The serpentine, then as long as the route is too short, a loop at its
  // end (clear of the pillars and the tables by the short walls) onto the
  // serpentine walked back, and so on: a walker pacing the hall. The first
  // 33.5 m are the same for every length.
  constexpr double kCornerRadius = 0.8;
  const std::vector<Eigen::Vector2d> forward = {{2.0, 1.8}, {12.0, 1.8}, {12.0, 4.5},
                                                {2.0, 4.5}, {2.0, 7.2},  {12.0, 7.2}};
  const std::vector<Eigen::Vector2d> east_loop = {
      {12.5, 7.2}, {12.5, 5.4}, {10.5, 5.4}, {10.5, 7.2}};
  const std::vector<Eigen::Vector2d> backward = {{2.0, 7.2}, {2.0, 4.5}, {12.0, 4.5}, {12.0, 1.8}};
  const std::vector<Eigen::Vector2d> west_loop = {{1.5, 1.8}, {1.5, 3.6}, {3.5, 3.6}, {3.5, 1.8}};
  std::vector<Eigen::Vector2d> waypoints = forward;
  world.route.path = Path2d(waypoints, kCornerRadius);
  for (bool east = true; world.route.path.length() < options.min_route_length_m; east = !east) {
    const auto& loop = east ? east_loop : west_loop;
    if (east) waypoints.pop_back();  // (12, 7.2), on the way to the loop's first corner
    waypoints.insert(waypoints.end(), loop.begin(), loop.end());
    if (east) {
      waypoints.insert(waypoints.end(), backward.begin(), backward.end());
    } else {
      waypoints.insert(waypoints.end(), forward.begin() + 1, forward.end());
    }
    world.route.path = Path2d(waypoints, kCornerRadius);
  }
  scene.Build();
  return world;
}

World BuildStaircaseWorld(const WorldOptions& options) {
  World world;
  world.name = "staircase";
  Scene& scene = world.scene;
  Rng rng(HashCombine(options.seed, 0x57A1DULL));
  MaterialKit kit(&scene, options.seed, options.texture_size);
  scene.lighting.direction_to_light = Eigen::Vector3d(0.3, -0.35, 0.88).normalized();
  scene.lighting.ambient = 0.65;
  scene.lighting.diffuse = 0.35;
  constexpr int kSteps = 14;
  constexpr double kHalf = 1.3;
  const double top = kSteps * kRise, x_top = kSteps * kRun;
  const double ceiling_z = top + 3.0;

  const int floor = kit.Get(TextureKind::kFloorTiles);
  const int concrete = kit.Get(TextureKind::kConcrete);
  const int ceiling = kit.Get(TextureKind::kCeilingTiles);
  const int metal = kit.Get(TextureKind::kMetal, 0, 1.2);
  const int wall_left = kit.Get(TextureKind::kPlaster, 0);
  const int wall_right = kit.Get(TextureKind::kBrickWall, 0);
  scene.AddPlane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                 floor);
  scene.AddPlane(Eigen::Vector3d(0, 0, ceiling_z), Eigen::Vector3d::UnitX(),
                 Eigen::Vector3d::UnitY(), ceiling);
  scene.AddAxisBox({-8.0, kHalf, 0}, {15.0, kHalf + 0.2, ceiling_z}, wall_left, wall_left);
  scene.AddAxisBox({-8.0, -kHalf - 0.2, 0}, {15.0, -kHalf, ceiling_z}, wall_right, wall_right);
  scene.AddAxisBox({-8.2, -kHalf, 0}, {-8.0, kHalf, ceiling_z}, wall_left, wall_left);
  scene.AddAxisBox({15.0, -kHalf, 0}, {15.2, kHalf, ceiling_z}, wall_left, wall_left);
  for (int k = 0; k < kSteps; ++k) {
    scene.AddAxisBox({k * kRun, -kHalf, 0}, {(k + 1) * kRun, kHalf, (k + 1) * kRise}, concrete,
                     concrete);
  }
  scene.AddAxisBox({x_top, -kHalf, 0}, {15.0, kHalf, top}, concrete, floor);
  // Handrails along the flight, following its slope.
  const double slope = std::atan2(kRise, kRun);
  const double rail_length = std::hypot(x_top, top);
  for (const double y : {kHalf - 0.12, -kHalf + 0.12}) {
    scene.AddBox({0.5 * x_top, y, 0.5 * top + 0.95},
                 Eigen::AngleAxisd(-slope, Eigen::Vector3d::UnitY()).toRotationMatrix(),
                 {0.5 * rail_length, 0.03, 0.03}, metal, metal);
  }
  // Doors and posters on both levels.
  for (const auto& [x0, x1, z] :
       {std::tuple{-7.5, -0.5, 0.0}, std::tuple{x_top + 0.5, 14.0, top}}) {
    for (double x = x0; x < x1 - 1.0; x += rng.Uniform(1.5, 3.0)) {
      const double y = rng.Bernoulli(0.5) ? kHalf - 0.01 : -kHalf + 0.01;
      if (rng.Bernoulli(0.5)) {
        const int door = kit.Get(TextureKind::kDoor, rng.UniformInt(0, 1), 1.0, false);
        scene.AddQuad({x, y, z}, {1.0, 0, 0}, {0, 0, 2.05}, door);
      } else {
        const int poster = kit.Get(TextureKind::kPoster, rng.UniformInt(0, 5), 1.0, false);
        scene.AddQuad({x, y, z + 1.0}, {1.024, 0, 0}, {0, 0, 1.024}, poster);
      }
    }
  }
  world.route.path = Path2d({{-6.0, 0.0}, {13.5, 0.0}}, 0.5);
  AddFlight(&world.route, Eigen::Vector2d(0.0, 0.0), kSteps, kRise, kRun);
  scene.Build();
  return world;
}

}  // namespace ego::synth
