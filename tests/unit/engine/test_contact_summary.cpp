// The diagnostics' walk over the contacts (Simulation::contact_summary), by the force stage's
// ranges on the thread team, against a brute-force walk of every pair of spheres.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "contact/hertz_mindlin.hpp"
#include "engine/simulation.hpp"
#include "scenario_fixtures.hpp"

namespace clod {
namespace {

TEST(Simulation, ContactSummaryByRangesIsTheWalkOfEveryPair) {
  // The diagnostics' walk runs by the pair list's ranges, in two phases, on the thread team: on a
  // pack of 2,400 overlapping spheres (many ranges), its figures must be those of a brute-force
  // walk of every pair of spheres (the deepest overlap and its body exactly, the elastic energy
  // and the stiffest body's dt x omega to round-off), and the same bits on 1 and 2 threads. A
  // range walked twice, or one left out, or a pair's second sphere not given its stiffness,
  // would not agree.
  Scenario sc = test::one_material(0.5, 0.3);
  const double r = 0.005;
  const int ball = test::add_ball(sc, r);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> jitter(-2e-4, 2e-4);
  std::int64_t id = 1;
  for (int i = 0; i < 30; ++i) {
    for (int j = 0; j < 8; ++j) {
      for (int k = 0; k < 10; ++k) {
        test::add_particle(
            sc, ball, {0.009 * i + jitter(rng), 0.009 * j + jitter(rng), 0.009 * k + jitter(rng)},
            {}, {}, id++);
      }
    }
  }
  sc.simulation.gravity = {0, 0, 0};
  sc.simulation.parallel_min = 1;
  struct Figures {
    double max_overlap, elastic_energy, step_ratio;
  };
  std::vector<Figures> got;
  for (int threads : {1, 2}) {
    test::ThreadCount t(threads);
    Simulation sim(sc);
    ASSERT_GT(sim.pairs().range_begin.size(), 6U) << "the pack should make several ranges";
    sim.run_steps(3);
    got.push_back({sim.max_overlap(), sim.elastic_energy(), sim.step_ratio()});
    const Figures& s = got.back();
    // The brute-force walk: every pair of spheres, in no particular order.
    const SphereStore& sp = sim.spheres();
    const BodyStore& b = sim.bodies();
    const double e_star = sim.laws()(0, 0).hertz.e_star;
    std::vector<double> stiffness(b.size(), 0.0);
    double energy = 0.0, deepest = 0.0, ratio = 0.0;
    std::int64_t deepest_id = -1;
    for (std::size_t i = 0; i < sp.size(); ++i) {
      for (std::size_t j = i + 1; j < sp.size(); ++j) {
        const double ri = sp.radius[i], rj = sp.radius[j];
        const double delta = ri + rj - norm(sp.position[i] - sp.position[j]);
        if (!(delta > 0.0)) {
          continue;
        }
        const double r_eff = ri * rj / (ri + rj);
        energy += hertz_normal_energy(e_star, r_eff, delta);
        const double k = 2.0 * e_star * hertz_contact_radius(r_eff, delta);
        stiffness[static_cast<std::size_t>(sp.body[i])] += 2.0 * k;
        stiffness[static_cast<std::size_t>(sp.body[j])] += 2.0 * k;
        if (delta > deepest) {
          deepest = delta;
          deepest_id = b.id[static_cast<std::size_t>(sp.body[std::min(i, j)])];
        }
      }
    }
    for (std::size_t k = 0; k < b.size(); ++k) {
      ratio = std::max(ratio, sim.dt() * std::sqrt(stiffness[k] * b.inv_mass[k]));
    }
    ASSERT_GT(deepest, 0.1 * r) << "the pack should overlap";
    EXPECT_EQ(s.max_overlap, deepest) << threads << " threads";
    EXPECT_NEAR(s.elastic_energy, energy, 1e-12 * energy) << threads << " threads";
    EXPECT_NEAR(s.step_ratio, ratio, 1e-12 * ratio) << threads << " threads";
    const HealthIssue deep = sim.check_overlaps(0.0);
    EXPECT_EQ(deep.body_id, deepest_id) << threads << " threads";
  }
  EXPECT_EQ(got[0].max_overlap, got[1].max_overlap);
  EXPECT_EQ(got[0].elastic_energy, got[1].elastic_energy);
  EXPECT_EQ(got[0].step_ratio, got[1].step_ratio);
}

}  // namespace
}  // namespace clod
