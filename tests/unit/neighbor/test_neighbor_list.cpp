#include "neighbor/neighbor_list.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace clod {
namespace {

/// Bodies of one or more spheres, every store array filled as the engine does.
class World {
 public:
  /// Adds a body; its spheres are given in world coordinates.
  void add_body(std::int64_t id, const std::vector<Vec3>& centres, const std::vector<double>& radii,
                int material = 0) {
    if (bodies.sphere_begin.empty()) bodies.sphere_begin.push_back(0);
    Vec3 com;
    for (const Vec3& c : centres) com += c;
    com = com / static_cast<double>(centres.size());
    const auto b = static_cast<std::int32_t>(bodies.size());
    bodies.position.push_back(com);
    bodies.velocity.emplace_back();
    bodies.angular_velocity.emplace_back();
    bodies.angular_momentum.emplace_back();
    bodies.force.emplace_back();
    bodies.torque.emplace_back();
    bodies.orientation.emplace_back();
    bodies.inv_mass.push_back(1.0);
    bodies.inv_inertia.push_back({1, 1, 1});
    bodies.mass.push_back(1.0);
    bodies.inertia.push_back({1, 1, 1});
    bodies.scale.push_back(1.0);
    bodies.template_index.push_back(0);
    bodies.id.push_back(id);
    for (std::size_t k = 0; k < centres.size(); ++k) {
      spheres.position.push_back(centres[k]);
      spheres.offset.push_back(centres[k] - com);
      spheres.local_offset.push_back(centres[k] - com);
      spheres.radius.push_back(radii[k]);
      spheres.body.push_back(b);
      spheres.material.push_back(material);
      spheres.key.push_back(sphere_key(id, static_cast<int>(k)));
      spheres.force.emplace_back();
      spheres.torque.emplace_back();
    }
    bodies.sphere_begin.push_back(static_cast<std::int32_t>(spheres.size()));
  }
  void add_sphere(std::int64_t id, const Vec3& x, double r, int material = 0) {
    add_body(id, {x}, {r}, material);
  }
  /// Moves sphere s (and its body) by d.
  void move(std::size_t s, const Vec3& d) {
    spheres.position[s] += d;
    bodies.position[static_cast<std::size_t>(spheres.body[s])] += d;
  }
  std::size_t index_of_key(std::uint64_t key) const {
    return static_cast<std::size_t>(std::find(spheres.key.begin(), spheres.key.end(), key) -
                                    spheres.key.begin());
  }
  /// Pair index of (i, j) with i < j, or -1.
  std::int32_t find_pair(std::size_t i, std::size_t j) const {
    for (std::int32_t p = pairs.begin[i]; p < pairs.begin[i + 1]; ++p) {
      if (static_cast<std::size_t>(pairs.j[static_cast<std::size_t>(p)]) == j) return p;
    }
    return -1;
  }

  BodyStore bodies;
  SphereStore spheres;
  SpherePairs pairs;
  WallPairs walls;
};

RangeTable ranges(int materials, double cross_range) {
  RangeTable t;
  t.count = materials;
  t.range.assign(static_cast<std::size_t>(materials * materials), 0.0);
  if (materials > 1) {
    t.range[1] = cross_range;
    t.range[static_cast<std::size_t>(materials)] = cross_range;
  }
  return t;
}

/// A few thousand polydisperse spheres in a 5 cm box, some two-sphere bodies, two materials and,
/// with `outliers`, a handful of far outliers (which stretch the grid: its cells then grow far
/// beyond the cut-off; without them the cells are as small as the cut-off allows).
/// The force stage's ranges of `p` (n spheres): consecutive and non-empty, covering every sphere,
/// and every pair of range k has its j in range k or k + 1 (so that ranges of one parity write
/// disjoint spheres).
void expect_valid_ranges(const SpherePairs& p, std::size_t n) {
  const std::vector<std::int32_t>& rb = p.range_begin;
  ASSERT_GE(rb.size(), 2U);
  ASSERT_EQ(rb.front(), 0);
  ASSERT_EQ(static_cast<std::size_t>(rb.back()), n);
  for (std::size_t k = 0; k + 1 < rb.size(); ++k) {
    ASSERT_LT(rb[k], rb[k + 1]);
    const std::int32_t limit = k + 2 < rb.size() ? rb[k + 2] : rb[k + 1];
    for (std::int32_t i = rb[k]; i < rb[k + 1]; ++i) {
      for (std::int32_t q = p.begin[static_cast<std::size_t>(i)];
           q < p.begin[static_cast<std::size_t>(i) + 1]; ++q) {
        ASSERT_LT(p.j[static_cast<std::size_t>(q)], limit) << "range " << k << ", sphere " << i;
      }
    }
  }
}

World random_world(std::uint32_t seed, bool outliers = true) {
  World w;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 0.05), rad(0.4e-3, 2.5e-3), unit(0.0, 1.0);
  std::int64_t id = 1000;
  for (int k = 0; k < 3000; ++k) {
    const Vec3 x{pos(rng), pos(rng), pos(rng)};
    const int material = unit(rng) < 0.3 ? 1 : 0;
    if (k % 10 == 0) {
      const Vec3 d{1.5e-3, 0.0, 0.5e-3};
      w.add_body(id, {x - d, x + d}, {rad(rng), rad(rng)}, material);  // overlapping own spheres
    } else {
      w.add_sphere(id, x, rad(rng), material);
    }
    id += 1 + static_cast<std::int64_t>(rng() % 3);  // ids with gaps, not in index order
  }
  if (!outliers) return w;
  w.add_sphere(1, {10.0, 0.0, 0.0}, 1e-3);
  w.add_sphere(2, {10.0, 0.0, 0.0019}, 1e-3);  // a close pair far away
  w.add_sphere(3, {-3.0, 7.0, 250.0}, 5e-3);
  w.add_sphere(4, {0.025, 0.025, -40.0}, 1e-3);
  return w;
}

std::set<std::pair<std::uint64_t, std::uint64_t>> brute_force_keys(const World& w, double skin,
                                                                   const RangeTable& rt) {
  std::set<std::pair<std::uint64_t, std::uint64_t>> out;
  const SphereStore& s = w.spheres;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      if (s.body[i] == s.body[j]) continue;
      const double cut = s.radius[i] + s.radius[j] + rt(s.material[i], s.material[j]) + skin;
      if (norm2(s.position[i] - s.position[j]) < cut * cut) out.insert({s.key[i], s.key[j]});
    }
  }
  return out;
}

std::set<std::pair<std::uint64_t, std::uint64_t>> listed_keys(const World& w) {
  std::set<std::pair<std::uint64_t, std::uint64_t>> out;
  for (std::size_t i = 0; i + 1 < w.pairs.begin.size(); ++i) {
    for (std::int32_t p = w.pairs.begin[i]; p < w.pairs.begin[i + 1]; ++p) {
      const auto j = static_cast<std::size_t>(w.pairs.j[static_cast<std::size_t>(p)]);
      out.insert({w.spheres.key[i], w.spheres.key[j]});
    }
  }
  return out;
}

class NeighborListTest : public ::testing::Test {
 protected:
  void SetUp() override { saved_threads_ = omp_get_max_threads(); }
  void TearDown() override { omp_set_num_threads(saved_threads_); }

 private:
  int saved_threads_ = 1;
};

TEST_F(NeighborListTest, BuildFindsExactlyTheBruteForcePairs) {
  for (int variant = 0; variant < 4; ++variant) {
    const bool reorder = variant % 2 == 1, outliers = variant >= 2;
    SCOPED_TRACE(testing::Message() << (reorder ? "reordered" : "in place")
                                    << (outliers ? ", with outliers" : ", dense"));
    World w = random_world(7, outliers);
    const double skin = 3e-4;
    // A range as large as the radii: the cells must grow with it.
    const RangeTable rt = ranges(2, outliers ? 1e-3 : 4e-3);
    const std::vector<std::uint64_t> keys_before = w.spheres.key;
    NeighborList list(skin);
    list.build(w.bodies, w.spheres, w.pairs, w.walls, {}, rt, reorder);
    // The reorder is a permutation: every sphere is still there, bodies keep their spheres.
    std::vector<std::uint64_t> a = keys_before, b = w.spheres.key;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    ASSERT_EQ(a, b);
    if (!reorder) {
      EXPECT_EQ(w.spheres.key, keys_before);
    }
    for (std::size_t s = 0; s < w.spheres.size(); ++s) {
      const auto body = static_cast<std::size_t>(w.spheres.body[s]);
      ASSERT_EQ(w.spheres.key[s] >> 8, static_cast<std::uint64_t>(w.bodies.id[body]));
      ASSERT_GE(static_cast<std::int32_t>(s), w.bodies.sphere_begin[body]);
      ASSERT_LT(static_cast<std::int32_t>(s), w.bodies.sphere_begin[body + 1]);
    }
    const auto expected = brute_force_keys(w, skin, rt);
    const auto listed = listed_keys(w);
    EXPECT_GT(expected.size(), 3000u);
    EXPECT_EQ(listed.size(), w.pairs.size()) << "a pair is listed twice";
    EXPECT_EQ(listed, expected);
    EXPECT_EQ(list.stats().pairs, w.pairs.size());
    EXPECT_EQ(list.stats().builds, 1);
    if (!outliers) continue;
    // The far pair is found although it is 10 m from the cloud.
    const std::size_t i1 = w.index_of_key(sphere_key(1, 0)), i2 = w.index_of_key(sphere_key(2, 0));
    EXPECT_GE(w.find_pair(std::min(i1, i2), std::max(i1, i2)), 0);
  }
}

TEST_F(NeighborListTest, ListsAreSortedAndTheJSideIndexIsComplete) {
  for (bool outliers : {false, true}) {
    SCOPED_TRACE(outliers);
    World w = random_world(11, outliers);
    NeighborList list(2e-4);
    list.build(w.bodies, w.spheres, w.pairs, w.walls, {}, ranges(2, 0.0), true);
    const SpherePairs& p = w.pairs;
    const std::size_t n = w.spheres.size();
    ASSERT_EQ(p.begin.size(), n + 1);
    ASSERT_EQ(p.begin.front(), 0);
    ASSERT_EQ(static_cast<std::size_t>(p.begin.back()), p.size());
    ASSERT_EQ(p.owner.size(), p.size());
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_LE(p.begin[i], p.begin[i + 1]);
      for (std::int32_t k = p.begin[i]; k < p.begin[i + 1]; ++k) {
        ASSERT_EQ(p.owner[static_cast<std::size_t>(k)], static_cast<std::int32_t>(i));
        ASSERT_GT(p.j[static_cast<std::size_t>(k)], static_cast<std::int32_t>(i));
        if (k > p.begin[i]) {
          ASSERT_LT(p.j[static_cast<std::size_t>(k - 1)], p.j[static_cast<std::size_t>(k)]);
        }
      }
    }
    // Force-stage ranges: consecutive, covering every sphere, and every pair of range k has its j
    // in range k or k + 1 (so that ranges of one parity write disjoint spheres).
    expect_valid_ranges(p, n);
    const std::vector<std::int32_t>& rb = p.range_begin;
    if (!outliers) {
      EXPECT_GT(rb.size(), 4U) << "the layer order should give several ranges";
    }
    // New pairs start without history.
    EXPECT_TRUE(
        std::all_of(p.active.begin(), p.active.end(), [](std::uint8_t a) { return a == 0; }));
    EXPECT_EQ(p.tangential.size(), p.size());
  }
}

TEST_F(NeighborListTest, NeedsRebuildExactlyBeyondHalfTheSkin) {
  World w = random_world(3);
  const double skin = 4e-4;
  NeighborList list(skin);
  EXPECT_TRUE((list.due(w.spheres) != NeighborList::Due::nothing));  // never built
  list.build(w.bodies, w.spheres, w.pairs, w.walls, {}, ranges(2, 0.0), true);
  EXPECT_FALSE((list.due(w.spheres) != NeighborList::Due::nothing));
  const std::size_t s = 1234;
  const Vec3 dir = normalized(Vec3{1.0, -2.0, 2.0});
  // Everything moves by just under skin/2: still valid.
  for (std::size_t k = 0; k < w.spheres.size(); ++k)
    w.spheres.position[k] += dir * (0.5 * skin * (1 - 1e-9));
  EXPECT_FALSE((list.due(w.spheres) != NeighborList::Due::nothing));
  // One sphere goes just beyond.
  w.spheres.position[s] += dir * (0.5 * skin * 2e-9);
  EXPECT_TRUE((list.due(w.spheres) != NeighborList::Due::nothing));
  list.build(w.bodies, w.spheres, w.pairs, w.walls, {}, ranges(2, 0.0), true);
  EXPECT_FALSE((list.due(w.spheres) != NeighborList::Due::nothing));
  EXPECT_EQ(list.stats().builds, 2);
  // A change in the number of spheres always asks for a rebuild.
  w.add_sphere(99999999, {0.01, 0.01, 0.01}, 1e-3);
  EXPECT_TRUE((list.due(w.spheres) != NeighborList::Due::nothing));
}

TEST_F(NeighborListTest, MovingMeshOutrunsTheWholeSkinNotHalf) {
  // Two spheres close the gap between them together (half the skin each), a sphere and a moving
  // triangle by the sphere's displacement plus the mesh's travel (the whole skin).
  World w = random_world(5);
  const double skin = 4e-4;
  NeighborList list(skin);
  const RangeTable rt = ranges(2, 0.0);
  list.build(w.bodies, w.spheres, w.pairs, w.walls, {}, rt, true);
  using Due = NeighborList::Due;
  EXPECT_EQ(list.due(w.spheres, 0.0), Due::nothing);
  EXPECT_EQ(list.due(w.spheres, 0.999 * skin), Due::nothing);
  EXPECT_EQ(list.due(w.spheres, skin), Due::meshes);
  const Vec3 dir = normalized(Vec3{2.0, 1.0, -2.0});
  w.spheres.position[77] += dir * (0.3 * skin);
  EXPECT_EQ(list.due(w.spheres, 0.69 * skin), Due::nothing);
  EXPECT_EQ(list.due(w.spheres, 0.71 * skin), Due::meshes);
  // The mesh candidates rebuilt alone: the sphere's displacement counts again from there, and
  // the pairs still from the full build.
  list.rebuild_meshes(w.spheres, w.walls, {}, rt);
  EXPECT_EQ(list.due(w.spheres, 0.99 * skin), Due::nothing);
  w.spheres.position[77] += dir * (0.21 * skin);
  EXPECT_EQ(list.due(w.spheres, 0.0), Due::all);  // 0.51 of the skin from the full build
  EXPECT_EQ(list.due(w.spheres, 2.0 * skin),
            Due::all);  // a mesh past the skin: pairs still checked
  EXPECT_EQ(list.stats().builds, 1);
  EXPECT_EQ(list.stats().mesh_builds, 1);
}

/// Three unit spheres on the x axis; the cell size is 2 r + skin = 2.1, the grid starts at C.
/// A (id 7) and B (id 3) overlap across the boundary between cells 0 and 1.
World three_in_a_row(double xa, double xb) {
  World w;
  w.add_sphere(5, {0.0, 0.0, 0.0}, 1.0);  // C
  w.add_sphere(7, {xa, 0.0, 0.0}, 1.0);   // A
  w.add_sphere(3, {xb, 0.0, 0.0}, 1.0);   // B
  return w;
}

TEST_F(NeighborListTest, HistoryFollowsTheKeysAndFlipsWithThePairOrientation) {
  const double skin = 0.1;
  World w = three_in_a_row(2.0, 2.2);
  const RangeTable rt = ranges(1, 0.0);
  NeighborList list(skin);
  list.build(w.bodies, w.spheres, w.pairs, w.walls, {}, rt, true);
  std::size_t a = w.index_of_key(sphere_key(7, 0)), b = w.index_of_key(sphere_key(3, 0));
  std::size_t c = w.index_of_key(sphere_key(5, 0));
  ASSERT_LT(a, b) << "A is in cell 0, B in cell 1";
  const std::int32_t ab = w.find_pair(a, b);
  const std::int32_t ca = w.find_pair(std::min(c, a), std::max(c, a));
  ASSERT_GE(ab, 0);
  ASSERT_GE(ca, 0);
  const Vec3 xi_ab{0.0, 1e-6, -2e-6};  // displacement of A relative to B
  w.pairs.active[static_cast<std::size_t>(ab)] = 1;
  w.pairs.tangential[static_cast<std::size_t>(ab)] = xi_ab;
  const Vec3 mk_ab{4e-7, 0.0, 1e-7};  // type C rolling spring, on A
  w.pairs.rolling[static_cast<std::size_t>(ab)] = mk_ab;
  w.pairs.active[static_cast<std::size_t>(ca)] = 0;  // listed but not in contact: no history
  w.pairs.tangential[static_cast<std::size_t>(ca)] = {9, 9, 9};

  // A and B swap cells: the locality sort puts B before A, the pair is now (B, A).
  w.move(a, {0.25, 0.0, 0.0});   // A to 2.25, cell 1
  w.move(b, {-0.15, 0.0, 0.0});  // B to 2.05, cell 0
  list.build(w.bodies, w.spheres, w.pairs, w.walls, {}, rt, true);
  a = w.index_of_key(sphere_key(7, 0));
  b = w.index_of_key(sphere_key(3, 0));
  c = w.index_of_key(sphere_key(5, 0));
  ASSERT_LT(b, a) << "the reorder must have flipped the pair";
  const std::int32_t ba = w.find_pair(b, a);
  ASSERT_GE(ba, 0);
  EXPECT_EQ(w.pairs.active[static_cast<std::size_t>(ba)], 1);
  // Now i = B, j = A: the spring is B relative to A, the opposite of before.
  EXPECT_EQ(w.pairs.tangential[static_cast<std::size_t>(ba)], -xi_ab);
  EXPECT_EQ(w.pairs.rolling[static_cast<std::size_t>(ba)], -mk_ab);  // now on B
  // C-B is a new pair and C-A is gone.
  const std::int32_t cb = w.find_pair(std::min(c, b), std::max(c, b));
  ASSERT_GE(cb, 0);
  EXPECT_EQ(w.pairs.active[static_cast<std::size_t>(cb)], 0);
  EXPECT_EQ(w.pairs.tangential[static_cast<std::size_t>(cb)], Vec3{});
  EXPECT_EQ(w.pairs.rolling[static_cast<std::size_t>(cb)], Vec3{});
  EXPECT_LT(w.find_pair(std::min(c, a), std::max(c, a)), 0);
  EXPECT_EQ(w.pairs.size(), 2u);

  // A rebuild without any reordering keeps the spring as it is.
  list.build(w.bodies, w.spheres, w.pairs, w.walls, {}, rt, false);
  EXPECT_EQ(w.pairs.tangential[static_cast<std::size_t>(w.find_pair(b, a))], -xi_ab);
  EXPECT_EQ(w.pairs.rolling[static_cast<std::size_t>(w.find_pair(b, a))], -mk_ab);
  EXPECT_EQ(w.pairs.active[static_cast<std::size_t>(w.find_pair(b, a))], 1);
}

TEST_F(NeighborListTest, InactiveHistoryIsNotCarried) {
  World w = three_in_a_row(2.0, 2.2);
  NeighborList list(0.1);
  list.build(w.bodies, w.spheres, w.pairs, w.walls, {}, ranges(1, 0.0), true);
  for (std::size_t p = 0; p < w.pairs.size(); ++p)
    w.pairs.tangential[p] = {1, 2, 3};  // all inactive
  list.build(w.bodies, w.spheres, w.pairs, w.walls, {}, ranges(1, 0.0), true);
  for (std::size_t p = 0; p < w.pairs.size(); ++p) {
    EXPECT_EQ(w.pairs.active[p], 0);
    EXPECT_EQ(w.pairs.tangential[p], Vec3{});
  }
}

Primitive plane_z0() {
  Primitive p;
  p.kind = PrimitiveKind::plane;
  p.origin = {0, 0, 0};
  p.normal = {0, 0, 1};
  p.geometry = 0;
  return p;
}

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

TEST_F(NeighborListTest, SameListsForAnyThreadCount) {
  std::vector<Primitive> prims{plane_z0()};
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    World w = random_world(5, false);
    NeighborList list(3e-4, /*parallel_min=*/1);  // a thread team whatever the size
    list.build(w.bodies, w.spheres, w.pairs, w.walls, prims, ranges(2, 1e-3), true);
    // A second build with some history, after a small motion, exercises the carry-over too.
    for (std::size_t p = 0; p < w.pairs.size(); p += 3) {
      w.pairs.active[p] = 1;
      w.pairs.tangential[p] = {static_cast<double>(p), 1.0, -1.0};
    }
    for (std::size_t s = 0; s < w.spheres.size(); ++s)
      w.move(s, {1e-4 * std::sin(double(s)), 0.0, 0.0});
    list.build(w.bodies, w.spheres, w.pairs, w.walls, prims, ranges(2, 1e-3), true);
    return w;
  };
  const World one = run(1);
  for (int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    const World many = run(threads);
    EXPECT_EQ(many.spheres.key, one.spheres.key);
    EXPECT_EQ(many.spheres.position, one.spheres.position);
    EXPECT_EQ(many.pairs.begin, one.pairs.begin);
    EXPECT_EQ(many.pairs.j, one.pairs.j);
    EXPECT_EQ(many.pairs.range_begin, one.pairs.range_begin);
    EXPECT_EQ(many.pairs.active, one.pairs.active);
    EXPECT_EQ(many.pairs.tangential, one.pairs.tangential);
    EXPECT_EQ(many.walls.begin, one.walls.begin);
    EXPECT_EQ(many.walls.primitive, one.walls.primitive);
  }
}

TEST(MakeRanges, EveryPairReachesAtMostTheNextRange) {
  // A chain i -> i + 1 (short reach), plus long pairs that force a range to grow.
  for (int variant = 0; variant < 3; ++variant) {
    SCOPED_TRACE(variant);
    const std::size_t n = 1000;
    SpherePairs p;
    p.begin.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::int32_t> js;
      if (i + 1 < n) {
        js.push_back(static_cast<std::int32_t>(i + 1));
      }
      if (variant == 1 && i == 5) {
        js.push_back(static_cast<std::int32_t>(n - 1));  // the first range reaches the end
      }
      if (variant == 2 && i == 300) {
        js.push_back(700);
      }
      p.begin[i + 1] = p.begin[i] + static_cast<std::int32_t>(js.size());
      p.j.insert(p.j.end(), js.begin(), js.end());
    }
    make_ranges(p);
    expect_valid_ranges(p, n);
    const std::vector<std::int32_t>& rb = p.range_begin;
    if (variant == 0) {
      EXPECT_EQ(rb.size(), 9U);  // ranges of the minimum, 128 spheres (the last one shorter)
    }
    if (variant == 1) {
      EXPECT_EQ(rb, (std::vector<std::int32_t>{0, 128, 1000}));
    }
  }
  SpherePairs empty;
  empty.begin.assign(1, 0);
  make_ranges(empty);
  EXPECT_EQ(empty.range_begin, (std::vector<std::int32_t>{0, 0}));
}

}  // namespace
}  // namespace clod
