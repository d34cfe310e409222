#include "neighbor/neighbor_list.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/parallel.hpp"
#include "neighbor_world.hpp"

namespace clod {
namespace {

using test::NeighborListTest;
using test::plane_z0;
using test::ranges;
using test::World;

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

/// A few thousand polydisperse spheres in a 5 cm box, some two-sphere bodies, two materials and,
/// with `outliers`, a handful of far outliers (which stretch the grid: its cells then grow far
/// beyond the cut-off; without them the cells are as small as the cut-off allows).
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

/// The displacement bounds a build gave (NeighborList::visit_state's "neighbor.allow2").
struct AllowGrab {
  std::vector<double> allow2;
  template <typename T>
  void field(const char* name, std::vector<T>& v) {
    if constexpr (std::is_same_v<T, double>) {
      if (std::string(name) == "neighbor.allow2") allow2 = v;
    }
  }
  template <typename T>
  void scalar(const char* /*name*/, T& /*value*/) {}
};

TEST_F(NeighborListTest, FastSpheresGetHalfTheirBruteForceClearance) {
  // Spheres moved more than a quarter of the skin since the last build (the fast ones) may move
  // half their clearance, the smallest gap to a sphere not in their lists, before the next: the
  // build's bound is checked against that gap over every sphere, for spheres nudged (clearance
  // from their own cell's block), flung a few cells (the search's outer shells) and flung far
  // beyond the cloud (every sphere), on a dense grid and on one stretched by outliers.
  for (int variant = 0; variant < 12; ++variant) {
    const bool outliers = variant == 1, cavity = variant >= 2;
    const double offset =
        1e-3 * (variant - 2);  // cavity: the fast sphere's distance from its centre
    SCOPED_TRACE(cavity ? "cavity" : outliers ? "with outliers" : "dense");
    World w = random_world(11, outliers);
    const Vec3 centre{0.025, 0.025, 0.025};
    if (cavity) {  // the cloud without its spheres near the centre: an empty ball of 15 mm
      World hollow;
      for (std::size_t b = 0; b < w.bodies.size(); ++b) {
        const auto s0 = static_cast<std::size_t>(w.bodies.sphere_begin[b]);
        const auto s1 = static_cast<std::size_t>(w.bodies.sphere_begin[b + 1]);
        if (s1 - s0 == 1 && norm(w.spheres.position[s0] - centre) > 0.015) {
          hollow.add_sphere(w.bodies.id[b], w.spheres.position[s0], w.spheres.radius[s0],
                            w.spheres.material[s0]);
        }
      }
      w = hollow;
    }
    const double skin = 4e-4;
    const RangeTable rt = ranges(2, 1e-3);
    NeighborList list(skin);
    list.build(w.bodies, w.spheres, w.pairs, w.walls, {}, rt, true);
    const std::vector<double> moves = {0.3 * skin, 0.45 * skin, 0.8 * skin, 2e-3, 6e-3,
                                       1.2e-2,     2.5e-2,      0.08,       0.4,  3.0};
    std::set<std::uint64_t> fast;
    for (std::size_t k = 0; k < moves.size(); ++k) {
      const std::size_t s = 97 * k + 13;
      const Vec3 dir = normalized(Vec3{1.0 + 0.3 * static_cast<double>(k), -0.7, 0.4});
      if (cavity && k == 9) {  // into the empty ball, `offset` from its centre
        w.move(s, centre + dir * offset - w.spheres.position[s]);
      } else {
        w.move(s, dir * moves[k]);
      }
      fast.insert(w.spheres.key[s]);
    }
    list.build(w.bodies, w.spheres, w.pairs, w.walls, {}, rt, false);
    ASSERT_EQ(list.stats().widened, static_cast<std::int64_t>(moves.size()));
    AllowGrab grab;
    list.visit_state(grab);
    const SphereStore& sp = w.spheres;
    ASSERT_EQ(grab.allow2.size(), sp.size());
    for (std::size_t s = 0; s < sp.size(); ++s) {
      if (fast.count(sp.key[s]) == 0) {
        ASSERT_EQ(grab.allow2[s], 0.25 * skin * skin) << "sphere " << s;
        continue;
      }
      double near = 1e100;
      for (std::size_t b = 0; b < sp.size(); ++b) {
        if (b == s || sp.body[b] == sp.body[s]) continue;
        const double reach = sp.radius[s] + sp.radius[b] + rt(sp.material[s], sp.material[b]);
        const double cut = reach + skin;
        const double d2 = norm2(sp.position[s] - sp.position[b]);
        if (d2 < cut * cut) continue;  // in the lists
        near = std::min(near, std::sqrt(d2) - reach);
      }
      const double a = std::min(1e100, std::max(0.5 * skin, 0.5 * near));
      EXPECT_EQ(grab.allow2[s], a * a) << "fast sphere " << s << ", clearance " << near;
    }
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

TEST_F(NeighborListTest, DisplacedOverSharesIsDue) {
  // The one-region step (engine/simulation_step.cpp) checks each thread's share of the spheres
  // (displaced) and ors the bits: for any split the answer must be due()'s, and only the share
  // that holds the moved sphere may report it.
  World w = random_world(5);
  const double skin = 4e-4;
  NeighborList list(skin);
  EXPECT_FALSE(list.checkable(w.spheres));  // never built: no bounds for these spheres
  list.build(w.bodies, w.spheres, w.pairs, w.walls, {}, ranges(2, 0.0), true);
  ASSERT_TRUE(list.checkable(w.spheres));
  const auto n = static_cast<std::int64_t>(w.spheres.size());
  ASSERT_GT(n, 78);
  auto ored = [&](std::int64_t team, double travel) {
    int bits = 0;
    for (std::int64_t t = 0; t < team; ++t) {
      bits |= list.displaced(w.spheres, static_cast<std::size_t>(share_begin(n, t, team)),
                             static_cast<std::size_t>(share_begin(n, t + 1, team)), travel);
    }
    return bits;
  };
  const Vec3 dir = normalized(Vec3{2.0, 1.0, -2.0});
  std::vector<NeighborList::Due> seen;
  for (const double move : {0.0, 0.3, 0.21}) {  // 0, 0.3 and 0.51 of the skin in all
    w.spheres.position[77] += dir * (move * skin);
    for (const double travel : {0.0, 0.71 * skin, 2.0 * skin}) {
      const NeighborList::Due want = list.due(w.spheres, travel);
      seen.push_back(want);
      for (std::int64_t team = 1; team <= 5; ++team) {
        EXPECT_EQ(NeighborList::due_of(ored(team, travel)), want) << team << " " << travel;
      }
    }
  }
  // Every answer was reached: nothing, meshes (0.3 skin and 0.71 travel) and all.
  EXPECT_EQ(seen[0], NeighborList::Due::nothing);
  EXPECT_EQ(seen[4], NeighborList::Due::meshes);
  EXPECT_EQ(seen[6], NeighborList::Due::all);
  EXPECT_EQ(list.displaced(w.spheres, 0, 77, 0.0), 0);
  EXPECT_EQ(list.displaced(w.spheres, 77, 78, 0.0), 2);  // pairs stale, the meshes not
  EXPECT_EQ(list.displaced(w.spheres, 78, static_cast<std::size_t>(n), 0.0), 0);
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
