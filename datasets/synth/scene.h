#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "datasets/synth/texture.h"

namespace ego::synth {

// World frame of the synthetic worlds: x and y horizontal, z up (metres);
// gravity is -z and the ground is z = 0 unless a stair flight raises it.
// Cameras use the OpenCV frame (x right, y down, z forward).

struct Ray {
  Eigen::Vector3d origin_in_world;
  Eigen::Vector3d direction_in_world;  // unit length
};

struct Hit {
  double distance = 0.0;  // along the unit ray direction (metres)
  Eigen::Vector3d normal_in_world = Eigen::Vector3d::UnitZ();  // unit, facing the ray origin
  Eigen::Vector2d uv_m = Eigen::Vector2d::Zero();              // surface coordinates (metres)
  int material = -1;
  int primitive = -1;
};

// How a primitive's surface looks: a texture, a brightness factor (so one
// texture can serve many surfaces without looking identical) and an offset of
// the surface coordinates (so neighbouring walls do not repeat in phase).
struct Material {
  int texture = 0;
  float gain = 1.0f;
  Eigen::Vector2d uv_offset_m = Eigen::Vector2d::Zero();
};

// Lambertian lighting: radiance = albedo * gain * (ambient + diffuse * max(0, n.l)).
// View-independent on purpose, so a surface point has the same intensity in
// every frame (brightness constancy, the assumption of direct methods).
struct Lighting {
  Eigen::Vector3d direction_to_light = Eigen::Vector3d(0.3, 0.2, 0.93).normalized();
  double ambient = 0.55;
  double diffuse = 0.45;
};

// The far backdrop: brighter at the horizon, darker at the zenith, a soft
// glow around the sun and faint large clouds. Direction only (infinitely far),
// and only low frequencies, like a real sky that trackers cannot lock onto.
struct Sky {
  double horizon = 0.9;          // radiance at the horizon, [0, 1]
  double zenith = 0.62;          // radiance straight up, [0, 1]
  double cloud_contrast = 0.05;  // amplitude of the cloud modulation
  double sun_glow = 0.06;        // added radiance towards the sun
  Eigen::Vector3d sun_direction = Eigen::Vector3d(0.4, 0.6, 0.7).normalized();
  uint64_t seed = 1;

  double Radiance(const Eigen::Vector3d& direction_in_world) const;
};

namespace internal {

struct Primitive {
  enum class Kind : uint8_t { kPlane, kQuad, kBox, kCylinder };
  Kind kind = Kind::kQuad;
  // Plane, quad: a corner; box: the centre; cylinder: the centre of its base.
  Eigen::Vector3d origin_in_world = Eigen::Vector3d::Zero();
  // Rows are the local unit axes in world coordinates (quad: u, v, normal).
  Eigen::Matrix3d local_from_world = Eigen::Matrix3d::Identity();
  // Quad: edge lengths (u, v, -); box: half extents; cylinder: (radius, height, -).
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();
  int material = 0;
  int cap_material = 0;       // box: top and bottom faces; cylinder: the top disc
  bool axis_aligned = false;  // box: local axes are the world's (skips two rotations)
};

}  // namespace internal

// Analytic primitives (planes, quads, boxes, vertical cylinders) with
// textures. Add everything, call Build(), then Intersect() from any number of
// threads.
//
// Acceleration: the worlds are 2.5D (everything stands on the ground, the
// camera walks among it), so the finite primitives are binned into a uniform
// grid over the ground plane (x, y) and a ray walks the cells under its
// ground projection in order (a 2D DDA, Amanatides & Woo 1987), skipping the
// primitives whose height range it misses over a cell, and stopping at the
// first cell that ends beyond the nearest hit so far. Infinite planes
// (ground, ceiling) are intersected analytically first, which bounds the walk
// of every ray that looks down (or up, indoors). A bounding volume hierarchy
// does badly here: the camera is inside the boxes of most of its nodes
// (long sidewalks, building rows), so a ray visited ~20 nodes per primitive
// test.
class Scene {
 public:
  int AddTexture(Texture texture);
  int AddMaterial(const Material& material);

  // An infinite plane through `point` spanned by the orthonormal `u_axis`,
  // `v_axis` (surface coordinates along them); tested before the BVH.
  int AddPlane(const Eigen::Vector3d& point, const Eigen::Vector3d& u_axis,
               const Eigen::Vector3d& v_axis, int material);
  // A rectangle from `corner` along the orthogonal edges `u_edge`, `v_edge`.
  int AddQuad(const Eigen::Vector3d& corner, const Eigen::Vector3d& u_edge,
              const Eigen::Vector3d& v_edge, int material);
  // An oriented box; `world_from_box` rotates box axes into the world. Its
  // vertical faces are textured with (horizontal, box-z) coordinates from a
  // corner, its top and bottom with `cap_material`.
  int AddBox(const Eigen::Vector3d& center_in_world, const Eigen::Matrix3d& world_from_box,
             const Eigen::Vector3d& half_extents, int side_material, int cap_material);
  int AddAxisBox(const Eigen::Vector3d& min_corner, const Eigen::Vector3d& max_corner,
                 int side_material, int cap_material);
  // A vertical cylinder standing on `base_center` (pillars, lampposts).
  int AddCylinder(const Eigen::Vector3d& base_center, double radius, double height,
                  int side_material, int cap_material);

  // Builds the hierarchy; must be called after the last Add and before Intersect.
  void Build();

  // The nearest hit closer than `max_distance` (metres), or false.
  bool Intersect(const Ray& ray, double max_distance, Hit* hit) const;
  // The same by testing every primitive: the reference for tests of the grid.
  bool IntersectAllPrimitives(const Ray& ray, double max_distance, Hit* hit) const;

  const Texture& texture(int index) const { return textures_[static_cast<size_t>(index)]; }
  const Material& material(int index) const { return materials_[static_cast<size_t>(index)]; }
  int num_primitives() const { return static_cast<int>(primitives_.size()); }
  int num_textures() const { return static_cast<int>(textures_.size()); }

  Lighting lighting;
  Sky sky;

 private:
  // A ray with what every primitive test needs: 1 / direction per axis (inf
  // for a zero component) and whether no component is (near) zero, which
  // lets axis-aligned boxes skip the per-axis special cases.
  struct RayData {
    Eigen::Vector3d origin;
    Eigen::Vector3d direction;
    Eigen::Vector3d inv_direction;
    bool regular = false;
  };
  static RayData MakeRayData(const Ray& ray);
  bool IntersectPrimitive(const internal::Primitive& primitive, const RayData& ray,
                          double max_distance, Hit* hit) const;
  // IntersectPrimitive by kind. A quad is a plane bounded to its extent;
  // axis-aligned boxes hit by a ray with no zero direction component take
  // the branch-free slab test.
  static bool IntersectPlane(const internal::Primitive& p, const RayData& ray, double max_distance,
                             Hit* hit);
  static bool IntersectAxisAlignedBox(const internal::Primitive& p, const RayData& ray,
                                      double max_distance, Hit* hit);
  static bool IntersectBox(const internal::Primitive& p, const RayData& ray, double max_distance,
                           Hit* hit);
  static bool IntersectCylinder(const internal::Primitive& p, const RayData& ray,
                                double max_distance, Hit* hit);
  // One cell of the ground grid: the primitives whose (x, y) bounds overlap
  // it, and the highest top among them, so a ray passing above skips them.
  struct GridCell {
    int first = 0;  // into grid_entries_
    int count = 0;
    double top_z = -std::numeric_limits<double>::infinity();
  };
  // A primitive of a cell with its height range (rounded outwards to float):
  // a ray whose height over the cell misses the range skips the test
  // (skirting, doors and lights in a corridor, curbs in a street).
  struct GridEntry {
    int primitive = 0;
    float z_min = 0.0f;
    float z_max = 0.0f;
  };
  const GridCell& cell(int ix, int iy) const {
    return grid_cells_[static_cast<size_t>(iy) * static_cast<size_t>(grid_nx_) +
                       static_cast<size_t>(ix)];
  }

  std::vector<Texture> textures_;
  std::vector<Material> materials_;
  std::vector<internal::Primitive> primitives_;
  std::vector<int> planes_;  // indices of infinite planes
  std::vector<GridCell> grid_cells_;
  std::vector<GridEntry> grid_entries_;                    // cell after cell
  Eigen::Vector2d grid_origin_ = Eigen::Vector2d::Zero();  // (x, y) of the grid's min corner
  double cell_size_m_ = 1.0;
  double inv_cell_size_ = 1.0;  // 1 / cell_size_m_
  int grid_nx_ = 0, grid_ny_ = 0;
  double grid_z_min_ = 0.0, grid_z_max_ = 0.0;  // z range of all finite primitives
  bool built_ = false;
};

// A smooth walking path on the ground: straight legs joined by circular arcs
// of a fixed radius, parametrised by arc length s (metres). The heading (the
// walking direction, radians from +x towards +y) is continuous and unwrapped.
class Path2d {
 public:
  Path2d() = default;
  // At least two waypoints; legs must be long enough for the corner arcs.
  Path2d(const std::vector<Eigen::Vector2d>& waypoints, double corner_radius_m);

  double length() const { return length_; }
  Eigen::Vector2d PositionAt(double s) const;  // s clamped to [0, length]
  double HeadingAt(double s) const;
  // Arc length of the path point nearest to `point`.
  double ArcLengthOf(const Eigen::Vector2d& point) const;
  const std::vector<Eigen::Vector2d>& waypoints() const { return waypoints_; }

 private:
  struct Element {
    Eigen::Vector2d start;
    double heading = 0.0;    // at the start
    double curvature = 0.0;  // 0 for a straight leg, signed 1/r for an arc
    double s_begin = 0.0;
    double length = 0.0;
  };
  const Element& ElementAt(double s) const;

  std::vector<Eigen::Vector2d> waypoints_;
  std::vector<Element> elements_;
  double length_ = 0.0;
};

// One flight of steps on the route. The walker's ground height ramps
// linearly over [s_begin, s_end], offset by half a run so that it equals the
// tread height at the middle of each tread.
struct StairFlight {
  double s_begin = 0.0;  // arc length where the ramp starts (metres)
  double s_end = 0.0;
  int steps = 0;
  double rise_m = 0.17;  // signed: negative for a flight going down
  double run_m = 0.28;
};

struct WalkRoute {
  Path2d path;
  std::vector<StairFlight> flights;  // in order of s
  double base_height_m = 0.0;        // ground height at s = 0

  double GroundHeightAt(double s) const;
  // The flight whose ramp contains s, or nullptr.
  const StairFlight* FlightAt(double s) const;
};

// A scene and where one can walk through it.
struct World {
  std::string name;
  Scene scene;
  WalkRoute route;
};

}  // namespace ego::synth
