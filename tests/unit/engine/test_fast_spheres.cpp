// Fast spheres and the neighbour lists (NeighborList::widen, neighbor_bounds.cpp): spheres shot at
// 10 m/s, about a skin per step, into a small bed, at an analytic rod, at a moving mesh block and
// away into empty space. At every step every touching sphere pair, sphere-primitive pair and
// sphere-triangle pair must be in the lists (checked by brute force, audit_lists), while the
// spheres flying away no longer force a full rebuild at most steps; and 1 and 2 threads (with
// the OpenMP team used from one sphere on) give the same bits.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdint>
#include <cstdio>
#include <vector>

#include "engine/simulation.hpp"
#include "geometry/shapes.hpp"
#include "scenario_fixtures.hpp"

namespace clod {
namespace {

using test::add_ball;
using test::add_geometry;
using test::add_particle;
using test::one_material;

constexpr double kR = 0.001;  // m, sphere radius (the default skin is 0.2 mm)
constexpr int kSteps = 3000;

Scenario fast_sphere_world() {
  Scenario sc = one_material(0.5, 0.3);
  const int ball = add_ball(sc, kR);
  std::int64_t id = 1;
  for (int layer = 0; layer < 2; ++layer) {  // a 6 x 6 x 2 bed on the floor
    const double shift = layer * 1.05 * kR;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        add_particle(sc, ball, {shift + 2.1 * kR * i, shift + 2.1 * kR * j, kR + 1.8 * kR * layer},
                     {}, {}, id++);
      }
    }
  }
  const double v = 10.0;  // m/s: 0.17 mm a step, nearly the skin
  add_particle(sc, ball, {0.006, 0.006, 0.02}, {0, 0, -v}, {}, id++);      // into the bed
  add_particle(sc, ball, {0.020, 0.006, 0.005}, {v, 0, 0}, {}, id++);      // at the rod
  add_particle(sc, ball, {-0.020, 0.006, 0.002}, {v, 0, 0}, {}, id++);     // at the block
  add_particle(sc, ball, {0.006, 0.030, kR}, {0, -v, 0}, {}, id++);        // along the floor
  add_particle(sc, ball, {0.006, 0.006, 0.040}, {3, 2, v}, {}, id++);      // up and away
  add_particle(sc, ball, {-0.005, -0.005, 0.010}, {-v, -v, 0}, {}, id++);  // away, falling
  add_geometry(sc, "floor", PlaneSpec{{0, 0, 0}, {0, 0, 1}});
  CylinderSpec rod;  // a finite solid rod across y, its near side at x = 28 mm
  rod.center = {0.030, 0.006, 0.005};
  rod.axis = {0, 1, 0};
  rod.radius = 0.002;
  rod.length = 0.02;
  rod.outside = true;
  add_geometry(sc, "rod", rod);
  MeshSpec block;  // a block that sweeps through the bed at 0.5 m/s
  block.mesh = make_box({-0.008, -0.002, 0.0003}, {-0.004, 0.014, 0.006}, false);
  add_geometry(sc, "block", block);
  Translation push;
  push.velocity = {0.5, 0, 0};
  sc.geometries.back().motion.translations.push_back(push);
  return sc;
}

TEST(FastSpheres, NoTouchingPairIsMissingFromTheLists) {
  const Scenario sc = fast_sphere_world();
  Simulation sim(sc);
  NeighborAudit total;
  for (int s = 0; s < kSteps; ++s) {
    sim.step();
    const NeighborAudit a = sim.audit_neighbors();
    ASSERT_EQ(a.missed_pairs, 0u) << "step " << s << " of " << a.touching_pairs;
    ASSERT_EQ(a.missed_walls, 0u) << "step " << s << " of " << a.touching_walls;
    ASSERT_EQ(a.missed_triangles, 0u) << "step " << s << " of " << a.touching_triangles;
    total.touching_pairs += a.touching_pairs;
    total.touching_walls += a.touching_walls;
    total.touching_triangles += a.touching_triangles;
  }
  // The check saw each kind of contact, and the fast spheres were given wide bounds.
  EXPECT_GT(total.touching_pairs, 1000u);
  EXPECT_GT(total.touching_walls, 1000u);
  EXPECT_GT(total.touching_triangles, 100u);
  const NeighborStats& stats = sim.neighbors().stats();
  EXPECT_GT(stats.widened, 0);
  // With half the skin as every sphere's bound, the spheres flying away rebuild the lists at
  // nearly every step; with half their clearance, at a small part of the steps.
  EXPECT_LT(stats.builds, kSteps / 4) << "full builds in " << kSteps << " steps";
  std::printf("%lld full builds, %lld mesh builds, %lld spheres widened in %d steps\n",
              static_cast<long long>(stats.builds), static_cast<long long>(stats.mesh_builds),
              static_cast<long long>(stats.widened), kSteps);
}

TEST(FastSpheres, OneAndTwoThreadsGiveTheSameBits) {
  Scenario sc = fast_sphere_world();
  sc.simulation.parallel_min = 1;  // the OpenMP paths even for these few spheres
  const int saved = omp_get_max_threads();
  std::vector<std::vector<Vec3>> positions;
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Simulation sim(sc);
    for (int s = 0; s < kSteps / 5; ++s) {
      sim.step();
    }
    positions.push_back(sim.bodies().position);
  }
  omp_set_num_threads(saved);
  ASSERT_EQ(positions[0].size(), positions[1].size());
  for (std::size_t b = 0; b < positions[0].size(); ++b) {
    EXPECT_EQ(positions[0][b], positions[1][b]) << "body " << b;
  }
}

}  // namespace
}  // namespace clod
