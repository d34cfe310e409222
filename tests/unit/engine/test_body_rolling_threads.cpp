// The per-body rolling law (rolling_limiter: body) gives the same bits on 1 and 2 threads, from a
// simulation's first evaluation on: the spheres' rolling moments were sized inside the thread
// team's region, by both threads at once, and one thread's moments could land in a freed buffer.
#include <gtest/gtest.h>

#include <cstring>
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
  test::add_spinning_pack(sc, test::add_ball(sc, r), 30, 8, 10, 20.0, 3);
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
