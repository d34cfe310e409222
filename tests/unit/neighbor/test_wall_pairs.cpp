// The wall candidates of the neighbour list: analytic planes, rectangles, cylinders and rods
// within reach of each sphere, inactive primitives skipped, and the wall histories carried over
// by sphere key and primitive.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "neighbor_world.hpp"

namespace clod {
namespace {

using test::NeighborListTest;
using test::plane_z0;
using test::ranges;
using test::World;

/// The primitives listed for each sphere of `w`, in list order.
std::vector<std::vector<std::int32_t>> listed_walls(const World& w) {
  std::vector<std::vector<std::int32_t>> out(w.spheres.size());
  for (std::size_t s = 0; s < w.spheres.size(); ++s) {
    for (std::int32_t k = w.walls.begin[s]; k < w.walls.begin[s + 1]; ++k) {
      out[s].push_back(w.walls.primitive[static_cast<std::size_t>(k)]);
    }
  }
  return out;
}

struct WallCase {
  Vec3 x;
  std::vector<std::int32_t> expected;
  const char* what;
};

TEST_F(NeighborListTest, PlaneAndRectangleWallPairsWithinReach) {
  const double skin = 0.1, r = 1.0;
  std::vector<Primitive> prims;
  prims.push_back(plane_z0());
  Primitive rect;  // x in [10, 14], y in [-2, 2] at z = 0, seen from both sides
  rect.kind = PrimitiveKind::rectangle;
  rect.origin = {12, 0, 0};
  rect.normal = {0, 0, 1};
  rect.u = {1, 0, 0};
  rect.v = {0, 1, 0};
  rect.half_u = 2.0;
  rect.half_v = 2.0;
  rect.geometry = 1;
  rect.material = 1;  // material 0 meets material 1 with a range of 0.5: reach 1.6
  prims.push_back(rect);
  const std::vector<WallCase> cases = {
      {{0, 0, 1.05}, {0}, "plane: gap 1.05 < r + skin"},
      {{0, 0, 1.15}, {}, "plane: beyond reach"},
      {{0, 0, -0.5}, {0}, "plane: partly through it"},
      {{0, 0, -1.2}, {}, "plane: behind it by more than the reach"},
      {{13, 1, 1.55}, {1}, "rectangle from above, within r + range + skin"},
      {{13, 1, -1.55}, {1}, "rectangle from below (two-sided)"},
      {{13, 1, 1.65}, {}, "rectangle: beyond reach"},
      {{15.2, 0, 0.5}, {0, 1}, "beyond the rectangle's edge: distance 1.3"},
      {{16.0, 0, 1.5}, {}, "beyond the edge, distance 2.5"},
  };
  World w;
  std::int64_t id = 1;
  for (const WallCase& c : cases) w.add_sphere(id++, c.x, r, 0);
  NeighborList list(skin);
  list.build(w.bodies, w.spheres, w.pairs, w.walls, prims, ranges(2, 0.5), false);
  const auto found = listed_walls(w);
  for (std::size_t s = 0; s < cases.size(); ++s)
    EXPECT_EQ(found[s], cases[s].expected) << cases[s].what;
  EXPECT_EQ(list.stats().wall_pairs, w.walls.size());
  EXPECT_EQ(w.walls.active.size(), w.walls.size());
  EXPECT_EQ(w.walls.tangential.size(), w.walls.size());
}

Primitive cylinder_r5() {
  Primitive cyl;  // radius 5 about the axis x = 30, y = 0, z in [0, 10]
  cyl.kind = PrimitiveKind::cylinder;
  cyl.origin = {30, 0, 5};
  cyl.normal = {0, 0, 1};
  cyl.radius = 5.0;
  cyl.half_length = 5.0;
  return cyl;
}

TEST_F(NeighborListTest, CylinderWallPairsWithinReach) {
  const std::vector<WallCase> cases = {
      {{34.0, 0, 5.0}, {0}, "1.0 from the mantle"},
      {{30.0, 3.95, 2.0}, {0}, "1.05 from the mantle"},
      {{30.0, -3.8, 9.0}, {}, "1.2 from the mantle"},
      {{28.0, 1.0, 5.0}, {}, "near the axis"},
      {{30.0, 0.0, 5.0}, {}, "on the axis"},
      {{34.0, 0, 10.5}, {}, "beyond the end"},
  };
  World w;
  std::int64_t id = 1;
  for (const WallCase& c : cases) w.add_sphere(id++, c.x, 1.0, 0);
  NeighborList list(0.1);
  list.build(w.bodies, w.spheres, w.pairs, w.walls, {cylinder_r5()}, ranges(1, 0.0), false);
  const auto found = listed_walls(w);
  for (std::size_t s = 0; s < cases.size(); ++s)
    EXPECT_EQ(found[s], cases[s].expected) << cases[s].what;
}

TEST_F(NeighborListTest, CylinderIgnoresSpheresFarOutsideItsMantle) {
  World w;
  w.add_sphere(1, {55.0, 0.0, 5.0}, 1.0);  // 20 m outside the mantle of radius 5 about x = 30
  NeighborList list(0.1);
  list.build(w.bodies, w.spheres, w.pairs, w.walls, {cylinder_r5()}, ranges(1, 0.0), false);
  EXPECT_EQ(w.walls.size(), 0u);
}

Primitive rod_r2() {
  Primitive rod;  // a solid core of radius 2 about the axis x = 60, y = 0, z in [0, 10]
  rod.kind = PrimitiveKind::rod;
  rod.origin = {60, 0, 5};
  rod.normal = {0, 0, 1};
  rod.radius = 2.0;
  rod.half_length = 5.0;
  return rod;
}

// Reach = r + skin = 1.1 about the rod's mantle, on both sides of it; nothing beyond its ends or
// deeper inside than the reach.
TEST_F(NeighborListTest, RodWallPairsWithinReach) {
  const std::vector<WallCase> cases = {
      {{63.0, 0, 5.0}, {0}, "1.0 outside the mantle"},
      {{60.0, 3.05, 2.0}, {0}, "1.05 outside the mantle"},
      {{60.0, -3.2, 9.0}, {}, "1.2 outside the mantle"},
      {{61.5, 0, 5.0}, {0}, "0.5 inside the rod"},
      {{60.5, 0, 5.0}, {}, "1.5 inside the rod"},
      {{60.0, 0, 5.0}, {}, "on the axis"},
      {{63.0, 0, 10.5}, {}, "beyond the end"},
  };
  World w;
  std::int64_t id = 1;
  for (const WallCase& c : cases) w.add_sphere(id++, c.x, 1.0, 0);
  NeighborList list(0.1);
  list.build(w.bodies, w.spheres, w.pairs, w.walls, {rod_r2()}, ranges(1, 0.0), false);
  const auto found = listed_walls(w);
  for (std::size_t s = 0; s < cases.size(); ++s)
    EXPECT_EQ(found[s], cases[s].expected) << cases[s].what;
}

// A primitive outside its geometry's activity window gives no candidates; the others still do.
TEST_F(NeighborListTest, InactivePrimitivesGiveNoWallPairs) {
  std::vector<Primitive> prims{plane_z0(), rod_r2()};
  prims[1].geometry = 1;
  World w;
  w.add_sphere(1, {0.0, 0.0, 0.95}, 1.0);  // on the plane
  w.add_sphere(2, {63.0, 0.0, 5.0}, 1.0);  // against the rod (and above the plane)
  NeighborList list(0.1);
  list.build(w.bodies, w.spheres, w.pairs, w.walls, prims, ranges(1, 0.0), false);
  EXPECT_EQ(listed_walls(w), (std::vector<std::vector<std::int32_t>>{{0}, {1}}));
  prims[0].active = false;
  list.build(w.bodies, w.spheres, w.pairs, w.walls, prims, ranges(1, 0.0), false);
  EXPECT_EQ(listed_walls(w), (std::vector<std::vector<std::int32_t>>{{}, {1}}));
  prims[1].active = false;
  list.build(w.bodies, w.spheres, w.pairs, w.walls, prims, ranges(1, 0.0), false);
  EXPECT_EQ(w.walls.size(), 0u);
  prims[0].active = true;
  list.build(w.bodies, w.spheres, w.pairs, w.walls, prims, ranges(1, 0.0), false);
  EXPECT_EQ(listed_walls(w), (std::vector<std::vector<std::int32_t>>{{0}, {}}));
}

TEST_F(NeighborListTest, WallHistoryIsCarriedByKeyAndPrimitive) {
  std::vector<Primitive> prims{plane_z0()};
  World w;
  w.add_sphere(42, {5.0, 0.0, 0.95}, 1.0);
  w.add_sphere(17, {0.0, 0.0, 0.98}, 1.0);
  NeighborList list(0.1);
  list.build(w.bodies, w.spheres, w.pairs, w.walls, prims, ranges(1, 0.0), true);
  const std::size_t s42 = w.index_of_key(sphere_key(42, 0));
  ASSERT_EQ(w.walls.begin[s42 + 1] - w.walls.begin[s42], 1);
  const auto k = static_cast<std::size_t>(w.walls.begin[s42]);
  w.walls.active[k] = 1;
  w.walls.tangential[k] = {3e-6, -1e-6, 0.0};
  w.walls.rolling[k] = {0.0, 2e-7, 0.0};
  // Swap the spheres' places so that the locality sort renumbers them.
  const std::size_t s17 = w.index_of_key(sphere_key(17, 0));
  const Vec3 d = w.spheres.position[s17] - w.spheres.position[s42];
  w.move(s42, d);
  w.move(s17, -d);
  list.build(w.bodies, w.spheres, w.pairs, w.walls, prims, ranges(1, 0.0), true);
  const std::size_t n42 = w.index_of_key(sphere_key(42, 0)),
                    n17 = w.index_of_key(sphere_key(17, 0));
  ASSERT_NE(n42, s42) << "the spheres were expected to be renumbered";
  const auto k42 = static_cast<std::size_t>(w.walls.begin[n42]);
  const auto k17 = static_cast<std::size_t>(w.walls.begin[n17]);
  EXPECT_EQ(w.walls.active[k42], 1);
  EXPECT_EQ(w.walls.tangential[k42], Vec3(3e-6, -1e-6, 0.0));
  EXPECT_EQ(w.walls.rolling[k42], Vec3(0.0, 2e-7, 0.0));
  EXPECT_EQ(w.walls.rolling[k17], Vec3{});
  EXPECT_EQ(w.walls.active[k17], 0);
  EXPECT_EQ(w.walls.tangential[k17], Vec3{});
}

}  // namespace
}  // namespace clod
