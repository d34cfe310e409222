// The per-body rolling law (rolling_limiter: body) gives the same bits on 1 and 2 threads, from a
// simulation's first evaluation on: the spheres' rolling moments were sized inside the thread
// team's region, by both threads at once, and one thread's moments could land in a freed buffer.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "engine/simulation.hpp"
#include "scenario_fixtures.hpp"

namespace clod {
namespace {

TEST(BodyRolling, SameBitsOnOneAndTwoThreadsFromTheFirstStep) {
  // 2,400 spheres packed at 0.95 diameters (every sphere in contact), spinning, in a box.
  Scenario sc = test::one_material(0.5, 0.3, 0.4);
  sc.interactions[0].rolling_limiter = RollingLimiter::body;
  const double r = 0.005;
  const int ball = test::add_ball(sc, r);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> spin(-20, 20);
  for (int i = 0; i < 30; ++i) {
    for (int j = 0; j < 8; ++j) {
      for (int k = 0; k < 10; ++k) {
        test::add_particle(sc, ball, {0.006 + 0.0095 * i, 0.006 + 0.0095 * j, 0.006 + 0.0095 * k},
                           {}, {spin(rng), spin(rng), spin(rng)});
      }
    }
  }
  BoxSpec box;
  box.min = {0, 0, 0};
  box.max = {0.3, 0.09, 0.11};
  test::add_geometry(sc, "box", box);
  sc.simulation.parallel_min = 1;
  std::vector<std::vector<Vec3>> runs;
  for (int threads : {1, 2, 2, 2}) {
    test::ThreadCount t(threads);
    Simulation sim(sc);
    sim.run_steps(3);
    runs.push_back(sim.bodies().angular_velocity);
    runs.back().insert(runs.back().end(), sim.bodies().velocity.begin(),
                       sim.bodies().velocity.end());
  }
  for (std::size_t k = 1; k < runs.size(); ++k) {
    ASSERT_EQ(runs[k].size(), runs[0].size());
    EXPECT_EQ(0, std::memcmp(runs[k].data(), runs[0].data(), runs[0].size() * sizeof(Vec3)))
        << "run " << k << " (2 threads) against 1 thread";
  }
}

}  // namespace
}  // namespace clod
