#include "datasets/synth/scene.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "datasets/synth/random.h"
#include "datasets/synth/worlds.h"

namespace ego::synth {
namespace {

Scene MakeScene() {
  Scene scene;
  const int texture = scene.AddTexture(Texture(cv::Mat1f(8, 8, 0.5f), 0.1));
  const int material = scene.AddMaterial({texture, 1.0f, Eigen::Vector2d::Zero()});
  scene.AddPlane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                 material);
  scene.AddAxisBox({2.0, -1.0, 0.0}, {3.0, 1.0, 2.0}, material, material);
  scene.AddCylinder({-3.0, 0.0, 0.0}, 0.5, 3.0, material, material);
  scene.AddQuad({0.0, 4.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 0.0, 2.0}, material);
  scene.AddBox({0.0, -4.0, 1.0},
               Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
               {0.5, 0.5, 1.0}, material, material);
  scene.Build();
  return scene;
}

TEST(SceneTest, RaysHitEachPrimitiveAtTheAnalyticDistance) {
  const Scene scene = MakeScene();
  const Eigen::Vector3d eye(0.0, 0.0, 1.0);
  Hit hit;
  ASSERT_TRUE(scene.Intersect({eye, Eigen::Vector3d::UnitX()}, 100.0, &hit));  // box face x = 2
  EXPECT_NEAR(hit.distance, 2.0, 1e-12);
  EXPECT_NEAR((hit.normal_in_world - Eigen::Vector3d(-1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(hit.uv_m.x(), 1.0, 1e-12);  // y from the box's min corner
  EXPECT_NEAR(hit.uv_m.y(), 1.0, 1e-12);  // z from the box's min corner
  ASSERT_TRUE(
      scene.Intersect({eye, -Eigen::Vector3d::UnitX()}, 100.0, &hit));  // cylinder, r 0.5 at x -3
  EXPECT_NEAR(hit.distance, 2.5, 1e-12);
  ASSERT_TRUE(
      scene.Intersect({eye + Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d::UnitY()}, 100.0, &hit));
  EXPECT_NEAR(hit.distance, 4.0, 1e-12);  // quad at y = 4
  ASSERT_TRUE(scene.Intersect({eye, -Eigen::Vector3d::UnitY()}, 100.0,
                              &hit));  // rotated box: corner towards us
  EXPECT_NEAR(hit.distance, 4.0 - 0.5 * std::sqrt(2.0), 1e-12);
  ASSERT_TRUE(scene.Intersect({eye, Eigen::Vector3d(0.0, 0.6, -0.8)}, 100.0, &hit));  // ground
  EXPECT_NEAR(hit.distance, 1.25, 1e-12);
  EXPECT_FALSE(scene.Intersect({eye, Eigen::Vector3d(0.0, 0.6, 0.8)}, 100.0, &hit));  // sky
  EXPECT_FALSE(scene.Intersect({eye, Eigen::Vector3d::UnitX()}, 1.5, &hit));  // beyond max distance
}

TEST(SceneTest, HierarchyAgreesWithMarchingTheRay) {
  // Random rays: the reported hit point lies on the ray, and no sample of the
  // ray before it lies inside the box or cylinder (nothing nearer was missed).
  const Scene scene = MakeScene();
  Rng rng(7);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d origin(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(0.5, 1.5));
    const Eigen::Vector3d dir =
        Eigen::Vector3d(rng.Gaussian(), rng.Gaussian(), rng.Gaussian()).normalized();
    Hit hit;
    if (!scene.Intersect({origin, dir}, 50.0, &hit)) continue;
    ++hits;
    for (double t = 0.0; t < hit.distance - 1e-6; t += 0.01) {
      const Eigen::Vector3d p = origin + t * dir;
      const bool in_box =
          p.x() > 2.0 && p.x() < 3.0 && std::abs(p.y()) < 1.0 && p.z() > 0.0 && p.z() < 2.0;
      const bool in_cylinder = std::hypot(p.x() + 3.0, p.y()) < 0.5 && p.z() > 0.0 && p.z() < 3.0;
      ASSERT_FALSE(in_box || in_cylinder || p.z() < 0.0) << "ray " << i << " t " << t;
    }
  }
  EXPECT_GT(hits, 800);
}

TEST(SceneTest, GroundGridFindsTheSameHitsAsTestingEveryPrimitive) {
  // Rays from eye height along each world's route, in all directions: the
  // grid walk must return the nearest hit that brute force finds.
  WorldOptions options;
  options.texture_size = 64;
  options.terraces = true;
  const World worlds[] = {BuildStreetWorld(options), BuildCorridorWorld(options),
                          BuildRoomWorld(options), BuildStaircaseWorld(options)};
  for (const World& world : worlds) {
    SCOPED_TRACE(world.name);
    Rng rng(11);
    int hits = 0;
    for (int i = 0; i < 4000; ++i) {
      const double s = rng.Uniform(0.0, world.route.path.length());
      const Eigen::Vector2d xy = world.route.path.PositionAt(s);
      const Eigen::Vector3d origin(xy.x() + rng.Uniform(-0.3, 0.3), xy.y() + rng.Uniform(-0.3, 0.3),
                                   world.route.GroundHeightAt(s) + rng.Uniform(1.0, 1.9));
      Eigen::Vector3d dir(rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
      if (i % 4 == 0) dir.z() *= 0.02;  // near-horizontal rays walk the most cells
      dir.normalize();
      Hit grid_hit, all_hit;
      const bool grid_found = world.scene.Intersect({origin, dir}, 2000.0, &grid_hit);
      const bool all_found = world.scene.IntersectAllPrimitives({origin, dir}, 2000.0, &all_hit);
      ASSERT_EQ(grid_found, all_found) << "ray " << i;
      if (!grid_found) continue;
      ++hits;
      ASSERT_NEAR(grid_hit.distance, all_hit.distance, 1e-9) << "ray " << i;
    }
    EXPECT_GT(hits, 2000);
  }
}

TEST(SceneTest, PathIsContinuousWithRoundedCorners) {
  const Path2d path({{0, 0}, {10, 0}, {10, 8}, {20, 8}}, 2.0);
  // Two quarter arcs of radius 2 replace 2 x 2 m of legs each.
  EXPECT_NEAR(path.length(), 28.0 - 8.0 + 2.0 * M_PI, 1e-9);
  for (double s = 0.0; s < path.length() - 0.01; s += 0.01) {
    const Eigen::Vector2d a = path.PositionAt(s), b = path.PositionAt(s + 0.01);
    const double h = path.HeadingAt(s + 0.005);
    EXPECT_NEAR((b - a).norm(), 0.01, 1e-6) << s;
    EXPECT_NEAR(((b - a) / 0.01 - Eigen::Vector2d(std::cos(h), std::sin(h))).norm(), 0.0, 1e-3)
        << s;
  }
  EXPECT_NEAR((path.PositionAt(path.length()) - Eigen::Vector2d(20, 8)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(path.HeadingAt(path.length()), 0.0, 1e-12);
  EXPECT_NEAR(path.ArcLengthOf({5.0, 0.3}), 5.0, 1e-9);
}

TEST(SceneTest, RoomRouteGrowsToTheLengthAskedAndKeepsClearOfFurniture) {
  // sharp_turns runs in the room: a minute of video needs about 116 m.
  WorldOptions options;
  options.texture_size = 64;
  options.min_route_length_m = 30.0;
  const World shortest = BuildRoomWorld(options);
  EXPECT_NEAR(shortest.route.path.length(), 34.0, 0.1);  // the serpentine alone
  for (const double length : {60.0, 120.0, 300.0}) {
    SCOPED_TRACE(length);
    options.min_route_length_m = length;
    const World world = BuildRoomWorld(options);
    const Path2d& path = world.route.path;
    ASSERT_GE(path.length(), length);
    EXPECT_LT(path.length(), length + 40.0);
    // The serpentine is where every length starts.
    for (double s = 0.0; s < 33.5; s += 0.5) {
      EXPECT_NEAR((path.PositionAt(s) - shortest.route.path.PositionAt(s)).norm(), 0.0, 1e-9) << s;
    }
    // Continuous, and at knee height at least 0.5 m from a wall, a pillar,
    // a cabinet or a table in every direction.
    double nearest = 1e9;
    for (double s = 0.0; s < path.length() - 0.05; s += 0.05) {
      const Eigen::Vector2d xy = path.PositionAt(s);
      ASSERT_NEAR((path.PositionAt(s + 0.05) - xy).norm(), 0.05, 1e-4) << s;
      for (int k = 0; k < 24; ++k) {
        const double a = 2.0 * M_PI * k / 24.0;
        Hit hit;
        ASSERT_TRUE(world.scene.Intersect(
            {Eigen::Vector3d(xy.x(), xy.y(), 0.5), Eigen::Vector3d(std::cos(a), std::sin(a), 0.0)},
            50.0, &hit));
        nearest = std::min(nearest, hit.distance);
      }
    }
    EXPECT_GT(nearest, 0.5);
  }
}

TEST(SceneTest, TextureMipLevelsAverageAndWrap) {
  cv::Mat1f checker(64, 64);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) checker(y, x) = ((x + y) % 2) ? 1.0f : 0.0f;
  }
  const Texture texture(checker, 0.01);
  EXPECT_EQ(texture.num_levels(), 7);
  // A footprint of many texels sees the mean, not the pattern.
  EXPECT_NEAR(texture.Sample(0.123, 0.456, 0.2), 0.5, 0.01);
  // Level 0 at a texel centre, and the tile wraps.
  EXPECT_NEAR(texture.Sample(0.005, 0.005, 0.0), 0.0, 1e-6);
  EXPECT_NEAR(texture.Sample(0.015, 0.005, 0.0), 1.0, 1e-6);
  EXPECT_NEAR(texture.Sample(0.015 + 0.64 * 3, 0.005 - 0.64, 0.0), 1.0, 1e-6);
}

TEST(SceneTest, ProceduralTexturesAreDeterministicAndDetailedAtEveryScale) {
  for (const TextureKind kind :
       {TextureKind::kAsphalt, TextureKind::kFacadeBrick, TextureKind::kPlaster,
        TextureKind::kFloorTiles, TextureKind::kPoster}) {
    const Texture a = MakeTexture(kind, 3, 256), b = MakeTexture(kind, 3, 256);
    EXPECT_EQ(cv::norm(a.level(0), b.level(0), cv::NORM_INF), 0.0) << TextureKindName(kind);
    // Gradient energy on levels 0..3: a tracker's pyramid needs texture on each.
    for (int level = 0; level < 4; ++level) {
      cv::Mat1f image;
      a.level(level).convertTo(image, CV_32F);
      cv::Mat1f dx = image(cv::Rect(1, 0, image.cols - 1, image.rows)) -
                     image(cv::Rect(0, 0, image.cols - 1, image.rows));
      EXPECT_GT(cv::mean(cv::abs(dx))[0], 1.0) << TextureKindName(kind) << " level " << level;
    }
  }
}

}  // namespace
}  // namespace ego::synth
