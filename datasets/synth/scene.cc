#include "datasets/synth/scene.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>

#include "datasets/synth/random.h"

namespace ego::synth {
namespace {

using internal::Primitive;

constexpr double kEpsilon = 1e-9;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Smooth 3D value noise for the sky's clouds (low frequency only).
double ValueNoise3(const Eigen::Vector3d& p, uint64_t seed) {
  const Eigen::Vector3d f = p.array().floor();
  const Eigen::Vector3d t = p - f;
  const Eigen::Vector3d w = t.array() * t.array() * (3.0 - 2.0 * t.array());
  const int64_t ix = static_cast<int64_t>(f.x()), iy = static_cast<int64_t>(f.y()),
                iz = static_cast<int64_t>(f.z());
  auto value = [&](int64_t dx, int64_t dy, int64_t dz) {
    const uint64_t h = HashCombine(seed, static_cast<uint64_t>(ix + dx) * 73856093ULL ^
                                             static_cast<uint64_t>(iy + dy) * 19349663ULL ^
                                             static_cast<uint64_t>(iz + dz) * 83492791ULL);
    return HashToUnit(h) * 2.0 - 1.0;
  };
  double result = 0.0;
  for (int dz = 0; dz < 2; ++dz) {
    for (int dy = 0; dy < 2; ++dy) {
      for (int dx = 0; dx < 2; ++dx) {
        const double weight =
            (dx ? w.x() : 1.0 - w.x()) * (dy ? w.y() : 1.0 - w.y()) * (dz ? w.z() : 1.0 - w.z());
        result += weight * value(dx, dy, dz);
      }
    }
  }
  return result;
}

void PrimitiveBounds(const Primitive& p, Eigen::Vector3d* box_min, Eigen::Vector3d* box_max) {
  const Eigen::Matrix3d world_from_local = p.local_from_world.transpose();
  switch (p.kind) {
    case Primitive::Kind::kQuad: {
      const Eigen::Vector3d u = world_from_local.col(0) * p.extent.x();
      const Eigen::Vector3d v = world_from_local.col(1) * p.extent.y();
      *box_min = p.origin_in_world.cwiseMin(p.origin_in_world + u)
                     .cwiseMin(p.origin_in_world + v)
                     .cwiseMin(p.origin_in_world + u + v);
      *box_max = p.origin_in_world.cwiseMax(p.origin_in_world + u)
                     .cwiseMax(p.origin_in_world + v)
                     .cwiseMax(p.origin_in_world + u + v);
      break;
    }
    case Primitive::Kind::kBox: {
      const Eigen::Vector3d half = world_from_local.cwiseAbs() * p.extent;
      *box_min = p.origin_in_world - half;
      *box_max = p.origin_in_world + half;
      break;
    }
    case Primitive::Kind::kCylinder: {
      const double r = p.extent.x();
      *box_min = p.origin_in_world - Eigen::Vector3d(r, r, 0.0);
      *box_max = p.origin_in_world + Eigen::Vector3d(r, r, p.extent.y());
      break;
    }
    case Primitive::Kind::kPlane:
      *box_min = Eigen::Vector3d::Constant(-kInf);
      *box_max = Eigen::Vector3d::Constant(kInf);
      break;
  }
  // Pad flat bounds so that slab tests of axis-aligned quads stay robust.
  *box_min -= Eigen::Vector3d::Constant(1e-6);
  *box_max += Eigen::Vector3d::Constant(1e-6);
}

// Per-thread stamps "tested by ray r": a primitive that spans many grid
// cells (sidewalks, building rows) is intersected once per ray. A stamp is
// unique per ray of a thread, so one table serves every scene.
struct Mailbox {
  std::vector<uint64_t> stamps;
  uint64_t ray = 0;
};
thread_local Mailbox t_mailbox;

// Cell side of the ground grid (metres): street furniture is 0.1-2 m, rooms
// and streets 2-15 m across. Smaller cells test fewer primitives per cell but
// cost more steps per ray; 1-2 m measured best on the worlds.
constexpr double kCellSize = 1.5;
constexpr size_t kMaxCells = size_t{1} << 22;

// Margin of the height test of grid entries (metres): covers the rounding of
// the incrementally stepped cell boundaries.
constexpr double kHeightMargin = 1e-6;

// The nearest float not above (below) a double.
float FloatBelow(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity())
                                    : f;
}
float FloatAbove(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

}  // namespace

double Sky::Radiance(const Eigen::Vector3d& direction_in_world) const {
  const double elevation = direction_in_world.z();
  const double up = std::sqrt(std::max(elevation, 0.0));
  double radiance = horizon + (zenith - horizon) * up;
  if (elevation < 0.0) radiance = horizon * (1.0 + 0.15 * elevation);
  const double clouds = 0.65 * ValueNoise3(direction_in_world * 2.5, seed) +
                        0.35 * ValueNoise3(direction_in_world * 5.0, seed + 1);
  const double cloud_weight = std::clamp(elevation / 0.15, 0.0, 1.0);
  radiance += cloud_contrast * clouds * cloud_weight;
  radiance += sun_glow * std::pow(std::max(0.0, direction_in_world.dot(sun_direction)), 16.0);
  return std::clamp(radiance, 0.0, 1.0);
}

int Scene::AddTexture(Texture texture) {
  textures_.push_back(std::move(texture));
  return static_cast<int>(textures_.size()) - 1;
}

int Scene::AddMaterial(const Material& material) {
  assert(material.texture >= 0 && material.texture < num_textures());
  materials_.push_back(material);
  return static_cast<int>(materials_.size()) - 1;
}

int Scene::AddPlane(const Eigen::Vector3d& point, const Eigen::Vector3d& u_axis,
                    const Eigen::Vector3d& v_axis, int material) {
  Primitive p;
  p.kind = Primitive::Kind::kPlane;
  p.origin_in_world = point;
  p.local_from_world.row(0) = u_axis.normalized().transpose();
  p.local_from_world.row(1) = v_axis.normalized().transpose();
  p.local_from_world.row(2) = u_axis.cross(v_axis).normalized().transpose();
  p.material = material;
  primitives_.push_back(p);
  built_ = false;
  return static_cast<int>(primitives_.size()) - 1;
}

int Scene::AddQuad(const Eigen::Vector3d& corner, const Eigen::Vector3d& u_edge,
                   const Eigen::Vector3d& v_edge, int material) {
  Primitive p;
  p.kind = Primitive::Kind::kQuad;
  p.origin_in_world = corner;
  p.local_from_world.row(0) = u_edge.normalized().transpose();
  p.local_from_world.row(1) = v_edge.normalized().transpose();
  p.local_from_world.row(2) = u_edge.cross(v_edge).normalized().transpose();
  p.extent = Eigen::Vector3d(u_edge.norm(), v_edge.norm(), 0.0);
  p.material = material;
  primitives_.push_back(p);
  built_ = false;
  return static_cast<int>(primitives_.size()) - 1;
}

int Scene::AddBox(const Eigen::Vector3d& center_in_world, const Eigen::Matrix3d& world_from_box,
                  const Eigen::Vector3d& half_extents, int side_material, int cap_material) {
  Primitive p;
  p.kind = Primitive::Kind::kBox;
  p.origin_in_world = center_in_world;
  p.local_from_world = world_from_box.transpose();
  p.axis_aligned = world_from_box.isIdentity(0.0);
  p.extent = half_extents;
  p.material = side_material;
  p.cap_material = cap_material;
  primitives_.push_back(p);
  built_ = false;
  return static_cast<int>(primitives_.size()) - 1;
}

int Scene::AddAxisBox(const Eigen::Vector3d& min_corner, const Eigen::Vector3d& max_corner,
                      int side_material, int cap_material) {
  return AddBox(0.5 * (min_corner + max_corner), Eigen::Matrix3d::Identity(),
                0.5 * (max_corner - min_corner), side_material, cap_material);
}

int Scene::AddCylinder(const Eigen::Vector3d& base_center, double radius, double height,
                       int side_material, int cap_material) {
  Primitive p;
  p.kind = Primitive::Kind::kCylinder;
  p.origin_in_world = base_center;
  p.extent = Eigen::Vector3d(radius, height, 0.0);
  p.material = side_material;
  p.cap_material = cap_material;
  primitives_.push_back(p);
  built_ = false;
  return static_cast<int>(primitives_.size()) - 1;
}

void Scene::Build() {
  planes_.clear();
  grid_cells_.clear();
  grid_entries_.clear();
  grid_nx_ = grid_ny_ = 0;
  std::vector<int> finite;
  std::vector<Eigen::Vector3d> box_min(primitives_.size()), box_max(primitives_.size());
  Eigen::Vector3d all_min = Eigen::Vector3d::Constant(kInf), all_max = -all_min;
  for (int i = 0; i < num_primitives(); ++i) {
    const size_t k = static_cast<size_t>(i);
    if (primitives_[k].kind == Primitive::Kind::kPlane) {
      planes_.push_back(i);
      continue;
    }
    finite.push_back(i);
    PrimitiveBounds(primitives_[k], &box_min[k], &box_max[k]);
    all_min = all_min.cwiseMin(box_min[k]);
    all_max = all_max.cwiseMax(box_max[k]);
  }
  built_ = true;
  if (finite.empty()) return;
  grid_origin_ = all_min.head<2>();
  grid_z_min_ = all_min.z();
  grid_z_max_ = all_max.z();
  const Eigen::Vector2d extent = all_max.head<2>() - all_min.head<2>();
  cell_size_m_ = kCellSize;
  // Huge worlds get coarser cells rather than unbounded memory.
  while (std::ceil(extent.x() / cell_size_m_) * std::ceil(extent.y() / cell_size_m_) >
         static_cast<double>(kMaxCells)) {
    cell_size_m_ *= 2.0;
  }
  inv_cell_size_ = 1.0 / cell_size_m_;
  grid_nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_size_m_)));
  grid_ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_size_m_)));
  grid_cells_.assign(static_cast<size_t>(grid_nx_) * static_cast<size_t>(grid_ny_), GridCell());
  auto cell_range = [&](size_t k, int* x0, int* x1, int* y0, int* y1) {
    auto index = [&](double value, double origin, int n) {
      return std::clamp(static_cast<int>(std::floor((value - origin) / cell_size_m_)), 0, n - 1);
    };
    *x0 = index(box_min[k].x(), grid_origin_.x(), grid_nx_);
    *x1 = index(box_max[k].x(), grid_origin_.x(), grid_nx_);
    *y0 = index(box_min[k].y(), grid_origin_.y(), grid_ny_);
    *y1 = index(box_max[k].y(), grid_origin_.y(), grid_ny_);
  };
  // Two passes (count, then fill) keep each cell's primitives contiguous and
  // in index order, so the result does not depend on anything but the scene.
  for (const int i : finite) {
    int x0, x1, y0, y1;
    cell_range(static_cast<size_t>(i), &x0, &x1, &y0, &y1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        GridCell& c = grid_cells_[static_cast<size_t>(y) * grid_nx_ + x];
        ++c.count;
        c.top_z = std::max(c.top_z, box_max[static_cast<size_t>(i)].z());
      }
    }
  }
  int offset = 0;
  for (GridCell& c : grid_cells_) {
    c.first = offset;
    offset += c.count;
    c.count = 0;
  }
  grid_entries_.resize(static_cast<size_t>(offset));
  for (const int i : finite) {
    int x0, x1, y0, y1;
    cell_range(static_cast<size_t>(i), &x0, &x1, &y0, &y1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        GridCell& c = grid_cells_[static_cast<size_t>(y) * grid_nx_ + x];
        GridEntry& entry = grid_entries_[static_cast<size_t>(c.first + c.count++)];
        entry.primitive = i;
        entry.z_min = FloatBelow(box_min[static_cast<size_t>(i)].z());
        entry.z_max = FloatAbove(box_max[static_cast<size_t>(i)].z());
      }
    }
  }
}

Scene::RayData Scene::MakeRayData(const Ray& ray) {
  RayData data;
  data.origin = ray.origin_in_world;
  data.direction = ray.direction_in_world;
  data.inv_direction = ray.direction_in_world.cwiseInverse();
  data.regular = (ray.direction_in_world.array().abs() >= 1e-15).all();
  return data;
}

namespace {

// The texture coordinates on the face of a box across `axis`, from the hit
// point in box coordinates measured from the min corner.
Eigen::Vector2d BoxFaceUv(const Eigen::Vector3d& local, int axis) {
  if (axis == 0) return Eigen::Vector2d(local.y(), local.z());
  if (axis == 1) return Eigen::Vector2d(local.x(), local.z());
  return Eigen::Vector2d(local.x(), local.y());
}

}  // namespace

bool Scene::IntersectPlane(const Primitive& p, const RayData& ray, double max_distance, Hit* hit) {
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  const Eigen::Vector3d normal = p.local_from_world.row(2).transpose();
  const double denom = normal.dot(d);
  if (std::abs(denom) < 1e-12) return false;
  const double t = normal.dot(p.origin_in_world - o) / denom;
  if (t <= kEpsilon || t >= max_distance) return false;
  const Eigen::Vector3d local = p.local_from_world * (o + t * d - p.origin_in_world);
  if (p.kind == Primitive::Kind::kQuad && (local.x() < 0.0 || local.x() > p.extent.x() ||
                                           local.y() < 0.0 || local.y() > p.extent.y())) {
    return false;
  }
  hit->distance = t;
  hit->normal_in_world = denom < 0.0 ? normal : Eigen::Vector3d(-normal);
  hit->uv_m = local.head<2>();
  hit->material = p.material;
  return true;
}

bool Scene::IntersectAxisAlignedBox(const Primitive& p, const RayData& ray, double max_distance,
                                    Hit* hit) {
  // The slab test of all three axes at once, without branches; the same
  // result as IntersectBox (the first axis of the largest entry parameter is
  // the face hit).
  const Eigen::Vector3d& d = ray.direction;
  const Eigen::Array3d o_local = (ray.origin - p.origin_in_world).array();
  const Eigen::Array3d inv = ray.inv_direction.array();
  const Eigen::Array3d t0 = (-p.extent.array() - o_local) * inv;
  const Eigen::Array3d t1 = (p.extent.array() - o_local) * inv;
  const Eigen::Array3d t_min = t0.min(t1);
  const double t_far = t0.max(t1).minCoeff();
  int axis = 0;
  double t_near = t_min[0];
  if (t_min[1] > t_near) {
    t_near = t_min[1];
    axis = 1;
  }
  if (t_min[2] > t_near) {
    t_near = t_min[2];
    axis = 2;
  }
  if (t_near > t_far || t_near <= kEpsilon || t_near >= max_distance) return false;
  // From the min corner.
  const Eigen::Vector3d local = o_local.matrix() + t_near * d + p.extent;
  hit->distance = t_near;
  hit->normal_in_world = Eigen::Vector3d::Zero();
  hit->normal_in_world[axis] = d[axis] > 0.0 ? -1.0 : 1.0;
  hit->uv_m = BoxFaceUv(local, axis);
  hit->material = axis == 2 ? p.cap_material : p.material;
  return true;
}

bool Scene::IntersectBox(const Primitive& p, const RayData& ray, double max_distance, Hit* hit) {
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  const Eigen::Vector3d o_local =
      p.axis_aligned ? Eigen::Vector3d(o - p.origin_in_world)
                     : Eigen::Vector3d(p.local_from_world * (o - p.origin_in_world));
  const Eigen::Vector3d d_local = p.axis_aligned ? d : Eigen::Vector3d(p.local_from_world * d);
  double t_near = -kInf, t_far = kInf;
  int axis = -1;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d_local[k]) < 1e-15) {
      if (std::abs(o_local[k]) > p.extent[k]) return false;
      continue;
    }
    // Axis-aligned boxes (most of them) multiply by the ray's inverse
    // direction instead of dividing: six divisions were a third of a test.
    const double inv = p.axis_aligned ? ray.inv_direction[k] : 1.0 / d_local[k];
    double t0 = (-p.extent[k] - o_local[k]) * inv;
    double t1 = (p.extent[k] - o_local[k]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_near) {
      t_near = t0;
      axis = k;
    }
    t_far = std::min(t_far, t1);
  }
  // Rays starting inside a box (never the camera) see nothing of it.
  if (axis < 0 || t_near > t_far || t_near <= kEpsilon || t_near >= max_distance) return false;
  const Eigen::Vector3d local = o_local + t_near * d_local + p.extent;  // from the min corner
  const double sign = d_local[axis] > 0.0 ? -1.0 : 1.0;
  hit->distance = t_near;
  hit->normal_in_world = sign * p.local_from_world.row(axis).transpose();
  hit->uv_m = BoxFaceUv(local, axis);
  hit->material = axis == 2 ? p.cap_material : p.material;
  return true;
}

bool Scene::IntersectCylinder(const Primitive& p, const RayData& ray, double max_distance,
                              Hit* hit) {
  const Eigen::Vector3d& d = ray.direction;
  const double r = p.extent.x(), h = p.extent.y();
  const Eigen::Vector3d rel = ray.origin - p.origin_in_world;
  bool found = false;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-15) {
    const double b = 2.0 * (rel.x() * d.x() + rel.y() * d.y());
    const double c = rel.x() * rel.x() + rel.y() * rel.y() - r * r;
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0 && c > 0.0) {
      const double t = (-b - std::sqrt(disc)) / (2.0 * a);
      const double z = rel.z() + t * d.z();
      if (t > kEpsilon && t < max_distance && z >= 0.0 && z <= h) {
        const double x = rel.x() + t * d.x(), y = rel.y() + t * d.y();
        hit->distance = t;
        hit->normal_in_world = Eigen::Vector3d(x / r, y / r, 0.0);
        hit->uv_m = Eigen::Vector2d((std::atan2(y, x) + M_PI) * r, z);
        hit->material = p.material;
        max_distance = t;
        found = true;
      }
    }
  }
  if (d.z() < 0.0 && rel.z() > h) {
    const double t = (h - rel.z()) / d.z();
    const double x = rel.x() + t * d.x(), y = rel.y() + t * d.y();
    if (t > kEpsilon && t < max_distance && x * x + y * y <= r * r) {
      hit->distance = t;
      hit->normal_in_world = Eigen::Vector3d::UnitZ();
      hit->uv_m = Eigen::Vector2d(x, y);
      hit->material = p.cap_material;
      found = true;
    }
  }
  return found;
}

bool Scene::IntersectPrimitive(const Primitive& p, const RayData& ray, double max_distance,
                               Hit* hit) const {
  switch (p.kind) {
    case Primitive::Kind::kPlane:
    case Primitive::Kind::kQuad:
      return IntersectPlane(p, ray, max_distance, hit);
    case Primitive::Kind::kBox:
      if (p.axis_aligned && ray.regular) return IntersectAxisAlignedBox(p, ray, max_distance, hit);
      return IntersectBox(p, ray, max_distance, hit);
    case Primitive::Kind::kCylinder:
      return IntersectCylinder(p, ray, max_distance, hit);
  }
  return false;
}

bool Scene::IntersectAllPrimitives(const Ray& ray, double max_distance, Hit* hit) const {
  const RayData data = MakeRayData(ray);
  bool found = false;
  double best = max_distance;
  for (int index = 0; index < num_primitives(); ++index) {
    if (IntersectPrimitive(primitives_[static_cast<size_t>(index)], data, best, hit)) {
      hit->primitive = index;
      best = hit->distance;
      found = true;
    }
  }
  return found;
}

bool Scene::Intersect(const Ray& ray, double max_distance, Hit* hit) const {
  assert(built_ && "Scene::Build() must run before Intersect()");
  const RayData data = MakeRayData(ray);
  bool found = false;
  double best = max_distance;
  for (const int index : planes_) {
    if (IntersectPrimitive(primitives_[static_cast<size_t>(index)], data, best, hit)) {
      hit->primitive = index;
      best = hit->distance;
      found = true;
    }
  }
  if (grid_cells_.empty()) return found;
  const Eigen::Vector3d& o = ray.origin_in_world;
  const Eigen::Vector3d& d = ray.direction_in_world;

  // The part of the ray inside the grid's box: x, y over the cells, z over
  // the primitives' heights (a ray above every roof and rising is done).
  double t_begin = 0.0, t_end = best;
  const double lo[3] = {grid_origin_.x(), grid_origin_.y(), grid_z_min_};
  const double hi[3] = {grid_origin_.x() + grid_nx_ * cell_size_m_,
                        grid_origin_.y() + grid_ny_ * cell_size_m_, grid_z_max_};
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (o[k] < lo[k] || o[k] > hi[k]) return found;
      continue;
    }
    double t0 = (lo[k] - o[k]) * data.inv_direction[k], t1 = (hi[k] - o[k]) * data.inv_direction[k];
    if (t0 > t1) std::swap(t0, t1);
    t_begin = std::max(t_begin, t0);
    t_end = std::min(t_end, t1);
  }
  if (t_begin > t_end) return found;

  // 2D DDA from the cell where the ray enters.
  auto start_cell = [&](int k, int n) {
    const double p = o[k] + t_begin * d[k] - lo[k];
    return std::clamp(static_cast<int>(std::floor(p * inv_cell_size_)), 0, n - 1);
  };
  int ix = start_cell(0, grid_nx_), iy = start_cell(1, grid_ny_);
  const int step_x = d.x() > 0.0 ? 1 : -1, step_y = d.y() > 0.0 ? 1 : -1;
  // Ray parameters of the next cell boundaries crossed, and between boundaries.
  double t_next_x = kInf, t_next_y = kInf, t_delta_x = kInf, t_delta_y = kInf;
  if (d.x() != 0.0) {
    t_next_x =
        (lo[0] + (ix + (step_x > 0 ? 1 : 0)) * cell_size_m_ - o.x()) * data.inv_direction.x();
    t_delta_x = cell_size_m_ * std::abs(data.inv_direction.x());
  }
  if (d.y() != 0.0) {
    t_next_y =
        (lo[1] + (iy + (step_y > 0 ? 1 : 0)) * cell_size_m_ - o.y()) * data.inv_direction.y();
    t_delta_y = cell_size_m_ * std::abs(data.inv_direction.y());
  }
  Mailbox& mailbox = t_mailbox;
  if (mailbox.stamps.size() < primitives_.size()) mailbox.stamps.resize(primitives_.size(), 0);
  const uint64_t stamp = ++mailbox.ray;
  double t_cell_begin = t_begin;
  while (true) {
    const double t_cell_end = std::min({t_next_x, t_next_y, t_end});
    const GridCell& c = cell(ix, iy);
    if (c.count > 0) {
      // Height range of the ray over this cell (up to the nearest hit): skip
      // the cell when it passes above everything standing in it, and each
      // primitive whose height range it misses. A skipped primitive is not
      // stamped, so a later cell where the ray does reach its heights tests it.
      const double z_a = o.z() + d.z() * t_cell_begin;
      const double z_b = o.z() + d.z() * std::min(t_cell_end, best);
      const double z_low = std::min(z_a, z_b) - kHeightMargin;
      const double z_high = std::max(z_a, z_b) + kHeightMargin;
      if (z_low <= c.top_z) {
        for (int k = c.first; k < c.first + c.count; ++k) {
          const GridEntry& entry = grid_entries_[static_cast<size_t>(k)];
          if (entry.z_min > z_high || entry.z_max < z_low) continue;
          const int index = entry.primitive;
          uint64_t& tested = mailbox.stamps[static_cast<size_t>(index)];
          if (tested == stamp) continue;
          tested = stamp;
          if (IntersectPrimitive(primitives_[static_cast<size_t>(index)], data, best, hit)) {
            hit->primitive = index;
            best = hit->distance;
            found = true;
          }
        }
      }
    }
    // Every cell before the hit has been searched: nothing nearer exists.
    if (best <= t_cell_end || t_cell_end >= t_end) break;
    if (t_next_x < t_next_y) {
      ix += step_x;
      if (ix < 0 || ix >= grid_nx_) break;
      t_cell_begin = t_next_x;
      t_next_x += t_delta_x;
    } else {
      iy += step_y;
      if (iy < 0 || iy >= grid_ny_) break;
      t_cell_begin = t_next_y;
      t_next_y += t_delta_y;
    }
  }
  return found;
}

Path2d::Path2d(const std::vector<Eigen::Vector2d>& waypoints, double corner_radius_m)
    : waypoints_(waypoints) {
  assert(waypoints.size() >= 2);
  const size_t n = waypoints.size();
  std::vector<Eigen::Vector2d> dirs(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) dirs[i] = (waypoints[i + 1] - waypoints[i]).normalized();
  double heading = std::atan2(dirs[0].y(), dirs[0].x());
  Eigen::Vector2d cursor = waypoints[0];
  double s = 0.0;
  for (size_t i = 0; i + 1 < n; ++i) {
    // Leg i runs from the end of corner i's arc to the start of corner i+1's arc.
    Eigen::Vector2d leg_end = waypoints[i + 1];
    double turn = 0.0, cut = 0.0;
    if (i + 2 < n) {
      const Eigen::Vector2d& a = dirs[i];
      const Eigen::Vector2d& b = dirs[i + 1];
      turn = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
      cut = corner_radius_m * std::tan(0.5 * std::abs(turn));
      leg_end -= a * cut;
    }
    const double leg_length = std::max(0.0, (leg_end - cursor).dot(dirs[i]));
    elements_.push_back({cursor, heading, 0.0, s, leg_length});
    s += leg_length;
    cursor = leg_end;
    if (std::abs(turn) > 1e-12) {
      const double arc_length = corner_radius_m * std::abs(turn);
      const double curvature = (turn > 0.0 ? 1.0 : -1.0) / corner_radius_m;
      elements_.push_back({cursor, heading, curvature, s, arc_length});
      s += arc_length;
      heading += turn;
      cursor = waypoints[i + 1] + dirs[i + 1] * cut;
    }
  }
  length_ = s;
}

const Path2d::Element& Path2d::ElementAt(double s) const {
  auto it = std::upper_bound(elements_.begin(), elements_.end(), s,
                             [](double value, const Element& e) { return value < e.s_begin; });
  if (it != elements_.begin()) --it;
  return *it;
}

Eigen::Vector2d Path2d::PositionAt(double s) const {
  s = std::clamp(s, 0.0, length_);
  const Element& e = ElementAt(s);
  const double ds = s - e.s_begin;
  if (e.curvature == 0.0)
    return e.start + ds * Eigen::Vector2d(std::cos(e.heading), std::sin(e.heading));
  const double h = e.heading + e.curvature * ds;
  return e.start +
         Eigen::Vector2d(std::sin(h) - std::sin(e.heading), std::cos(e.heading) - std::cos(h)) /
             e.curvature;
}

double Path2d::HeadingAt(double s) const {
  s = std::clamp(s, 0.0, length_);
  const Element& e = ElementAt(s);
  return e.heading + e.curvature * (s - e.s_begin);
}

double Path2d::ArcLengthOf(const Eigen::Vector2d& point) const {
  double best_s = 0.0, best_d = kInf;
  for (const Element& e : elements_) {
    // Lines exactly, arcs by sampling (flights and targets lie on the legs).
    const int samples = e.curvature == 0.0 ? 1 : 32;
    if (samples == 1) {
      const Eigen::Vector2d dir(std::cos(e.heading), std::sin(e.heading));
      const double t = std::clamp((point - e.start).dot(dir), 0.0, e.length);
      const double dist = (e.start + t * dir - point).norm();
      if (dist < best_d) {
        best_d = dist;
        best_s = e.s_begin + t;
      }
    } else {
      for (int k = 0; k <= samples; ++k) {
        const double s = e.s_begin + e.length * k / samples;
        const double dist = (PositionAt(s) - point).norm();
        if (dist < best_d) {
          best_d = dist;
          best_s = s;
        }
      }
    }
  }
  return best_s;
}

double WalkRoute::GroundHeightAt(double s) const {
  double z = base_height_m;
  for (const StairFlight& f : flights) {
    const double t = std::clamp((s - f.s_begin) / (f.s_end - f.s_begin), 0.0, 1.0);
    z += t * f.steps * f.rise_m;
  }
  return z;
}

const StairFlight* WalkRoute::FlightAt(double s) const {
  for (const StairFlight& f : flights) {
    if (s >= f.s_begin && s <= f.s_end) return &f;
  }
  return nullptr;
}

}  // namespace ego::synth
